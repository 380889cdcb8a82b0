// Issue 13: every type error in an input file is exit 2 with the file and the
// JSON pointer (goldens, systems, sweep results), errors in a referred file
// name the referring file, user text is escaped in messages and in JSON
// output, and two outputs on one file are refused before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string example() { return source_path("netlists/examples/strut_accumulator_line.json"); }

// A golden file of one impedance case whose expected values are computed first.
json golden_case() {
  return {{"name", "z"},
          {"analysis", "impedance"},
          {"input", example()},
          {"options", {{"ports", {"chamber"}}, {"freq_hz", {1.0, 2.0}}}}};
}

CliResult regress(const json& c, const std::string& name) {
  const std::string f = write_temp(name + ".golden.json", json{{"cases", {c}}}.dump());
  return run_cli({"regress", f});
}

json updated_case(const std::string& name) {
  const std::string f = write_temp(name + ".golden.json", json{{"cases", {golden_case()}}}.dump());
  EXPECT_EQ(run_cli({"regress", f, "--update"}).exit_code, 0);
  return json::parse(slurp(f))["cases"][0];
}

void expect_input_error(const CliResult& r, const std::string& pointer, const std::string& text) {
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(pointer), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

TEST(CliMessages, GoldenNameOfWrongTypeIsAnInputError) {
  json c = golden_case();
  c["name"] = 1;
  expect_input_error(regress(c, "name_type"), "/cases/0/name", "name must be a string, got 1");
}

TEST(CliMessages, GoldenUnknownAnalysisIsAnInputError) {
  json c = golden_case();
  c["analysis"] = "impedence";
  expect_input_error(regress(c, "unknown_analysis"), "/cases/0/analysis", "'impedence' must be");
  c["analysis"] = 7;
  expect_input_error(regress(c, "analysis_type"), "/cases/0/analysis", "must be a string, got 7");
}

TEST(CliMessages, GoldenOptionsOfWrongTypeAreInputErrors) {
  json c = golden_case();
  c["options"]["peaks"] = 1;
  expect_input_error(regress(c, "peaks_type"), "/cases/0/options/peaks", "must be true or false, got 1");
  c = golden_case();
  c["options"]["ports"] = {"chamber", 3};
  expect_input_error(regress(c, "ports_type"), "/cases/0/options/ports/1", "must be a string, got 3");
  c = golden_case();
  c["options"]["segmnts"] = 2;
  expect_input_error(regress(c, "unknown_option"), "/cases/0/options/segmnts", "unknown key 'segmnts'");
  c = golden_case();
  c["tolerance"] = "tight";
  expect_input_error(regress(c, "tolerance_type"), "/cases/0/tolerance", "must be an object");
}

TEST(CliMessages, MalformedExpectedValuesAreInputErrorsNotCrashes) {
  const json good = updated_case("expected_good");
  ASSERT_TRUE(good.contains("expected"));
  EXPECT_EQ(regress(good, "expected_ok").exit_code, 0);
  json c = good;
  c["expected"]["impedance"] = json::array({json::array()});
  expect_input_error(regress(c, "expected_short"), "/cases/0/expected/impedance/0",
                     "entries where the case computes 1");
  c = good;
  c["expected"]["impedance"][0][0][0] = "re";
  expect_input_error(regress(c, "expected_string"), "/cases/0/expected/impedance/0/0/0", "must be an array");
  c = good;
  c["expected"].erase("ports");
  expect_input_error(regress(c, "expected_missing"), "/cases/0/expected/ports", "missing");
  c = good;
  c["expected"]["frequencies_hz"] = {1.0, 2.0, 3.0};  // a different list is a failed case, not an error
  EXPECT_EQ(regress(c, "expected_other_list").exit_code, 3);
}

std::string system_with(const std::string& name, const json& vehicle, const json& netlist) {
  json s = {{"vehicle", vehicle}, {"attach", {{"strut", "strut"}}}};
  if (!netlist.is_null()) s["netlist"] = netlist;
  return write_temp(name, s.dump());
}

TEST(CliMessages, SystemFilePathsOfWrongTypeSayWrongType) {
  const std::string s = system_with("vehicle_42.json", 42, nullptr);
  const CliResult r = run_cli({"modes", s});
  expect_input_error(r, s + ": /vehicle:", "must be a string, got 42");
  EXPECT_EQ(r.err.find("missing key"), std::string::npos) << r.err;
  const std::string n =
      system_with("netlist_true.json", source_path("netlists/vehicles/quarter_car.json"), true);
  expect_input_error(run_cli({"modes", n}), n + ": /netlist:", "must be a string, got true");
}

TEST(CliMessages, ErrorsInAReferredFileNameTheReferringFile) {
  const std::string veh = source_path("netlists/vehicles/quarter_car.json");
  for (const std::string& target : {std::string("/dev/null"), fresh_dir("referred_dir")}) {
    const std::string s = system_with("vehicle_dev.json", target, nullptr);
    expect_input_error(run_cli({"modes", s}), "in " + s + " /vehicle = \"" + target + "\" (", target);
    const std::string n = system_with("netlist_dev.json", veh, target);
    expect_input_error(run_cli({"modes", n}), "in " + n + " /netlist = \"" + target + "\" (", target);
  }
}

TEST(CliMessages, ControlCharactersInKeysAreEscapedAndNothingIsCutOff) {
  const std::string f =
      write_temp("nul_key.json", R"({"components": [], "bad\u0000key\u001b[31m": 1, "later_key": 2})");
  const CliResult r = run_cli({"check", f});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown key 'bad\\x00key\\x1B[31m'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown key 'later_key'"), std::string::npos) << r.err;  // after the NUL
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.err.find('\0'), std::string::npos);
}

TEST(CliMessages, AFileNameThatIsNotUtf8IsWrittenEscapedIntoJson) {
  const std::string dir = fresh_dir("non_utf8");
  const std::string sys = dir + "/q\xe9.json";
  fs::copy_file(source_path("netlists/vehicles/quarter_car.json"), sys);
  const CliResult m = run_cli({"modes", sys, "--json", dir + "/modes.json"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(slurp(dir + "/modes.json").find("q\\\\xE9.json"), std::string::npos);
  const CliResult s = run_cli(
      {"sweep", sys, "--vary", "speed_kmh=40,60", "--json", dir + "/s.json", "--quiet", "--no-progress"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(json::parse(slurp(dir + "/s.json"))["system"], dir + "/q\\xE9.json");
  const std::string bad = dir + "/b\xff.json";
  fs::copy_file(write_temp("b.json", R"({"components": [], "x": 1})"), bad);
  const CliResult b = run_cli({"check", bad});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("b\\xFF.json"), std::string::npos) << b.err;
}

TEST(CliMessages, SweepResultFieldsOfWrongTypeAreInputErrors) {
  const std::string dir = fresh_dir("sweep_types");
  const std::string sys = source_path("netlists/vehicles/quarter_car.json");
  ASSERT_EQ(run_cli({"sweep", sys, "--vary", "speed_kmh=40,60", "--json", dir + "/s.json", "--quiet",
                     "--no-progress"})
                .exit_code,
            0);
  json r = json::parse(slurp(dir + "/s.json"));
  r["variables"][0]["spec"] = 1;
  const std::string f = write_temp("spec_type.json", r.dump());
  expect_input_error(run_cli({"select", f}), "/variables/0/spec", "must be a string, got 1");
}

TEST(CliMessages, TwoOutputsOnOneFileAreRefusedBeforeAnyWork) {
  const std::string dir = fresh_dir("same_output");
  const std::string out = dir + "/out";
  CliResult r = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", out,
                         "--csv", dir + "/./out", "--quiet"});
  expect_input_error(r, "--csv " + dir + "/./out", "the same file as --json " + out);
  EXPECT_FALSE(fs::exists(out));
  write_temp("same_output_real", "old");
  const std::string real = fs::path(write_temp("same_output_real", "old")).string();
  fs::create_symlink(real, dir + "/link");
  r = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", real, "--csv",
               dir + "/link", "--quiet"});
  expect_input_error(r, "--csv " + dir + "/link", "the same file as --json");
  EXPECT_EQ(slurp(real), "old");
  // Devices may take several outputs.
  EXPECT_EQ(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", "/dev/null",
                     "--csv", "/dev/null", "--quiet"})
                .exit_code,
            0);
  // The sweep's checkpoint is an output too: refused before any point.
  r = run_cli({"sweep", source_path("netlists/vehicles/quarter_car.json"), "--vary", "speed_kmh=40,60",
               "--json", dir + "/s.json", "--checkpoint", dir + "/../same_output/s.json", "--no-progress"});
  expect_input_error(r, "--checkpoint", "the same file as --json");
  EXPECT_FALSE(fs::exists(dir + "/s.json"));
}

}  // namespace
}  // namespace hydronet::test
