// The invalid-netlist corpus: every tests/invalid/NAME.json is a netlist that
// must be refused, and NAME.expected lists substrings of the diagnostics it
// must produce (one per line; each must lie within one line of the output, as
// every diagnostic is one line). Helper files for include cases live in
// tests/invalid/includes/ and are not cases themselves.
//
// Each case is checked twice:
//  * CLI: `hydronet check FILE` exits 2, prints every expected line on stderr,
//    never "internal error"; `hydronet impedance FILE ... --json OUT` also
//    exits 2 and leaves no OUT behind.
//  * library: Netlist::load + build(default_registry()) throws InputError
//    whose text holds the same lines, and the CLI prints the same diagnostics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;

std::string corpus_dir() { return source_path("tests/invalid"); }

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(corpus_dir(), ec))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

std::vector<std::string> expected_lines(const std::string& name) {
  std::ifstream in(corpus_dir() + "/" + name + ".expected");
  std::ostringstream ss;
  ss << in.rdbuf();
  return lines_of(ss.str());
}

// True when `needle` lies within a single line of `text`.
bool in_one_line(const std::string& text, const std::string& needle) {
  for (const auto& line : lines_of(text))
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

class InvalidCorpus : public ::testing::TestWithParam<std::string> {
 protected:
  std::string path() const { return corpus_dir() + "/" + GetParam() + ".json"; }
};

TEST_P(InvalidCorpus, HasExpectations) {
  const auto expected = expected_lines(GetParam());
  EXPECT_FALSE(expected.empty()) << GetParam() << ".expected is missing or empty";
}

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
  // One diagnostic is one line, and the CLI prints exactly these.
  const CliResult r = run_cli({"check", path()});
  for (const auto& d : diags) {
    EXPECT_EQ(d.str().find('\n'), std::string::npos) << d.str();
    EXPECT_NE(r.err.find(d.str()), std::string::npos) << d.str() << "\nstderr:\n" << r.err;
  }
}

std::string case_label(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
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
