// Output files as a user pipes and redirects them: "-" is standard output,
// devices are written in place and never renamed over or removed, and a
// failed second output removes the first (core/base/json_io, cli/cli_util).
#include <gtest/gtest.h>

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
