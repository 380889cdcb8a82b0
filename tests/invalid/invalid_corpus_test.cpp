// The invalid-netlist corpus: every tests/invalid/NAME.json is a netlist that
// must be refused, and NAME.expected lists substrings of the diagnostics it
// must produce (one per line; each must lie within one line of the output, as
// every diagnostic is one line). Helper files for include cases live in
// tests/invalid/includes/ and are not cases themselves.
//
// Each case is checked twice:
//  * library (here): Netlist::load + build(default_registry()) throws
//    InputError whose text holds the expected lines, one diagnostic per line;
//  * CLI (invalid_corpus_cli_test.cpp): `hydronet check FILE` exits 2 and
//    prints the same diagnostics; `hydronet impedance FILE ... --json OUT`
//    also exits 2 and leaves no OUT behind.
#include <gtest/gtest.h>

#include <algorithm>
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

TEST_P(InvalidCorpus, HasExpectations) {
  const auto expected = expected_lines(GetParam());
  EXPECT_FALSE(expected.empty()) << GetParam() << ".expected is missing or empty";
}

TEST_P(InvalidCorpus, LibraryThrowsInputErrorWithTheSameDiagnostics) {
  std::string what;
  std::vector<Diagnostic> diags;
  bool threw = false;
  try {
    const Netlist nl = Netlist::load(path());
    (void)nl.build(default_registry());
  } catch (const InputError& e) {
    threw = true;
    what = e.what();
    diags = e.diagnostics();
  } catch (const std::exception& e) {
    FAIL() << "not an InputError: " << e.what();
  }
  ASSERT_TRUE(threw) << GetParam() << " was accepted by the library";
  ASSERT_FALSE(diags.empty());
  for (const auto& line : expected_lines(GetParam()))
    EXPECT_TRUE(in_one_line(what, line)) << "missing: " << line << "\nwhat():\n" << what;
  // One diagnostic is one line (the CLI prints exactly these: the CLI test).
  for (const auto& d : diags) EXPECT_EQ(d.str().find('\n'), std::string::npos) << d.str();
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidCorpus, ::testing::ValuesIn(case_names()), case_label);

TEST(InvalidCorpusInventory, HasAtLeast25CasesEachWithExpectations) {
  const auto names = case_names();
  EXPECT_GE(names.size(), 25u) << "cases were deleted from tests/invalid/";
  for (const auto& n : names)
    EXPECT_TRUE(fs::exists(corpus_dir() + "/" + n + ".expected")) << n << ".expected";
  // Every .expected belongs to a case (a renamed .json is noticed).
  for (const auto& e : fs::directory_iterator(corpus_dir())) {
    if (e.path().extension() != ".expected") continue;
    EXPECT_TRUE(std::find(names.begin(), names.end(), e.path().stem().string()) != names.end()) << e.path();
  }
}

TEST(InvalidCorpusInventory, SeveralErrorsInOneFileAreAllReported) {
  try {
    (void)Netlist::load(corpus_dir() + "/many_errors.json").build(default_registry());
    FAIL() << "many_errors.json was accepted";
  } catch (const InputError& e) {
    EXPECT_GE(e.diagnostics().size(), 4u) << e.what();
    EXPECT_GE(expected_lines("many_errors").size(), 4u);
  }
}

}  // namespace
}  // namespace hydronet::test
