// The "parameters" object (core/base/parameter_table.cpp). Oracles: the values
// written in the JSON text, the JSON Pointers of RFC 6901 (with its ~0 / ~1
// escapes) worked out by hand, and the rules of the header (identifiers,
// finite numbers, one definition unless the main file overrides).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/parameter_table.hpp>

namespace hydronet {
namespace {

using nlohmann::json;

ParameterTable read(const std::string& text, Diagnostics& d, bool override_existing = false,
                    ParameterTable table = {}) {
  read_parameter_table(json::parse(text), "f.json", override_existing, table, d);
  return table;
}

bool has_error(const Diagnostics& d, const std::string& pointer, const std::string& part) {
  for (const auto& item : d.items())
    if (item.pointer == pointer && item.file == "f.json" && item.message.find(part) != std::string::npos)
      return true;
  return false;
}

TEST(ParameterTable, NumbersAndValueObjectsWithDocs) {
  Diagnostics d;
  const ParameterTable t = read(R"({"R_T": 1e9, "m_s": {"value": 20000, "doc": "sprung mass [kg]"}})", d);
  EXPECT_TRUE(d.empty()) << d.str();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.at("R_T").value, 1e9);
  EXPECT_EQ(t.at("R_T").pointer, "/parameters/R_T");
  EXPECT_EQ(t.at("R_T").file, "f.json");
  EXPECT_EQ(t.at("m_s").value, 20000.0);
  EXPECT_EQ(t.at("m_s").doc, "sprung mass [kg]");
  EXPECT_FALSE(t.at("m_s").overridden);
}

TEST(ParameterTable, NotAnObjectIsOneErrorAtThePointer) {
  Diagnostics d;
  const ParameterTable t = read("[1, 2]", d);
  EXPECT_TRUE(t.empty());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].pointer, "/parameters");
}

TEST(ParameterTable, EveryBadEntryIsReportedAndTheGoodOnesKept) {
  Diagnostics d;
  const ParameterTable t = read(R"({"1x": 1, "a-b": 2, "ok": 3, "s": "text", "o": {"value": 1, "unit": "m"},
                                    "nd": {"value": 2, "doc": 5}, "nv": {"doc": "no value"}})",
                                d);
  EXPECT_TRUE(has_error(d, "/parameters/1x", "identifier")) << d.str();
  EXPECT_TRUE(has_error(d, "/parameters/a-b", "identifier")) << d.str();
  EXPECT_TRUE(has_error(d, "/parameters/s", "must be a number")) << d.str();
  EXPECT_TRUE(has_error(d, "/parameters/o/unit", "unknown key 'unit'")) << d.str();
  EXPECT_TRUE(has_error(d, "/parameters/nd/doc", "doc must be a string")) << d.str();
  EXPECT_TRUE(has_error(d, "/parameters/nv", "must be a number")) << d.str();
  EXPECT_EQ(d.size(), 6u) << d.str();
  EXPECT_EQ(t.count("ok"), 1u);
  EXPECT_EQ(t.count("1x") + t.count("a-b") + t.count("s") + t.count("nv"), 0u);
}

TEST(ParameterTable, IdentifiersMayStartWithAnUnderscore) {
  Diagnostics d;
  const ParameterTable t = read(R"({"_a1": 1, "B_2": 2})", d);
  EXPECT_TRUE(d.empty()) << d.str();
  EXPECT_EQ(t.size(), 2u);
}

TEST(ParameterTable, PointersEscapeSlashAndTilde) {
  // RFC 6901: '~' -> "~0", '/' -> "~1" (the name is then refused as an identifier).
  Diagnostics d;
  read(R"({"a/b~c": 1})", d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].pointer, "/parameters/a~1b~0c");
}

TEST(ParameterTable, DefinedTwiceIsAnErrorUnlessTheMainFileOverrides) {
  Diagnostics d1;
  ParameterTable t = read(R"({"k": 1})", d1);
  t.at("k").file = "include.json";
  Diagnostics d2;
  const ParameterTable twice = read(R"({"k": 2})", d2, false, t);
  EXPECT_EQ(twice.at("k").value, 1.0);  // the first definition stays
  EXPECT_TRUE(has_error(d2, "/parameters/k", "already defined in include.json")) << d2.str();
  Diagnostics d3;
  const ParameterTable over = read(R"({"k": 2})", d3, true, t);
  EXPECT_TRUE(d3.empty()) << d3.str();
  EXPECT_EQ(over.at("k").value, 2.0);
  EXPECT_EQ(over.at("k").file, "f.json");
}

TEST(ParameterTable, SetChangesTheValueAndMarksItOverridden) {
  Diagnostics d;
  ParameterTable t = read(R"({"R_A": 1e9, "R_B": 2e9})", d);
  set_parameter(t, "f.json", "R_A", 1.6e9);
  EXPECT_EQ(t.at("R_A").value, 1.6e9);
  EXPECT_TRUE(t.at("R_A").overridden);
  EXPECT_FALSE(t.at("R_B").overridden);
  set_parameter_from_string(t, "f.json", "R_B=-2.5e-3");
  EXPECT_EQ(t.at("R_B").value, -2.5e-3);
  EXPECT_TRUE(t.at("R_B").overridden);
}

TEST(ParameterTable, SetRefusesUnknownNamesAndNonFiniteValues) {
  Diagnostics d;
  ParameterTable t = read(R"({"R_A": 1e9})", d);
  try {
    set_parameter(t, "f.json", "R_a", 1.0);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("f.json"), std::string::npos) << what;
    EXPECT_NE(what.find("'R_a'"), std::string::npos) << what;
    EXPECT_NE(what.find("R_A"), std::string::npos) << what;  // suggested / listed
  }
  EXPECT_THROW(set_parameter(t, "f.json", "R_A", std::nan("")), InputError);
  EXPECT_THROW(set_parameter(t, "f.json", "R_A", HUGE_VAL), InputError);
  EXPECT_EQ(t.at("R_A").value, 1e9);  // unchanged by the refused calls
  EXPECT_FALSE(t.at("R_A").overridden);
}

TEST(ParameterTable, SetFromStringNeedsNameEqualsNumber) {
  Diagnostics d;
  ParameterTable t = read(R"({"R_A": 1e9})", d);
  for (const char* bad : {"R_A", "=1", "R_A=", "R_A=abc", "R_A=1x", "R_A=1 2"})
    EXPECT_THROW(set_parameter_from_string(t, "f.json", bad), InputError) << bad;
  EXPECT_EQ(t.at("R_A").value, 1e9);
}

}  // namespace
}  // namespace hydronet
