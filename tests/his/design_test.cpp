// HIS design rules (Ding et al. 2016 sec. 5.2-5.3, core/analysis/design.hpp) against
// the paper's printed numbers and oracles written here:
//  * accumulator capacity C = P_P V_P/(gamma P_W^2), the Fig. 7 numbers, the
//    volume-change -> capacity-change rule, the P_W < P_P refusal;
//  * area ratios: lambda_f = 1 + 2 mu (1 - lambda) zeroes sum S^ (areas built
//    here from the ratios); the pitch and roll factors equal the numeric
//    incompressible-limit stiffness K(2,2), K(3,3) times C/(2 S_fT^2) of a
//    netlist whose cylinders are given by those areas;
//  * gas-volume rule: displaced volume (sum S~ l) phi, limit V_W / sum S~ l;
//  * inverse roll-frequency design: the value found reproduces the target
//    when set independently; an unreachable target gives the nearest bound;
//  * the HIS raises the body roll frequency above the conventional truck's
//    (1.687 Hz in the paper).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "his/his_fixture.hpp"
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

const double kAf = 3.4, kBm = 0.625, kBr = 1.975, kLf = 0.90, kLm = 0.85, kLr = 0.85;

System his() { return System::load(source_path("netlists/systems/tri_axle_his.json")); }
double param(const System& sys, const char* name) { return sys.netlist()->parameters().at(name).value; }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

TEST(Design, AccumulatorReproducesThePaperNumbers) {
  // Fig. 7: P_P = 1 MPa, V_P = 3 L, gamma 1.4.
  const AccumulatorDesign at_pp = accumulator_design(1e6, 3e-3, 1e6);
  EXPECT_NEAR(at_pp.capacity, 3e-3 / (1.4 * 1e6), 1e-24);
  EXPECT_NEAR(at_pp.capacity, 2.1429e-9, 0.00005e-9);  // printed -2.143e-9
  EXPECT_DOUBLE_EQ(at_pp.gas_volume, 3e-3);
  EXPECT_NEAR(at_pp.volume_change_ratio, 0.0, 1e-15);
  EXPECT_NEAR(at_pp.capacity_change_ratio, 0.0, 1e-15);

  // V_W = V_P/2 (volume change 50 %): P_W = 2 MPa, capacity change 75 %.
  const AccumulatorDesign at_2 = accumulator_design(1e6, 3e-3, 2e6);
  EXPECT_NEAR(at_2.capacity, 1e6 * 3e-3 / (1.4 * 4e12), 1e-25);
  EXPECT_NEAR(at_2.capacity, 5.357e-10, 0.0005e-10);  // printed -5.357e-10
  EXPECT_DOUBLE_EQ(at_2.gas_volume, 1.5e-3);
  EXPECT_NEAR(at_2.volume_change_ratio, 0.5, 1e-15);
  EXPECT_NEAR(at_2.capacity_change_ratio, 0.75, 1e-15);
  // eta_C = 1 - C_W/C_P, with C_P the capacity at P_W = P_P.
  EXPECT_NEAR(at_2.capacity_change_ratio, 1.0 - at_2.capacity / at_pp.capacity, 1e-15);
  // eta_C = 1 - (1 - eta_V)^2 over the whole range (Fig. 8), any P_P.
  for (double pp : {1e6, 4e6, 7e6})
    for (double ev : {0.1, 0.25, 0.4}) {
      const AccumulatorDesign a = accumulator_design(pp, 3e-3, pp / (1 - ev));
      EXPECT_NEAR(a.volume_change_ratio, ev, 1e-14);
      EXPECT_NEAR(a.capacity_change_ratio, 1 - (1 - ev) * (1 - ev), 1e-14);
      // C_W = (1 - eta_C) V_P / (gamma P_P).
      EXPECT_NEAR(a.capacity / ((1 - a.capacity_change_ratio) * 3e-3 / (1.4 * pp)), 1.0, 1e-13);
    }
  // Sec. 5.4 case (P_P 2 MPa, P_W 3.5 MPa, V_P 3 L): 3.4985e-10.
  EXPECT_NEAR(accumulator_design(2e6, 3e-3, 3.5e6).capacity, 3.4985e-10, 0.00005e-10);
  // gamma is honoured.
  EXPECT_NEAR(accumulator_design(1e6, 3e-3, 1e6, 1.0).capacity, 3e-9, 1e-24);
}

