// The invalid-netlist corpus through the CLI (the library side and the corpus
// rules: invalid_corpus_test.cpp). `hydronet check FILE` exits 2, prints every
// expected line and every library diagnostic on stderr, never "internal
// error"; `hydronet impedance FILE ... --json OUT` also exits 2 and leaves no
// OUT behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>
#include "invalid/invalid_corpus.hpp"
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using namespace invalid_corpus;

TEST_P(InvalidCorpus, CliCheckReportsEveryExpectedDiagnostic) {
  const CliResult r = run_cli({"check", path()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find(": OK"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("hydronet: error: "), std::string::npos) << r.err;
  for (const auto& line : expected_lines(GetParam()))
    EXPECT_TRUE(in_one_line(r.err, line)) << "missing: " << line << "\nstderr:\n" << r.err;
}

TEST_P(InvalidCorpus, CliAnalysisFailsAndLeavesNoOutputFile) {
  const std::string out = write_temp("invalid_corpus/" + GetParam() + ".out.json", "");
  fs::remove(out);
  const CliResult r =
      run_cli({"impedance", path(), "--ports", "chamber", "--freq-hz", "1,10", "--json", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << out;
  EXPECT_FALSE(leftover_temporary(out)) << out;
}

// The CLI prints exactly the library's diagnostics.
TEST_P(InvalidCorpus, CliPrintsTheLibraryDiagnostics) {
  std::vector<Diagnostic> diags;
  try {
    (void)Netlist::load(path()).build(default_registry());
  } catch (const InputError& e) {
    diags = e.diagnostics();
  }
  ASSERT_FALSE(diags.empty()) << GetParam() << " was accepted by the library";
  const CliResult r = run_cli({"check", path()});
  for (const auto& d : diags)
    EXPECT_NE(r.err.find(d.str()), std::string::npos) << d.str() << "\nstderr:\n" << r.err;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidCorpus, ::testing::ValuesIn(case_names()), case_label);

}  // namespace
}  // namespace hydronet::test
