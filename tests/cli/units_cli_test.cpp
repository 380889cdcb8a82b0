// Unit strings on the command line: --set NAME=VALUE, the design options that
// take physical values, and the plausibility note reaching the user. Oracles:
// the same runs with SI numbers (results equal to the last bit), and the
// messages the issue asks for.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

std::string example() { return source_path("netlists/examples/strut_accumulator_line.json"); }
std::string his_system() { return source_path("netlists/systems/tri_axle_his.json"); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expect_input_error(const CliResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, message)) << "expected: " << message << "\nstderr:\n" << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
}

json run_json(std::vector<std::string> args, const std::string& name) {
  const std::string out = fresh_dir("units_cli_" + name) + "/out.json";
  args.push_back("--json");
  args.push_back(out);
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(slurp(out));
}

TEST(UnitsCli, SetTakesQuantitiesBitIdentically) {
  const std::vector<std::string> base{"impedance", example(), "--ports", "chamber", "--freq-hz", "0.5,3,40"};
  auto with = [&](std::vector<std::string> sets) {
    std::vector<std::string> args = base;
    for (auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    return args;
  };
  const json si = run_json(with({"P_P=2.5e6", "V_P=0.0025", "L_main=3.5"}), "si");
  const json units = run_json(with({"P_P=25bar", "V_P=2.5 L", "L_main=3500 mm"}), "units");
  EXPECT_EQ(si["impedance"], units["impedance"]);  // every double equal
  const json default_run = run_json(base, "default");
  EXPECT_NE(si["impedance"], default_run["impedance"]);  // the overrides took effect

  expect_input_error(run_cli(with({"P_P=35 barr"})),
                     "--set: P_P=35 barr: P_P = \"35 barr\" has an unknown unit 'barr'");
  // V_P is a bare number in the file: it takes the unit given, and the
  // accumulator's precharge_volume = "$V_P" is then a pressure.
  expect_input_error(
      run_cli(with({"V_P=3bar"})),
      "precharge_volume = $V_P = 300000 m^-1 kg s^-2 has the dimension of pressure, expected volume");
}

TEST(UnitsCli, DesignOptionsTakeQuantities) {
  const json si = run_json({"design", "accumulator", "--precharge-pressure", "2e6", "--precharge-volume",
                            "3e-3", "--working-pressure", "3.5e6"},
                           "acc_si");
  const json units = run_json({"design", "accumulator", "--precharge-pressure", "20bar", "--precharge-volume",
                               "3 L", "--working-pressure", "3.5 MPa"},
                              "acc_units");
  EXPECT_EQ(si, units);
  // --set on a system reaches its netlist the same way.
  EXPECT_EQ(run_json({"design", "accumulator", his_system(), "--set", "P_W=3e6"}, "sys_si"),
            run_json({"design", "accumulator", his_system(), "--set", "P_W=30 bar"}, "sys_units"));
  expect_input_error(run_cli({"design", "accumulator", "--precharge-pressure", "35barr", "--precharge-volume",
                              "3L", "--working-pressure", "50bar"}),
                     "--precharge-pressure = \"35barr\" has an unknown unit 'barr'");
  expect_input_error(run_cli({"design", "accumulator", "--precharge-pressure", "35bar", "--precharge-volume",
                              "3 bar", "--working-pressure", "50bar"}),
                     "--precharge-volume = \"3 bar\" has the dimension of pressure, expected volume");
  const json geometry_si =
      run_json({"design", "areas", "--lambda", "0.6", "--mu", "0.7", "--a-f", "3.4", "--b-m", "0.625",
                "--b-r", "1.875", "--l-f", "0.5", "--l-m", "0.5", "--l-r", "0.5"},
               "areas_si");
  const json geometry_units =
      run_json({"design", "areas", "--lambda", "0.6", "--mu", "0.7", "--a-f", "3400mm", "--b-m", "625 mm",
                "--b-r", "187.5cm", "--l-f", "500mm", "--l-m", "0.5m", "--l-r", "0.5"},
               "areas_units");
  EXPECT_EQ(geometry_si, geometry_units);
  expect_input_error(run_cli({"design", "areas", "--lambda", "0.6", "--mu", "0.7", "--a-f", "3.4 kg"}),
                     "--a-f = \"3.4 kg\" has the dimension of mass, expected length");
}

TEST(UnitsCli, ImplausibleBareNumberGetsANoteOnce) {
  const std::string netlist = write_temp("units_note.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
      {"name": "line", "type": "Pipe", "ports": {"a": "n", "b": "far"}, "params": {"length": 2, "diameter": 12}},
      {"name": "v2", "type": "Volume", "ports": {"a": "far"}, "params": {"volume": 1e-4}}]})");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", netlist},
        std::vector<std::string>{"impedance", netlist, "--ports", "n", "--sweep-hz", "1:10:4"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    const std::string note = "hydronet: note: " + netlist +
                             ": /components/1/params/diameter: Pipe 'line': diameter = 12 is far above the "
                             "typical 0.001..0.5 m for "
                             "this parameter; bare numbers are SI (m): did you mean \"12 mm\"?";
    EXPECT_TRUE(has(r.err, note)) << args[0] << ": " << r.err;
    EXPECT_EQ(r.err.find(note), r.err.rfind(note)) << "printed more than once: " << r.err;
  }
}

}  // namespace
}  // namespace hydronet::test
