// Output files as a user pipes and redirects them: "-" is standard output,
// devices are written in place and never renamed over or removed, and a
// failed second output removes the first (core/base/json_io, cli/cli_util).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;

std::string example() { return source_path("netlists/examples/strut_accumulator_line.json"); }

TEST(CliOutputFiles, DashIsStandardOutput) {
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,2", "--csv", "-", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n1,chamber,chamber,", 0),
            0u)
      << r.out;
  EXPECT_FALSE(fs::exists("-"));
}

TEST(CliOutputFiles, DevicesAreWrittenInPlaceAndKept) {
  const CliResult r = run_cli(
      {"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", "/dev/null", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// --csv /dev/stdout (the issue: it printed nothing, and replaced the link by a
// regular file): with standard output redirected to a file, the table and then
// the CSV land in that file, and /dev/stdout stays a link; through a pipe the
// CSV reaches the reader.
TEST(CliOutputFiles, DevStdoutIsTheStandardOutputWhereverItGoes) {
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,2", "--csv", "/dev/stdout"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto table = r.out.find("# port impedance of ");
  const auto csv = r.out.find("frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n1,chamber,chamber,");
  EXPECT_EQ(table, 0u) << r.out;
  EXPECT_NE(csv, std::string::npos) << r.out;
  EXPECT_GT(csv, table);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));

  const std::string cmd = std::string(HYDRONET_CLI) + " impedance '" + example() +
                          "' --ports chamber --freq-hz 1,2 --quiet --json /dev/stdout 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string piped;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) piped.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << piped;
  EXPECT_EQ(piped.rfind("{", 0), 0u) << piped;
  EXPECT_NE(piped.find("\"impedance\""), std::string::npos) << piped;
}

TEST(CliOutputFiles, AFailedSecondOutputRemovesTheFirstButNoDevice) {
  const std::string dir = fresh_dir("cli_output_files");
  const std::string json = dir + "/z.json";
  const CliResult r = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", json,
                               "--csv", "/dev/full", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/dev/full: cannot write file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(json));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(leftover_temporary(json));
}

}  // namespace
}  // namespace hydronet::test
