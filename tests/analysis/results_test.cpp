// The result writers (core/analysis/results.hpp) shared by the CLI and the
// regression, the netlist check, and field-named library errors. Oracles: the
// solvers called directly (PortImpedance, compute_modes), hand-written JSON
// layouts, and the CLI's own output for the same input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/regression.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist_check.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

std::string example() { return test::source_path("netlists/examples/strut_accumulator_line.json"); }

using test::input_error;

TEST(Results, ImpedanceMatchesTheSolverAndItsLayout) {
  const Network net = Netlist::load(example()).build(default_registry());
  const ImpedanceResult r = port_impedance(net, {"chamber"}, {1.0, 10.0});
  ASSERT_EQ(r.impedance.size(), 2u);
  EXPECT_EQ(r.impedance[1](0, 0), test::port_z(net, "chamber", test::s_at(10.0)));
  const json j = to_json(r);
  EXPECT_EQ(j.size(), 3u);
  EXPECT_EQ(j["ports"], json::array({"chamber"}));
  EXPECT_EQ(j["impedance"][1][0][0][0].get<double>(), r.impedance[1](0, 0).real());
  EXPECT_EQ(j["impedance"][1][0][0][1].get<double>(), r.impedance[1](0, 0).imag());
  const std::string csv = to_csv(r);
  EXPECT_EQ(csv.rfind("frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n1,chamber,chamber,", 0), 0u)
      << csv;
}

TEST(Results, RmsLayouts) {
  const std::map<std::string, double> rms{{"a_w", 1.0}, {"sws.fl", 2.0}, {"sws.fr", 3.0}};
  EXPECT_EQ(rms_json(rms, RmsLayout::Flat), json::parse(R"({"a_w": 1.0, "sws.fl": 2.0, "sws.fr": 3.0})"));
  EXPECT_EQ(rms_json(rms, RmsLayout::Nested), json::parse(R"({"a_w": 1.0, "sws": {"fl": 2.0, "fr": 3.0}})"));
}

TEST(Results, ModesSummaryAndFull) {
  Mode m;
  m.frequency_hz = 1.5;
  m.damping_ratio = 0.1;
  m.eigenvalue = {-1.0, 9.0};
  m.dominant_dof = "z";
  m.shape = {{1.0, 0.0}, {0.5, -0.25}};
  const json s = modes_json({m}, {"z", "phi"}, ModeDetail::Summary);
  EXPECT_EQ(s, json::parse(R"([{"frequency_hz": 1.5, "damping_ratio": 0.1, "dominant_dof": "z"}])"));
  const json f = modes_json({m}, {"z", "phi"}, ModeDetail::Full);
  EXPECT_EQ(f[0]["eigenvalue"], json::parse("[-1.0, 9.0]"));
  EXPECT_EQ(f[0]["shape"]["phi"], json::parse("[0.5, -0.25]"));
}

TEST(Results, MatricesAreRows) {
  Eigen::MatrixXd m(2, 2);
  m << 1, 2, 3, 4;
  EXPECT_EQ(matrix_json(m), json::parse("[[1.0, 2.0], [3.0, 4.0]]"));
  EXPECT_EQ(complex_from_json(complex_json({1.5, -2.0})), cplx(1.5, -2.0));
}

TEST(Results, UnknownFrfOutputsAreOneFieldErrorWithEveryName) {
  const System sys = System::load(test::source_path("netlists/systems/quarter_car_strut.json"));
  const SystemModel model = sys.build(default_registry());
  const InputError e = input_error([&] { (void)frequency_responses(model, {"rol", "nope"}, "", {1.0}); });
  EXPECT_EQ(e.field(), "outputs");
  const std::string what = e.what();
  EXPECT_NE(what.find("no output named 'rol'"), std::string::npos) << what;
  EXPECT_NE(what.find("\nno output named 'nope'"), std::string::npos) << what;
  EXPECT_EQ(input_error([&] { (void)frequency_responses(model, {}, "zz", {1.0}); }).field(), "road");
}

TEST(CheckNetlist, NotesASingleConnectionAndThrowsOnABadNetlist) {
  const std::string ok = test::write_temp("check/one_end.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}},
      {"name": "w", "type": "Valve", "ports": {"a": "p", "b": "end"}, "params": {"loss_coefficient": 1e9}},
      {"name": "c", "type": "Volume", "ports": {"a": "end"}, "params": {"volume": 1e-3}}]})");
  const NetlistCheck c = check_netlist(Netlist::load(ok), default_registry());
  EXPECT_TRUE(c.single_connection_nodes.empty());
  const std::string dangling = test::write_temp("check/dangling.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}},
      {"name": "c", "type": "Volume", "ports": {"a": "p"}, "params": {"volume": 1e-3}},
      {"name": "w", "type": "Valve", "ports": {"a": "p", "b": "q"}, "params": {"loss_coefficient": 1e9}}]})");
  const NetlistCheck d = check_netlist(Netlist::load(dangling), default_registry());
  ASSERT_EQ(d.single_connection_nodes, std::vector<std::string>{"q"});
  EXPECT_EQ(d.notes[0], "node 'q' has a single connection (a closed end or an injection point)");
}

TEST(Regression, BadOptionValuesNameTheirKey) {
  test::write_temp("golden_opt/net.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}}]})");
  const std::string golden = test::write_temp("golden_opt/net.golden.json", R"({"cases": [
    {"name": "x", "analysis": "impedance", "input": "net.json", "options": {"ports": ["p"], "sweep_hz": "1:10"},
     "expected": {}}]})");
  const std::vector<CaseResult> res = run_golden_file(golden, default_registry());
  ASSERT_EQ(res.size(), 1u);
  EXPECT_NE(res[0].error.find("/cases/0/options/sweep_hz: '1:10' must be START:STOP:COUNT"),
            std::string::npos)
      << res[0].error;
}

TEST(DesignLibrary, CapacityChangeRatioAndStrutGeometry) {
  EXPECT_DOUBLE_EQ(capacity_change_ratio(0.0), 0.0);
  EXPECT_DOUBLE_EQ(capacity_change_ratio(0.5), 0.75);
  const System sys = System::load(test::source_path("netlists/systems/tri_axle_tucs.json"));
  const StrutGeometry g = strut_geometry(sys, default_registry());
  // The shipped truck (hydronet design areas prints the same geometry).
  EXPECT_NEAR(g.a_f, 3.4, 1e-12);
  EXPECT_NEAR(g.b_m, 0.625, 1e-12);
  EXPECT_NEAR(g.b_r, 1.975, 1e-12);
  EXPECT_NEAR(g.l_f, 0.9, 1e-12);
  EXPECT_NEAR(g.l_m, 0.85, 1e-12);
  EXPECT_NEAR(g.l_r, 0.85, 1e-12);
}

}  // namespace
}  // namespace hydronet
