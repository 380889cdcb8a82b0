// handling(): the static lateral solve against closed forms of the roll-plane
// half car (statics of a rigid car, the two-DOF roll model by hand), the
// weight identity at every a_y, and the lateral block's messages.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <hydronet/analysis/handling.hpp>
#include <hydronet/base/constants.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/vehicle.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

constexpr double g = standard_gravity;

// The half car's numbers (netlists/vehicles/half_car_roll.json).
constexpr double m_s = 800, m_u = 80, l_s = 0.7, l_t = 0.75, h_s = 0.55, h_rc = 0.1, r_w = 0.3;

// The half car as a system, with parameter overrides `params` (JSON members).
SystemModel half_car(const std::string& params = "") {
  const std::string path =
      test::write_temp("half_car_handling.json",
                       "{\"vehicle\": \"" + test::source_path("netlists/vehicles/half_car_roll.json") +
                           "\", \"parameters\": {" + params + "}}");
  return System::load(path).build(default_registry(), SystemBuildOptions::frequency_domain());
}

TEST(Handling, RigidCarTipsAtHalfTrackOverCgHeight) {
  // Springs and tyres 1e5 times stiffer: the car is rigid, both wheels carry
  // W/2 at rest and the inner one is unloaded when (M h) a_y = W l_t, with h
  // the whole car's CG height. Then it pivots on the outer wheel: no more a_y.
  const SystemModel sys = half_car("\"k_s\": 2.5e9, \"k_t\": 2e10");
  const double h = (m_s * h_s + m_u * r_w) / (m_s + m_u);
  for (bool p_delta : {false, true}) {
    HandlingOptions o;
    o.p_delta = p_delta;
    const HandlingResult r = handling(sys, o);
    EXPECT_NEAR(r.first_lift_ay / g, l_t / h, 1e-5 * l_t / h) << "p_delta " << p_delta;
    EXPECT_NEAR(r.rollover_ay / g, l_t / h, 1e-5 * l_t / h) << "p_delta " << p_delta;
    ASSERT_EQ(r.lifts.size(), 1u);
    EXPECT_EQ(r.lifts[0].tyre, "tyre_l");  // a_y > 0 (a left turn) unloads the left wheel
  }
}

TEST(Handling, HalfCarRollAndLoadTransferMatchTheTwoDofRollModel) {
  // Roll plane: body roll phi_b about the roll centre on the suspension roll
  // stiffness K_s = 2 k_s l_s^2, axle roll phi_a on the tyres' K_t = 2 k_t l_t^2:
  //   K_s (phi_b - phi_a) - m_s g (h_s - h_rc) phi_b = m_s (h_s - h_rc) a_y
  //   K_t phi_a - K_s (phi_b - phi_a) - c_a g phi_a = c_a a_y,  c_a = m_s h_rc + m_u r_w
  // (the g terms with P-delta). The ground moment K_t phi_a = dN 2 l_t.
  const SystemModel sys = half_car();
  const double ks = 2 * 25000.0 * l_s * l_s, kt = 2 * 200000.0 * l_t * l_t;
  const double cs = m_s * (h_s - h_rc), ca = m_s * h_rc + m_u * r_w, w = (m_s + m_u) * g;
  for (bool p_delta : {false, true}) {
    const double pd = p_delta ? g : 0.0;
    // [ks - cs pd, -ks; -ks, kt + ks - ca pd] [phi_b; phi_a] = [cs; ca] per unit a_y (Cramer).
    const double a11 = ks - cs * pd, a12 = -ks, a22 = kt + ks - ca * pd;
    const double det = a11 * a22 - a12 * a12;
    const double phi_b = (cs * a22 - a12 * ca) / det, phi_a = (a11 * ca - a12 * cs) / det;
    HandlingOptions o;
    o.p_delta = p_delta;
    o.ay_max = 0.2 * g;
    o.table_points = 5;
    const HandlingResult r = handling(sys, o);
    EXPECT_NEAR(r.roll_gradient, phi_b, 1e-9 * phi_b) << "p_delta " << p_delta;
    ASSERT_EQ(r.lltr.size(), 1u);
    for (std::size_t k = 0; k < r.ay.size(); ++k) {
      const double lltr = kt * phi_a * r.ay[k] / l_t / w;  // dN 2 / W
      EXPECT_NEAR(r.lltr[0][k], lltr, 1e-9) << "row " << k << " p_delta " << p_delta;
      EXPECT_NEAR(r.roll[k], phi_b * r.ay[k], 1e-12);
    }
    // Without P-delta the ground moment is the overturning moment: statics alone.
    if (!p_delta) {
      EXPECT_NEAR(kt * phi_a, m_s * h_s + m_u * r_w, 1e-9 * kt * phi_a);
    }
    EXPECT_DOUBLE_EQ(r.roll_share[0], 1.0);
  }
}

