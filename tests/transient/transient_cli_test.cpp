// hydronet transient: outputs, the failure path (samples kept and marked),
// and bad input (exit 2 naming the flag, the key and the rule).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::run_cli;
using test::source_path;

std::string quarter() { return source_path("netlists/systems/quarter_car_strut.json"); }
std::string his() { return source_path("netlists/systems/tri_axle_his.json"); }

TEST(TransientCli, CsvAndJsonHoldTheSameSeries) {
  const std::string dir = test::fresh_dir("transient_cli_series");
  const auto r =
      run_cli({"transient", quarter(), "--input", "bump:height=30 mm,length=0.4,start=1", "--t-end", "1",
               "--dt", "0.01", "--csv", dir + "/t.csv", "--json", dir + "/t.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sws."), std::string::npos) << r.out;
  const std::string csv = test::slurp(dir + "/t.csv");
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/t.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  ASSERT_EQ(j["time"].size(), 101u);
  EXPECT_EQ(j["units"]["time"], "s");
  EXPECT_EQ(csv.substr(0, 4), "t_s,");
  int rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, 102);  // header + 101 samples
  // The bump (30 mm) at 72 km/h: the strut compresses by a good part of it.
  double peak = 0;
  for (const auto& [name, series] : j["outputs"].items())
    if (name.rfind("sws.", 0) == 0)
      for (double v : series) peak = std::max(peak, std::fabs(v));
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(peak, 0.1);
}