TEST(Design, AccumulatorRefusesWorkingPressureBelowPrecharge) {
  const std::string e = error_of([] { accumulator_design(2e6, 3e-3, 1.5e6); });
  EXPECT_NE(
      e.find("working_pressure = 1.5e+06 Pa violates working_pressure >= precharge_pressure = 2e+06 Pa"),
      std::string::npos)
      << e;
  EXPECT_FALSE(error_of([] { accumulator_design(0, 3e-3, 1e6); }).empty());
  EXPECT_FALSE(error_of([] { accumulator_design(1e6, -3e-3, 1e6); }).empty());
  EXPECT_FALSE(error_of([] { accumulator_design(1e6, 3e-3, 1e6, 0.5); }).empty());
  // Not finite or subnormal: named by field, never a NaN capacity.
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e-320}) {
    EXPECT_NE(error_of([&] { accumulator_design(bad, 3e-3, 1e6); }).find("precharge_pressure = "),
              std::string::npos);
    EXPECT_NE(error_of([&] { accumulator_design(1e6, bad, 1e6); }).find("precharge_volume = "),
              std::string::npos);
    EXPECT_NE(error_of([&] { accumulator_design(1e6, 3e-3, bad); }).find("working_pressure = "),
              std::string::npos);
  }
  // Each value in range, the capacity beyond double range.
  EXPECT_FALSE(error_of([] { accumulator_design(1e-300, 1e-300, 1e300); }).empty());
}

// The areas the ratios describe, for S_fT: (S_fT, S_fB, S_iT, S_iB).
struct Areas {
  double ft, fb, rt, rb;
};
Areas areas_from(double lambda_f, double lambda, double mu, double s_ft) {
  return {s_ft, lambda_f * s_ft, mu * s_ft, lambda * mu * s_ft};
}

TEST(Design, AreaRatioRuleZeroesTheSumOfAreaDifferences) {
  for (double lambda : {0.4, 0.6, 0.8, 1.0, 1.3, 2.0})
    for (double mu : {0.3, 0.5, 0.7, 1.0}) {
      const AreaRatioDesign d = area_ratio_design(lambda, mu, kAf, kBm, kBr, kLf, kLm, kLr);
      EXPECT_DOUBLE_EQ(d.lambda_f, 1 + 2 * mu * (1 - lambda));
      const Areas a = areas_from(d.lambda_f, lambda, mu, 5e-3);
      const double sum_hat = (a.fb - a.ft) + 2 * (a.rb - a.rt);
      EXPECT_LT(std::abs(sum_hat), 1e-15 * a.ft) << lambda << " " << mu;
      // The factors written out with the areas (no ratios): pitch
      // (S^_f a_f - S^_m b_m - S^_r b_r)^2 and roll (sum S~_i l_i)^2 over S_fT^2.
      const double pitch = ((a.fb - a.ft) * kAf - (a.rb - a.rt) * (kBm + kBr)) / a.ft;
      const double roll = ((a.fb + a.ft) * kLf + (a.rb + a.rt) * (kLm + kLr)) / a.ft;
      EXPECT_NEAR(d.pitch_factor, pitch * pitch, 1e-12 * (1 + pitch * pitch));
      EXPECT_NEAR(d.roll_factor, roll * roll, 1e-12 * roll * roll);
    }
  // lambda = 1 (equal chambers at the rear) forces lambda_f = 1: no pitch term.
  EXPECT_EQ(area_ratio_design(1.0, 0.6, kAf, kBm, kBr, kLf, kLm, kLr).pitch_factor, 0.0);
}

