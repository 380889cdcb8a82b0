// Oracles for the static equilibrium (analysis/equilibrium.hpp).
//
// Quarter car with a hydropneumatic strut: the closed form of its statics,
// solved here by bisection from the file's values: the tyre carries the whole
// weight; the strut compression delta balances  k_s delta + A_r (P - p_atm) =
// m_s g  with the island pressure P from the gas law and the fluid's
// compressibility,  A_r delta = V_c (1 - (P_c/P)^(1/gamma)) + C_f (P - P_c).
// The tri-axle trucks: the tyre loads sum to the weight, the HIS does not
// change them (the suspension is statically determinate), its two circuits
// carry the same pressure by symmetry, and linearising about the equilibrium
// puts each accumulator at its equilibrium pressure.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include <hydronet/analysis/equilibrium.hpp>
#include <hydronet/base/constants.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/fluid.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm < 0) == (fa < 0))
      a = m, fa = fm;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

TEST(Equilibrium, QuarterCarStrutMatchesClosedForm) {
  const System sys = System::load(test::source_path("netlists/systems/quarter_car_strut.json"));
  const Equilibrium eq = static_equilibrium(sys, default_registry());
  ASSERT_TRUE(eq.converged);
  // The files' values (quarter_car.json, quarter_car_strut.json, iso_vg32.json).
  const double g = standard_gravity, m_s = 400, m_u = 40, k_s = 2e4, k_t = 2e5;
  const double a_r = M_PI * 0.02 * 0.02 / 4;  // rod area: top full bore, bottom annulus
  const double c_f = (5e-5 + 5e-5) / 1.1e9;   // dead volumes / bulk modulus (no air)
  const double p_p = 1e6, v_p = 4e-4, p_c = 2e6, gamma = 1.4;
  const double v_c = p_p * v_p / p_c;  // the paper's mean gas volume at the charge
  auto pressure = [&](double delta) {
    return bisect(
        [&](double p) { return v_c * (1 - std::pow(p_c / p, 1 / gamma)) + c_f * (p - p_c) - a_r * delta; },
        1e5, 1e9);
  };
  const double delta = bisect(
      [&](double d) { return k_s * d + a_r * (pressure(d) - atmospheric_pressure) - m_s * g; }, -0.5, 0.5);
  const double p = pressure(delta);
  ASSERT_EQ(eq.struts.size(), 1u);
  EXPECT_NEAR(eq.struts[0].compression, delta, 1e-9 * std::fabs(delta));
  ASSERT_EQ(eq.accumulators.size(), 1u);
  EXPECT_NEAR(eq.accumulators[0].pressure, p, 1e-9 * p);
  EXPECT_NEAR(eq.accumulators[0].gas_volume, v_c * std::pow(p_c / p, 1 / gamma), 1e-9 * v_c);
  EXPECT_NEAR(eq.struts[0].force, a_r * (p - atmospheric_pressure), 1e-9 * a_r * p);
  EXPECT_NEAR(eq.struts[0].preload, a_r * (p_c - atmospheric_pressure), 1e-12 * a_r * p_c);
  ASSERT_EQ(eq.tyres.size(), 1u);
  EXPECT_NEAR(eq.tyres[0].load, (m_s + m_u) * g, 1e-9 * (m_s + m_u) * g);
  // The DOFs: the wheel sinks by the tyre's deflection, the body by that plus delta.
  const double z_u = -(m_s + m_u) * g / k_t;
  EXPECT_NEAR(eq.dofs[1].value, z_u, 1e-9 * std::fabs(z_u));
  EXPECT_NEAR(eq.dofs[0].value, z_u - delta, 1e-9 * std::fabs(z_u - delta));
  // Every node of the one island is at the accumulator's pressure.
  for (const auto& n : eq.nodes) EXPECT_NEAR(n.pressure, p, 1e-9 * p) << n.name;
}

TEST(Equilibrium, TriAxleTyreLoadsAreTheWeightWithAndWithoutTheCircuit) {
  const Equilibrium tucs = static_equilibrium(
      System::load(test::source_path("netlists/systems/tri_axle_tucs.json")), default_registry());
  const Equilibrium his = static_equilibrium(
      System::load(test::source_path("netlists/systems/tri_axle_his.json")), default_registry());
  // Weight from tri_axle_truck_reference.json: sprung 20 000 kg, axles 600 + 2 x 1100 kg.
  const double weight = (20000.0 + 600 + 1100 + 1100) * standard_gravity;
  double sum_tucs = 0, sum_his = 0;
  ASSERT_EQ(tucs.tyres.size(), his.tyres.size());
  for (std::size_t k = 0; k < tucs.tyres.size(); ++k) {
    sum_tucs += tucs.tyres[k].load;
    sum_his += his.tyres[k].load;
    EXPECT_NEAR(his.tyres[k].load, tucs.tyres[k].load, 1e-9 * weight) << tucs.tyres[k].name;
  }
  EXPECT_NEAR(sum_tucs, weight, 1e-9 * weight);
  EXPECT_NEAR(sum_his, weight, 1e-9 * weight);
  // The two circuits mirror each other: one pressure, no roll.
  ASSERT_EQ(his.accumulators.size(), 2u);
  EXPECT_NEAR(his.accumulators[0].pressure, his.accumulators[1].pressure,
              1e-9 * his.accumulators[0].pressure);
  EXPECT_NE(his.accumulators[0].island, his.accumulators[1].island);
  for (const auto& d : his.dofs)
    if (d.name == "roll") {
      EXPECT_NEAR(d.value, 0.0, 1e-12);
    }
}

TEST(Equilibrium, LinearisingAboutItSetsTheWorkingPressures) {
  const System sys = System::load(test::source_path("netlists/systems/quarter_car_strut.json"));
  const Equilibrium eq = static_equilibrium(sys, default_registry());
  const System lin = at_equilibrium(sys, eq);
  // The equilibrium of the linearised system starts from the new charge: its
  // accumulator is charged to the old equilibrium pressure, so it settles further.
  const Equilibrium again = static_equilibrium(lin, default_registry());
  ASSERT_EQ(again.accumulators.size(), 1u);
  EXPECT_EQ(again.accumulators[0].charge_pressure, eq.accumulators[0].pressure);
}

TEST(Equilibrium, EmptyFluidSideIsRefusedNamingTheAccumulator) {
  System sys = System::load(test::source_path("netlists/systems/quarter_car_strut.json"));
  // Rod up: compression draws fluid from the accumulator; on a soft spring the
  // weight compresses the strut until the gas fills the whole precharge volume.
  sys.set_from_string("cyl.installation=rod_up");
  sys.set_from_string("k_s=2000");
  try {
    (void)static_equilibrium(sys, default_registry());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Accumulator 'acc'"), std::string::npos) << m;
    EXPECT_NE(m.find("diaphragm on its stop"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hydronet
