// The regress workflow through the CLI (the comparator itself:
// comparator_test.cpp). Oracles: golden files edited on purpose, sha256 of the
// input file, and the valve's exact impedance Z = R.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/base/sha256.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

// A golden workflow in a scratch folder: write with --update, pass, edit an
// expected value beyond its tolerance (fail, exit 3), change the netlist
// without changing its physics (stale, exit 4).
TEST(RegressionWorkflow, UpdatePassFailStale) {
  namespace fs = std::filesystem;
  const std::string net = test::write_temp("golden_wf/net.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}}]})");
  const std::string golden = test::write_temp("golden_wf/net.golden.json", R"({"cases": [
    {"name": "valve", "analysis": "impedance", "input": "net.json",
     "options": {"ports": ["p"], "freq_hz": [1, 10]}, "tolerance": {"relative": 1e-9}}]})");
  auto r = test::run_cli({"regress", "--update", golden});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  json doc = json::parse(std::ifstream(golden));
  ASSERT_NEAR(doc["cases"][0]["expected"]["impedance"][0][0][0][0].get<double>(), 2e9, 2e9 * 1e-12);  // Z = R
  EXPECT_EQ(doc["cases"][0]["inputs_sha256"]["net.json"].get<std::string>(), sha256_file(net));
  r = test::run_cli({"regress", golden});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // An expected value outside its tolerance: a failure of physics, exit 3.
  doc["cases"][0]["expected"]["impedance"][1][0][0][0] = 2e9 * (1 + 2e-9);
  std::ofstream(golden) << doc.dump();
  r = test::run_cli({"regress", golden});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("f = 10 Hz, Z(p,p)"), std::string::npos) << r.out;
  // Back in tolerance, but the netlist file changed (a description added): stale, exit 4.
  doc["cases"][0]["expected"]["impedance"][1][0][0][0] =
      json::parse(std::ifstream(golden))["cases"][0]["expected"]["impedance"][0][0][0][0];
  std::ofstream(golden) << doc.dump();
  std::string text;
  {
    std::ifstream in(net);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(net) << text.substr(0, text.find('{') + 1) << "\"description\": \"edited\","
                     << text.substr(text.find('{') + 1);
  r = test::run_cli({"regress", golden});
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("STALE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input changed since the golden values were written: net.json"), std::string::npos)
      << r.out;
  // Bad input: exit 2.
  const std::string bad = test::write_temp(
      "golden_wf/bad.golden.json",
      R"({"cases": [{"name": "x", "analysis": "impedance", "input": "net.json", "expectd": {}}]})");
  r = test::run_cli({"regress", bad});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("/cases/0/expectd: unknown key 'expectd' in a case (did you mean 'expected'?)"),
            std::string::npos)
      << r.err;
}

// --json, --csv and --quiet: the same verdicts as the table, the failing
// quantity where the edit put it; "-" carries the JSON alone; the exit code
// still tells.
TEST(RegressionWorkflow, JsonCsvAndQuiet) {
  test::write_temp("golden_out/net.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}}]})");
  const std::string golden = test::write_temp("golden_out/net.golden.json", R"({"cases": [
    {"name": "valve, two", "analysis": "impedance", "input": "net.json",
     "options": {"ports": ["p"], "freq_hz": [1, 10]}, "tolerance": {"relative": 1e-9}}]})");
  ASSERT_EQ(test::run_cli({"regress", "--update", golden, "--quiet", "--json", "/dev/null"}).exit_code, 0);
  json doc = json::parse(std::ifstream(golden));
  doc["cases"][0]["expected"]["impedance"][1][0][0][0] = 2e9 * (1 + 2e-9);  // outside the tolerance
  std::ofstream(golden) << doc.dump();

  const auto r = test::run_cli({"regress", golden, "--json", "-"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const json j = json::parse(r.out);  // the JSON alone on standard output
  ASSERT_EQ(j["cases"].size(), 1u);
  EXPECT_EQ(j["cases"][0]["case"], "valve, two");
  EXPECT_EQ(j["cases"][0]["status"], "FAIL");
  EXPECT_EQ(j["cases"][0]["pass"], false);
  ASSERT_EQ(j["cases"][0]["quantities"].size(), 1u);
  EXPECT_EQ(j["cases"][0]["quantities"][0]["where"], "f = 10 Hz, Z(p,p)");
  EXPECT_GT(j["cases"][0]["quantities"][0]["worst_ratio"].get<double>(), 1.0);

  const std::string csv = test::write_temp("golden_out/r.csv", "");
  const auto c = test::run_cli({"regress", golden, "--csv", csv, "--quiet"});
  EXPECT_EQ(c.exit_code, 3);
  EXPECT_EQ(c.out, "");
  const std::string text = test::slurp(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "file,case,analysis,status,quantity,worst_ratio,worst_relative,where,pass");
  EXPECT_NE(text.find(",\"valve, two\",impedance,FAIL,"), std::string::npos) << text;
  EXPECT_NE(text.find(",\"f = 10 Hz, Z(p,p)\",0\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace hydronet