// The shipped HIS with its six cylinders given by area_top / area_bottom.
std::string system_with_areas(const std::string& name, const Areas& a) {
  return his_variant_system(name, [&](nlohmann::json& nl) {
    for (auto& c : nl["components"]) {
      if (c["type"] != "Cylinder") continue;
      const bool front = c["name"] == "cyl_fl" || c["name"] == "cyl_fr";
      nlohmann::json p = c["params"];
      p.erase("bore_diameter");
      p.erase("rod_diameter");
      p.erase("installation");
      p["area_top"] = front ? a.ft : a.rt;
      p["area_bottom"] = front ? a.fb : a.rb;
      c["params"] = p;
    }
  });
}

TEST(Design, AreaRatioFactorsEqualTheNumericIncompressibleLimit) {
  const double s_ft = 4.5e-3;
  int k = 0;
  for (const auto& [lambda, mu] :
       std::vector<std::pair<double, double>>{{0.6, 0.7}, {1.5, 0.4}, {0.4, 0.8}}) {
    const AreaRatioDesign d = area_ratio_design(lambda, mu, kAf, kBm, kBr, kLf, kLm, kLr);
    const Areas a = areas_from(d.lambda_f, lambda, mu, s_ft);
    const System sys = System::load(system_with_areas("his_areas_" + std::to_string(k++), a));
    BuildOptions o;
    o.rigid_fluid = true;
    const SystemModel model = sys.build(default_registry(), o);
    const ModeStiffnessResult r = added_mode_stiffness(model, {1.0})[0];
    const double c =
        param(sys, "P_P") * param(sys, "V_P") / (param(sys, "gamma") * std::pow(param(sys, "P_W"), 2));
    const double pitch = r.body_stiffness(1, 1) * c / (2 * s_ft * s_ft);
    const double roll = r.body_stiffness(2, 2) * c / (2 * s_ft * s_ft);
    std::printf(
        "[ measured ] lambda %.2f mu %.2f: lambda_f %.3f, pitch factor %.6g (rel %.2e), roll factor %.6g "
        "(rel %.2e)\n",
        lambda, mu, d.lambda_f, d.pitch_factor, std::abs(pitch / d.pitch_factor - 1), d.roll_factor,
        std::abs(roll / d.roll_factor - 1));
    EXPECT_LT(std::abs(pitch / d.pitch_factor - 1), 1e-9);
    EXPECT_LT(std::abs(roll / d.roll_factor - 1), 1e-9);
    // No added bounce stiffness.
    EXPECT_LT(std::abs(r.body_stiffness(0, 0)), 1e-12 * r.body_stiffness(2, 2));
  }
}

TEST(Design, GasVolumeCheck) {
  const System sys = his();
  // sum S~_i l_i from the bore/rod diameters (front rod_down, rear rod_up).
  const auto full = [](double d) { return M_PI * d * d / 4; };
  const double s_tilde_f = 2 * full(param(sys, "bore_f")) - full(param(sys, "rod_f"));
  const double s_tilde_r = 2 * full(param(sys, "bore_r")) - full(param(sys, "rod_r"));
  const double roll_term = s_tilde_f * kLf + s_tilde_r * (kLm + kLr);
  const double v_w = param(sys, "P_P") * param(sys, "V_P") / param(sys, "P_W");
  const double phi = 2.0 * M_PI / 180;
  const GasVolumeCheck g = gas_volume_check(sys, default_registry(), phi);
  EXPECT_LT(std::abs(g.displaced_volume / (roll_term * phi) - 1), 1e-12);
  EXPECT_LT(std::abs(g.gas_volume / v_w - 1), 1e-14);
  EXPECT_LT(std::abs(g.max_roll_angle / (v_w / roll_term) - 1), 1e-12);
  EXPECT_TRUE(g.ok);  // 2 deg of ~6.1 deg
  // Beyond the limit the compressed side runs out of gas.
  const GasVolumeCheck over = gas_volume_check(sys, default_registry(), 1.05 * g.max_roll_angle);
  EXPECT_FALSE(over.ok);
  EXPECT_TRUE(gas_volume_check(sys, default_registry(), 0.95 * g.max_roll_angle).ok);
  // The sign of the angle does not matter (one circuit or the other).
  EXPECT_DOUBLE_EQ(gas_volume_check(sys, default_registry(), -phi).displaced_volume, g.displaced_volume);
  // A conventional system has no netlist.
  const System tucs = System::load(source_path("netlists/systems/tri_axle_tucs.json"));
  EXPECT_NE(error_of([&] { gas_volume_check(tucs, default_registry(), phi); }).find("has no netlist"),
            std::string::npos);
}

