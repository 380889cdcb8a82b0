// The invalid-netlist corpus's cases and expectations, shared by the library
// test (invalid_corpus_test.cpp) and the CLI test (invalid_corpus_cli_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace hydronet::test::invalid_corpus {

namespace fs = std::filesystem;

inline std::string corpus_dir() { return source_path("tests/invalid"); }

inline std::vector<std::string> case_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(corpus_dir(), ec))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

inline std::vector<std::string> expected_lines(const std::string& name) {
  std::ifstream in(corpus_dir() + "/" + name + ".expected");
  std::ostringstream ss;
  ss << in.rdbuf();
  return lines_of(ss.str());
}

// True when `needle` lies within a single line of `text`.
inline bool in_one_line(const std::string& text, const std::string& needle) {
  for (const auto& line : lines_of(text))
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

// One case: GetParam() is its name.
class InvalidCorpus : public ::testing::TestWithParam<std::string> {
 protected:
  std::string path() const { return corpus_dir() + "/" + GetParam() + ".json"; }
};

// A parameterised test's label from a case name.
inline std::string case_label(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace hydronet::test::invalid_corpus