TEST(TransientCli, FailedIntegrationKeepsTheSamplesAndSaysWhereItStopped) {
  const std::string dir = test::fresh_dir("transient_cli_fail");
  const auto r = run_cli({"transient", his(), "--input", "bump", "--t-end", "2", "--max-steps", "200",
                          "--json", dir + "/t.json", "--csv", dir + "/t.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the integration failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("max_steps = 200"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the state with the largest error is"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/t.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_NE(j["failure"].get<std::string>().find("failed at t"), std::string::npos);
  EXPECT_GT(j["time"].size(), 1u);
  EXPECT_LT(j["time"].back().get<double>(), 2.0);
}

TEST(TransientCli, BadInputIsRefusedNamingTheFlagAndTheRule) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string nl = source_path("netlists/examples/strut_accumulator_line.json");
  const std::vector<Case> cases = {
      {{"--input", "bump", "--t-end", "0"}, "--t-end: the end time is required"},
      {{"--input", "bump", "--t-end", "-1"}, "--t-end: t_end = -1 violates 0 < t_end"},
      {{"--input", "bump", "--t-end", "1", "--rtol", "0.5"}, "--rtol: rtol = 0.5 violates"},
      {{"--input", "bump", "--t-end", "1", "--dt", "2"}, "--dt: dt_output = 2 violates"},
      {{"--input", "bump", "--t-end", "1", "--max-order", "7"}, "--max-order: max_order = 7 violates"},
      {{"--input", "bump:hieght=1", "--t-end", "1"}, "--input: 'bump:hieght=1': unknown key 'hieght'"},
      {{"--input", "bump:height=12 bar", "--t-end", "1"}, "has the dimension of pressure, expected length"},
      {{"--input", "bump:height=20", "--t-end", "1"}, "height = 20 violates -10 <= height <= 10"},
      {{"--input", "bump:track=middle", "--t-end", "1"}, "track = 'middle' must be left, right or both"},
      {{"--input", "hump:height=1", "--t-end", "1"}, "unknown road event 'hump'"},
      {{"--input", "=step", "--t-end", "1"}, "expected a road event"},
      {{"--input", "table:file=/nonexistent.csv", "--t-end", "1"}, "/nonexistent.csv"},
      {{"--input", "src=step", "--t-end", "1"}, "the system has no netlist, so no sources"},
      {{"--input", "bump", "--t-end", "1", "--outputs", "sws.s,nope"}, "--outputs: no output named 'nope'"},
      {{"--input", "bump", "--t-end", "1", "--speed-kmh", "1e9"}, "--speed-kmh: speed_kmh = 1e+09 violates"},
      {{"--input", "bump", "--t-end", "1", "--model", "quadratic"},
       "--model: model = 'quadratic' is not one of nonlinear, linear"},
      {{"--input", "bump", "--t-end", "1", "--initial", "nosuch=1"}, "--initial: 'nosuch=1': no state named"},
      {{"--input", "bump", "--t-end", "1", "--initial", "body_bounce"}, "--initial: 'body_bounce': expected"},
  };
  const std::string q = source_path("netlists/systems/half_car.json");
  for (const Case& c : cases) {
    std::vector<std::string> args = {"transient",
                                     c.message.find("no sources") != std::string::npos ? q : quarter()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << c.message << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected: " << c.message << "\ngot: " << r.err;
  }
  // A netlist: its sources need waveforms; a road event has no meaning there.
  const auto none = run_cli({"transient", nl, "--t-end", "1"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("nothing drives the transient"), std::string::npos) << none.err;
  const auto road = run_cli({"transient", nl, "--t-end", "1", "--input", "bump"});
  EXPECT_EQ(road.exit_code, 2);
  EXPECT_NE(road.err.find("a netlist has no road"), std::string::npos) << road.err;
  const auto wrong = run_cli({"transient", nl, "--t-end", "1", "--input", "nosuch=step"});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("no component named 'nosuch'"), std::string::npos) << wrong.err;
}

TEST(TransientCli, PlotDrawsEveryFamilyWithUnitsOnItsAxes) {
  const std::string dir = test::fresh_dir("transient_cli_plot");
  const auto r =
      run_cli({"transient", his(), "--input", "bump:height=50 mm,track=left", "--t-end", "1", "--rtol",
               "1e-4", "--outputs", "roll_angle,heave_acceleration,sws.fl,sws.fr,tyre_force.tyre_fl",
               "--plot", dir + "/plots", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(test::slurp(dir + "/plots/plots.json"));
  std::vector<std::string> stems;
  for (const auto& f : m["figures"]) {
    stems.push_back(f["stem"]);
    for (const auto& ax : f["axes"]) {
      EXPECT_EQ(ax["xlabel"], "t [s]");
      EXPECT_NE(ax["ylabel"].get<std::string>().find('['), std::string::npos) << f["stem"];
    }
    for (const auto& file : f["files"])
      EXPECT_FALSE(test::slurp(dir + "/plots/" + file.get<std::string>()).empty()) << file;
  }
  EXPECT_EQ(stems, (std::vector<std::string>{"transient_body", "transient_sws", "transient_tyre_force"}));
  // The body figure has two panels: m s^-2 and rad.
  EXPECT_EQ(m["figures"][0]["axes"].size(), 2u);
}

TEST(TransientCli, ListOutputsNamesTheNetworkPressures) {
  const auto r = run_cli({"transient", his(), "--list-outputs"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("roll_angle"), std::string::npos);
  EXPECT_NE(r.out.find("pressure."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(on request)"), std::string::npos);
}

// A law's failure (the accumulator's gas fully compressed by a constant flow
// near t = 0.56 s) ends the run like any other: exit 2, the samples kept, the
// message naming the time, the component and its state. The linear model has
// no such limit; an initial state drains a charged volume with no source.
TEST(TransientCli, LawFailureEndsTheRunNamingTheComponent) {
  const std::string nl = test::write_temp(
      "acc_full.json",
      R"({"fluid":{"density":900,"kinematic_viscosity":3.2e-5,"bulk_modulus":1e9},"components":[)"
      R"({"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":1e-3}},)"
      R"({"name":"acc","type":"Accumulator","ports":{"a":"n"},"params":{"precharge_pressure":1e6,)"
      R"("precharge_volume":1e-3,"working_pressure":2e6,"gas_law":"polytropic"}},)"
      R"({"name":"o","type":"Orifice","ports":{"a":"n","b":"tank"},"params":{"area":1e-7,"operating_flow":0,)"
      R"("transition_pressure_drop":1e3}}]})");
  const std::string dir = test::fresh_dir("transient_cli_law");
  const auto r = run_cli({"transient", nl, "--input", "src=step:rise=1e-3", "--t-end", "1", "--json",
                          dir + "/t.json", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the integration failed at t = 0.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Accumulator 'acc' at t = 0.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gas volume"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/t.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_EQ(j["model"], "nonlinear");
  EXPECT_GT(j["time"].size(), 100u);
  const auto lin = run_cli(
      {"transient", nl, "--input", "src=step:rise=1e-3", "--t-end", "1", "--model", "linear", "--quiet"});
  EXPECT_EQ(lin.exit_code, 0) << lin.err;
  const auto drain = run_cli({"transient", nl, "--initial", "pressure.n=1e6", "--t-end", "1", "--outputs",
                              "pressure.n", "--json", dir + "/d.json", "--quiet"});
  ASSERT_EQ(drain.exit_code, 0) << drain.err;
  const nlohmann::json d = nlohmann::json::parse(test::slurp(dir + "/d.json"));
  const auto& p = d["outputs"]["pressure.n"];
  EXPECT_EQ(p[0].get<double>(), 1e6);
  EXPECT_LT(p.back().get<double>(), p[0].get<double>());  // it drains through the orifice
  EXPECT_GT(p.back().get<double>(), -1e6);
}

TEST(TransientCli, CompareRunsTheSameInputsOnBothSystems) {
  // The conventional and the HIS truck in one step steer: the table puts each
  // output's peaks side by side; each system's series equals its own run.
  const std::string dir = test::fresh_dir("transient_cli_compare");
  const std::string tucs = source_path("netlists/systems/tri_axle_tucs.json");
  const std::vector<std::string> common{
      "--input",   "step_steer:ay=2",           "--t-end", "2", "--dt", "0.02",
      "--outputs", "roll_angle,lltr.front_axle"};
  std::vector<std::string> both{"transient",        tucs,    "--compare",      his(), "--json",
                                dir + "/both.json", "--csv", dir + "/both.csv"};
  both.insert(both.end(), common.begin(), common.end());
  const auto r = run_cli(both);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("peak tri_axle_tucs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("roll_angle"), std::string::npos) << r.out;
  std::vector<std::string> one{"transient", his(), "--json", dir + "/his.json", "--quiet"};
  one.insert(one.end(), common.begin(), common.end());
  ASSERT_EQ(run_cli(one).exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/both.json"));
  const nlohmann::json h = nlohmann::json::parse(test::slurp(dir + "/his.json"));
  ASSERT_EQ(j["systems"].size(), 2u);
  EXPECT_EQ(j["systems"][1]["outputs"], h["outputs"]);
  // The HIS rolls less than the conventional truck.
  double peak_tucs = 0, peak_his = 0;
  for (double v : j["systems"][0]["outputs"]["roll_angle"]) peak_tucs = std::max(peak_tucs, std::fabs(v));
  for (double v : j["systems"][1]["outputs"]["roll_angle"]) peak_his = std::max(peak_his, std::fabs(v));
  EXPECT_LT(peak_his, peak_tucs);
  EXPECT_EQ(test::slurp(dir + "/both.csv").substr(0, 31), "t_s,tri_axle_tucs:roll_angle,tr");
  // A netlist is not a system to compare.
  const auto bad =
      run_cli({"transient", tucs, "--compare", source_path("netlists/circuits/quarter_car_strut.json"),
               "--input", "bump", "--t-end", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--compare"), std::string::npos) << bad.err;
}

TEST(TransientCli, SingularStartNamesTheUndeterminedState) {
  // A pressure step across a pure square-law orifice: at zero flow dp/dq = 0,
  // so the consistent start after the step has a singular iteration matrix.
  const std::string net = test::write_temp("square_orifice.json", R"({
    "fluid": {"density": 900, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1e9},
    "components": [
      {"name": "src", "type": "PressureSource", "ports": {"a": "tank", "b": "n"}, "params": {"pressure": 1e6}},
      {"name": "o", "type": "Orifice", "ports": {"a": "n", "b": "tank"}, "params": {"area": 1e-6, "operating_flow": 0}}]})");
  const std::string dir = test::fresh_dir("transient_cli_singular");
  const auto r =
      run_cli({"transient", net, "--input", "src=step:t0=0.01", "--t-end", "0.1", "--json", dir + "/t.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the integration failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the iteration matrix is singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("transition_pressure_drop"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/t.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
}

}  // namespace
}  // namespace hydronet
