// The transient's lateral inputs and tyre lift-off against the static solve of
// handling() (a different formulation: one dense solve per straight piece, no
// time integration): a slow turn, held until it settles, must end on the
// static roll, tyre loads and LLTR; with lift-off, the static first wheel
// lifts and the weight is kept. The lift instant against the linear run's
// zero crossing.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <hydronet/analysis/handling.hpp>
#include <hydronet/analysis/transient.hpp>
#include <hydronet/base/constants.hpp>
#include <hydronet/components/register.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

SystemModel load(const char* name) {
  return System::load(test::source_path(std::string("netlists/systems/") + name)).build(default_registry());
}

const std::vector<double>& series(const TransientResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.names.size(); ++i)
    if (r.names[i] == name) return r.values[i];
  ADD_FAILURE() << "no output " << name;
  return r.time;
}

// The static solve at one a_y without P-delta (the transient has none).
HandlingResult static_at(const SystemModel& sys, double ay) {
  HandlingOptions o;
  o.p_delta = false;
  o.ay_max = ay;
  o.table_points = 2;
  return handling(sys, o);
}

class SteadyTurn : public ::testing::TestWithParam<const char*> {};

TEST_P(SteadyTurn, SettlesOnTheStaticSolve) {
  const SystemModel sys = load(GetParam());
  const double ay = 3.0;  // 0.31 g, every wheel on the ground
  TransientOptions o;
  o.t_end = 12;
  o.dt_output = 0.05;
  o.model = "linear";  // the static solve is the linear model's; the gas law's own limit is tested apart
  const TransientResult r = transient(sys, parse_transient_inputs({"turn:ay=3,ramp=2"}), o);
  ASSERT_TRUE(r.complete) << r.failure;
  const HandlingResult h = static_at(sys, ay);
  ASSERT_TRUE(h.lifts.empty() || h.first_lift_ay > ay);
  const double roll = series(r, "roll_angle").back();
  EXPECT_NEAR(roll, h.roll.back(), 1e-4 * h.roll.back());
  EXPECT_NEAR(roll, h.roll_gradient * ay, 1e-4 * h.roll.back());
  for (std::size_t t = 0; t < h.tyres.size(); ++t)
    EXPECT_NEAR(series(r, "tyre_load." + h.tyres[t]).back(), h.tyre_load[t].back(), 1e-5 * h.weight)
        << h.tyres[t];
  for (std::size_t a = 0; a < h.axles.size(); ++a)
    EXPECT_NEAR(series(r, "lltr." + h.axles[a]).back(), h.lltr[a].back(), 1e-4) << h.axles[a];
  // Every sample: the tyre loads sum to the weight plus the vertical inertia
  // (zero here: a_y loads no heave), to the integration's tolerance.
  const auto& heave = series(r, "heave_acceleration");
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    double sum = 0;
    for (const auto& t : h.tyres) sum += series(r, "tyre_load." + t)[k];
    EXPECT_NEAR(sum, h.weight, 1e-4 * h.weight) << "t = " << r.time[k];
    EXPECT_NEAR(heave[k], 0.0, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Trucks, SteadyTurn, ::testing::Values("tri_axle_tucs.json", "tri_axle_his.json"));

TEST(LiftOff, SlowTurnLiftsTheStaticFirstWheelAndKeepsTheWeight) {
  // TUCS without P-delta: the static solve lifts tyre_rl first (0.551 g), then
  // tyre_fl with the rollover (0.581 g). A slow ramp, held: just below the
  // first lift nothing lifts and the loads are the static ones; at 0.565 g the
  // static first wheel is off, no load is below zero and the loads still sum
  // to the weight. (The settled state past a lift is not compared with the
  // static solve: when tyre_rl lifts, the walking beam rocks and tyre_ml
  // lifts too and stays off, an equilibrium the static piecewise solve, which
  // lifts one wheel at a time, does not take; docs/handling.md.)
  const SystemModel sys = load("tri_axle_tucs.json");
  const HandlingResult h0 = static_at(sys, 0.565 * standard_gravity);
  ASSERT_EQ(h0.lifts.size(), 2u);
  const std::string first = h0.lifts[0].tyre;
  TransientOptions o;
  o.t_end = 40;
  o.dt_output = 0.05;
  o.tyre_lift_off = true;
  for (double fraction : {0.98, 1.0}) {
    const double ay = fraction < 1 ? fraction * h0.lifts[0].ay : 0.565 * standard_gravity;
    const HandlingResult h = static_at(sys, ay);
    const TransientResult r =
        transient(sys, parse_transient_inputs({"turn:ay=" + test::num(ay) + ",ramp=25"}), o);
    ASSERT_TRUE(r.complete) << r.failure;
    double sum = 0;
    for (std::size_t t = 0; t < h.tyres.size(); ++t) {
      const auto& n = series(r, "tyre_load." + h.tyres[t]);
      for (double v : n) ASSERT_GE(v, 0.0) << h.tyres[t];
      sum += n.back();
      if (fraction < 1) {
        EXPECT_NEAR(n.back(), h.tyre_load[t].back(), 1e-5 * h.weight) << h.tyres[t];
        EXPECT_EQ(series(r, "lift." + h.tyres[t]).back(), 0.0) << h.tyres[t];
      }
    }
    // Past the lift the hanging wheels still swing at 40 s (sum N = W + the
    // wheels' inertia): 1e-3 of the weight; before it 1e-5.
    EXPECT_NEAR(sum, h.weight, (fraction < 1 ? 1e-5 : 1e-3) * h.weight) << "a_y " << ay;
    if (fraction == 1.0) {
      EXPECT_EQ(series(r, "lift." + first).back(), 1.0);
    }
  }
}

TEST(LiftOff, TheWheelLiftsWhereTheLinearLoadCrossesZero) {
  // Up to the first lift the two runs are the same system; the lift instant is
  // IDA's root of the load, the linear run's zero crossing is interpolated
  // between its samples (dt 1 ms, the load nearly linear there).
  const SystemModel sys = load("tri_axle_tucs.json");
  const HandlingResult h = static_at(sys, 0.565 * standard_gravity);
  const std::string tyre = h.lifts[0].tyre;
  TransientOptions o;
  o.t_end = 1.0;
  o.dt_output = 1e-3;
  o.outputs = {"tyre_load." + tyre};
  const TransientInputs in = parse_transient_inputs({"step_steer:ay=6.5,rise=0.3"});
  const TransientResult lin = transient(sys, in, o);
  o.tyre_lift_off = true;
  o.outputs.push_back("lift." + tyre);
  const TransientResult lift = transient(sys, in, o);
  ASSERT_TRUE(lin.complete && lift.complete);
  const auto& n = lin.values[0];
  std::size_t k = 1;
  while (k < n.size() && n[k] > 0) ++k;
  ASSERT_LT(k, n.size()) << "the linear run never unloads " << tyre;
  const double t_cross = lin.time[k - 1] + (lin.time[k] - lin.time[k - 1]) * n[k - 1] / (n[k - 1] - n[k]);
  std::size_t first_lifted = 0;
  while (first_lifted < lift.time.size() && lift.values[1][first_lifted] == 0.0) ++first_lifted;
  ASSERT_LT(first_lifted, lift.time.size());
  EXPECT_LE(lift.time[first_lifted - 1], t_cross);
  EXPECT_GE(lift.time[first_lifted], t_cross);
  for (std::size_t j = 0; j + 1 < first_lifted; ++j)
    EXPECT_NEAR(lift.values[0][j], n[j], 1e-5 * h.weight) << "t = " << lin.time[j];
}

TEST(LateralTransient, RefusedWithoutTheLateralBlockOrOnANetlist) {
  const SystemModel quarter = load("quarter_car_strut.json");
  const std::string e =
      test::input_error([&] { transient(quarter, parse_transient_inputs({"turn:ay=1"}), {}); }).what();
  EXPECT_NE(e.find("has no \"lateral\" block"), std::string::npos) << e;
  const Network net = test::build_text(
      R"({"components": [{"name": "src", "type": "FlowSource", "ports": {"a": "tank", "b": "n1"},
          "params": {"flow": 1e-4}}, {"name": "v", "type": "Valve", "ports": {"a": "n1", "b": "tank"},
          "params": {"loss_coefficient": 1e9}}]})");
  const std::string e2 =
      test::input_error([&] { transient(net, parse_transient_inputs({"step_steer:ay=1"}), {}); }).what();
  EXPECT_NE(e2.find("a netlist has no vehicle"), std::string::npos) << e2;
}

}  // namespace
}  // namespace hydronet