TEST(Design, RollFrequencyDesignReproducesTheTarget) {
  const System sys = his();
  const double lower = 2e-3, upper = 5e-3;
  // Target: between the frequencies at the range ends (found by the design
  // itself; checked below).
  const double target = 1.85;
  const RollFrequencyDesign d =
      design_for_roll_frequency(sys, default_registry(), "V_P", target, lower, upper, 2.0 * M_PI / 180);
  ASSERT_GT(d.lower_frequency_hz, target);  // a larger accumulator is softer
  ASSERT_LT(d.upper_frequency_hz, target);
  EXPECT_TRUE(d.reached);
  EXPECT_EQ(d.parameter, "V_P");
  EXPECT_GT(d.value, lower);
  EXPECT_LT(d.value, upper);
  // Set the value on a fresh system and measure independently.
  System check = his();
  check.set("V_P", d.value);
  const double f = body_roll_frequency_hz(check, default_registry());
  std::printf("[ measured ] roll-frequency design: V_P = %.6g m^3 -> %.6f Hz (target %.3f, rel %.2e)\n",
              d.value, f, target, std::abs(f / target - 1));
  EXPECT_LT(std::abs(f / target - 1), 1e-4);
  EXPECT_DOUBLE_EQ(f, d.roll_frequency_hz);
  // The range ends as reported.
  System at_lower = his();
  at_lower.set("V_P", lower);
  EXPECT_DOUBLE_EQ(body_roll_frequency_hz(at_lower, default_registry()), d.lower_frequency_hz);
  // The gas-volume rule at the value found.
  EXPECT_DOUBLE_EQ(d.gas.gas_volume, param(check, "P_P") * d.value / param(check, "P_W"));
  // The caller's system is not modified (passed by value).
  EXPECT_EQ(param(sys, "V_P"), 3e-3);
}

TEST(Design, RollFrequencyOutsideTheRangeReportsTheNearestBound) {
  const System sys = his();
  const double lower = 2e-3, upper = 5e-3;
  const RollFrequencyDesign hi =
      design_for_roll_frequency(sys, default_registry(), "V_P", 5.0, lower, upper, 0.01);
  EXPECT_FALSE(hi.reached);
  EXPECT_EQ(hi.value, lower);  // the stiffest end
  EXPECT_EQ(hi.roll_frequency_hz, hi.lower_frequency_hz);
  const RollFrequencyDesign lo =
      design_for_roll_frequency(sys, default_registry(), "V_P", 1.0, lower, upper, 0.01);
  EXPECT_FALSE(lo.reached);
  EXPECT_EQ(lo.value, upper);
  EXPECT_EQ(lo.roll_frequency_hz, lo.upper_frequency_hz);
  EXPECT_NE(error_of([&] {
              design_for_roll_frequency(sys, default_registry(), "V_P", 2.0, 5e-3, 2e-3, 0.01);
            }).find("need 0 < LOWER < UPPER"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              design_for_roll_frequency(sys, default_registry(), "V_P", 2.0, 0, 2e-3, 0.01);
            }).find("need 0 < LOWER < UPPER"),
            std::string::npos);
}

TEST(Design, HisRaisesTheBodyRollFrequencyAboveTheConventionalTruck) {
  const double tucs = body_roll_frequency_hz(System::load(source_path("netlists/systems/tri_axle_tucs.json")),
                                             default_registry());
  const double this_ = body_roll_frequency_hz(his(), default_registry());
  std::printf("[ measured ] undamped body roll frequency: TUCS %.4f Hz (paper 1.687), THIS %.4f Hz\n", tucs,
              this_);
  EXPECT_LT(std::abs(tucs / 1.687 - 1), 0.02);
  EXPECT_GT(this_, 1.05 * tucs);
}

}  // namespace
}  // namespace hydronet::test
