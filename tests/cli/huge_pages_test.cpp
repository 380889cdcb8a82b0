// The tool executes itself once more with glibc's huge-page tunable set
// (cli/main.cpp) where the kernel offers transparent huge pages on request.
// Oracles: the environment the executed image runs with, seen by a stand-in
// for Graphviz's dot (HYDRONET_DOT) that `draw` starts; and the same bytes out
// whichever way it runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

// Whether this kernel gives huge pages on request (then the tool re-executes).
bool huge_pages_on_request() {
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  return mode.find("[madvise]") != std::string::npos;
}

// GLIBC_TUNABLES and HYDRONET_HUGE_PAGES as the tool's child process sees
// them ("-" for unset), one per line.
std::string environment_of_the_tool() {
  const std::string dir = fresh_dir("huge_pages_env");
  const std::string seen = dir + "/env.txt", dot = dir + "/dot";
  {
    std::ofstream script(dot);
    script << "#!/bin/sh\n"
           << "printf '%s\\n%s\\n' \"${GLIBC_TUNABLES--}\" \"${HYDRONET_HUGE_PAGES--}\" > '" << seen << "'\n"
           << "while [ $# -gt 0 ]; do if [ \"$1\" = -o ]; then shift; "
           << "echo '<svg xmlns=\"http://www.w3.org/2000/svg\"/>' > \"$1\"; fi; shift; done\n";
  }
  std::filesystem::permissions(dot, std::filesystem::perms::owner_all);
  const ScopedEnv env("HYDRONET_DOT", dot);
  const CliResult r =
      run_cli({"draw", source_path("netlists/examples/strut_accumulator_line.json"), "-o", dir + "/d.svg"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return slurp(seen);
}

TEST(HugePages, TheToolRunsOnceMoreWithTheTunableWhereTheKernelOffersThem) {
  const ScopedEnv off("HYDRONET_HUGE_PAGES", nullptr);
  {
    const ScopedEnv none("GLIBC_TUNABLES", nullptr);
    EXPECT_EQ(environment_of_the_tool(), huge_pages_on_request() ? "glibc.malloc.hugetlb=1\n0\n" : "-\n-\n");
  }
  {
    const ScopedEnv other("GLIBC_TUNABLES", "glibc.malloc.tcache_count=3");  // kept, the tunable added
    EXPECT_EQ(environment_of_the_tool(), huge_pages_on_request()
                                             ? "glibc.malloc.tcache_count=3:glibc.malloc.hugetlb=1\n0\n"
                                             : "glibc.malloc.tcache_count=3\n-\n");
  }
  {
    const ScopedEnv own("GLIBC_TUNABLES",
                        "glibc.malloc.hugetlb=0");  // the user's own choice: no re-execution
    EXPECT_EQ(environment_of_the_tool(), "glibc.malloc.hugetlb=0\n-\n");
  }
  {
    const ScopedEnv none("GLIBC_TUNABLES", nullptr);
    const ScopedEnv no("HYDRONET_HUGE_PAGES", "0");  // turned off
    EXPECT_EQ(environment_of_the_tool(), "-\n0\n");
  }
}

std::string impedance_csv() {
  const CliResult r = run_cli({"impedance", source_path("netlists/examples/strut_accumulator_line.json"),
                               "--ports", "chamber", "--sweep-hz", "0.5:50:40:log", "--csv", "-", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.out;
}

TEST(HugePages, TheToolWritesTheSameBytesWithAndWithoutThem) {
  const ScopedEnv none("GLIBC_TUNABLES", nullptr);
  const ScopedEnv on("HYDRONET_HUGE_PAGES", nullptr);
  const std::string plain = impedance_csv();
  ASSERT_NE(plain.find("frequency_hz,port_i,port_j"), std::string::npos) << plain;
  {
    const ScopedEnv off("HYDRONET_HUGE_PAGES", "0");
    EXPECT_EQ(impedance_csv(), plain);
  }
  const ScopedEnv other("GLIBC_TUNABLES", "glibc.malloc.tcache_count=3");
  EXPECT_EQ(impedance_csv(), plain);
}

}  // namespace
}  // namespace hydronet::test