TEST(Handling, TyreLoadsSumToTheWeightAtEveryLateralAcceleration) {
  // Vertical equilibrium: a lateral acceleration moves load from side to side
  // and lifts wheels, it adds no vertical force. Weight from the masses.
  const SystemModel sys = System::load(test::source_path("netlists/systems/tri_axle_his.json"))
                              .build(default_registry(), SystemBuildOptions::frequency_domain());
  const double weight = (20000.0 + 600.0 + 1100.0 + 1100.0) * g;
  HandlingOptions o;
  o.ay_max = 0.6 * g;
  o.table_points = 61;
  const HandlingResult r = handling(sys, o);
  EXPECT_NEAR(r.weight, weight, 1e-9 * weight);
  ASSERT_FALSE(r.lifts.empty());
  ASSERT_TRUE(std::isfinite(r.rollover_ay));
  EXPECT_LE(r.first_lift_ay, r.rollover_ay);
  int rows = 0;
  for (std::size_t k = 0; k < r.ay.size(); ++k) {
    if (r.ay[k] > r.rollover_ay) break;
    double sum = 0;
    for (const auto& t : r.tyre_load) {
      EXPECT_GE(t[k], -1e-9 * weight) << "row " << k;
      sum += t[k];
    }
    EXPECT_NEAR(sum, weight, 1e-9 * weight) << "row " << k;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  // The roll moment shares add up to one and every axle takes some.
  double total = 0;
  for (double s : r.roll_share) {
    EXPECT_GT(s, 0.0);
    total += s;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_LT(r.circuit_convergence, 1e-4);  // the circuit at 1e-6 Hz is at its static limit
}

TEST(Handling, StaticLoadSharesKeepTheYawMomentZero) {
  // Two-axle check of the sprung shares: the half car has one axle, share 1,
  // and the roll axis is its roll centre.
  const SystemModel sys = half_car();
  const StaticState st = static_state(sys);
  const LateralLoad lat = lateral_load(sys.vehicle, st.tyre_loads);
  ASSERT_EQ(lat.share.size(), 1u);
  EXPECT_DOUBLE_EQ(lat.share[0], 1.0);
  EXPECT_DOUBLE_EQ(lat.roll_axis_height, h_rc);
  EXPECT_NEAR(st.tyre_loads.sum(), (m_s + m_u) * g, 1e-9 * (m_s + m_u) * g);
}

TEST(Handling, VehicleWithoutLateralBlockIsRefusedByName) {
  const SystemModel sys = System::load(test::source_path("netlists/systems/quarter_car_strut.json"))
                              .build(default_registry(), SystemBuildOptions::frequency_domain());
  const InputError e = test::input_error([&] { handling(sys); });
  EXPECT_NE(std::string(e.what()).find("has no \"lateral\" block"), std::string::npos) << e.what();
}

TEST(Handling, BadLateralBlockNamesThePointerAndTheRule) {
  const std::string text = test::slurp(test::source_path("netlists/vehicles/half_car_roll.json"));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  {
    const InputError e = test::input_error([&] {
      Vehicle::parse(with("\"body\": \"axle\",\n    \"cg_height\"", "\"body\": \"body\",\n    \"cg_height\""),
                     "v.json")
          .build();
    });
    EXPECT_NE(std::string(e.what()).find("/lateral/axles/0/body"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must name an axle body"), std::string::npos) << e.what();
  }
  {
    const InputError e = test::input_error(
        [&] { Vehicle::parse(with("\"cg_height\": \"$h_s\"", "\"cg_height\": -1.0"), "v.json").build(); });
    EXPECT_NE(std::string(e.what()).find("cg_height"), std::string::npos) << e.what();
  }
  {
    const InputError e = test::input_error(
        [&] { Vehicle::parse(with("\"sprung\": {", "\"spring\": 1, \"sprung\": {"), "v.json").build(); });
    EXPECT_NE(std::string(e.what()).find("spring"), std::string::npos) << e.what();
  }
}

TEST(Handling, OptionsAreChecked) {
  const SystemModel sys = half_car();
  HandlingOptions o;
  o.table_points = 1;
  EXPECT_NE(std::string(test::input_error([&] { handling(sys, o); }).what()).find("2 <= table_points"),
            std::string::npos);
  o = {};
  o.ay_max = -1;
  EXPECT_NE(std::string(test::input_error([&] { handling(sys, o); }).what()).find("0 < ay_max"),
            std::string::npos);
}

}  // namespace
}  // namespace hydronet
