// The tool executes itself once more with glibc's huge-page tunable set
// (cli/main.cpp). Oracle: the same bytes out whichever way it runs: with the
// re-execution, without it (HYDRONET_HUGE_PAGES=0), and with other tunables
// of the user's already set (kept, and the re-execution still happens once).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

std::string impedance_csv() {
  const test::CliResult r =
      test::run_cli({"impedance", test::source_path("netlists/examples/strut_accumulator_line.json"),
                     "--ports", "chamber", "--sweep-hz", "0.5:50:40:log", "--csv", "-", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.out;
}

TEST(HugePages, TheToolWritesTheSameBytesWithAndWithoutThem) {
  const char* saved = std::getenv("GLIBC_TUNABLES");
  const std::string before = saved ? saved : "";
  unsetenv("GLIBC_TUNABLES");
  const std::string plain = impedance_csv();
  ASSERT_NE(plain.find("frequency_hz,port_i,port_j"), std::string::npos) << plain;

  setenv("HYDRONET_HUGE_PAGES", "0", 1);
  EXPECT_EQ(impedance_csv(), plain);
  unsetenv("HYDRONET_HUGE_PAGES");

  setenv("GLIBC_TUNABLES", "glibc.malloc.tcache_count=3", 1);
  EXPECT_EQ(impedance_csv(), plain);
  setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0", 1);  // the user's own choice is kept
  EXPECT_EQ(impedance_csv(), plain);

  if (saved)
    setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

}  // namespace
}  // namespace hydronet
