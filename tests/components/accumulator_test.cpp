// Accumulator: Z = R_n + s L_n + 1/(sC). Oracles: the paper's capacities
// (Ding et al. 2016 sec. 5.2, Fig. 7), C = P_P V_P/(gamma P_W^2), and for
// gas_law "polytropic" C = -dV/dP of V(P) = V_P (P_P/P)^(1/gamma) by central
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/fluid.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using test::build_text;
using test::fails_with;
using test::port_z;
using test::rel_err;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};

// Accumulator at n with the paper's precharge P_P = 1 MPa, V_P = 3 L.
std::string accumulator(const std::string& params) {
  return R"({"components":[{"name":"acc","type":"Accumulator","ports":{"a":"n"},)"
         R"("params":{"precharge_pressure":1e6,"precharge_volume":3e-3,)" +
         params + "}}]}";
}

}  // namespace

// Oracle: the paper's numbers, |C| = 2.1429e-9 m^3/Pa (P_W = P_P = 1 MPa) and
// 5.357e-10 (P_W = 2 MPa, V_W = V_P/2), and sec. 5.4: 3.4985e-10 (2 / 3.5 MPa).
TEST(Accumulator, PaperCapacities) {
  const double c1 = accumulator_capacity(1e6, 3e-3, 1e6, 1.4, false);
  const double c2 = accumulator_capacity(1e6, 3e-3, 2e6, 1.4, false);
  EXPECT_LE(std::abs(c1 - 3e-3 / 1.4e6) / c1, 1e-14);
  EXPECT_LE(std::abs(c2 - 3e-3 / 5.6e6) / c2, 1e-14);
  EXPECT_NEAR(c1, 2.1429e-9, 0.00005e-9);  // as printed, 5 significant digits
  EXPECT_NEAR(c2, 5.357e-10, 0.0005e-10);
  EXPECT_NEAR(accumulator_capacity(2e6, 3e-3, 3.5e6, 1.4, false), 3.4985e-10, 0.00005e-10);
  // Capacity change ratio 1 - C_W/C_P = 1 - (V_W/V_P)^2 = 75 % at half the gas volume.
  EXPECT_NEAR(1.0 - c2 / c1, 0.75, 1e-14);
}

// Oracle: Z = 1/(sC) with the paper's C, at both working pressures; s -> 0 an
// open circuit, s -> inf a short, Z s = 1/C throughout.
TEST(Accumulator, ImpedanceIsOneOverSC) {
  for (double pw : {1e6, 2e6}) {
    const double c = 1e6 * 3e-3 / (1.4 * pw * pw);
    const Network net =
        build_text(accumulator(R"("working_pressure":)" + std::string(pw == 1e6 ? "1e6" : "2e6")));
    for (double f : {1e-6, 0.1, 3.0, 70.0, 900.0, 1e6}) {
      const cplx s = s_at(f);
      EXPECT_LE(rel_err(port_z(net, "n", s), 1.0 / (s * c)), 1e-12) << pw << " " << f;
    }
  }
}

// Oracle: neck in series, Z = R_n + s L_n + 1/(sC); series resonance at
// 1/(2 pi sqrt(L_n C)) where Z = R_n; Z -> 1/(sC) (s -> 0) and s L_n (s -> inf).
TEST(Accumulator, NeckLossAndInertance) {
  const double c = 3e-3 / 1.4e6, rn = 2e8, ln = 5e6;
  const Network net =
      build_text(accumulator(R"("working_pressure":1e6,"neck_loss_coefficient":2e8,"neck_inertance":5e6)"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), rn + s * ln + 1.0 / (s * c)), 1e-12) << f;
  }
  const double f0 = 1.0 / (2.0 * M_PI * std::sqrt(ln * c));
  EXPECT_LE(rel_err(port_z(net, "n", s_at(f0)), rn), 1e-9);
  // Distance from the limits: omega R_n C ~ 3e-6 at 1 uHz, R_n/(omega L_n) ~ 6e-7 at 10 MHz.
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e-6)), 1.0 / (s_at(1e-6) * c)), 1e-5);
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e7)), s_at(1e7) * ln), 1e-5);

  // Loss only: Z = R_n + 1/(sC) -> R_n at high frequency.
  const Network lossy = build_text(accumulator(R"("working_pressure":1e6,"neck_loss_coefficient":2e8)"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(lossy, "n", s), rn + 1.0 / (s * c)), 1e-12) << f;
  }
  EXPECT_LE(rel_err(port_z(lossy, "n", s_at(1e6)), rn), 1e-6);
}

// Oracle: gas_law "polytropic": C = -dV/dP of V(P) = V_P (P_P/P)^(1/gamma) (central
// difference, error ~h^2); with gamma = 1 both laws give P_P V_P / P_W^2.
TEST(Accumulator, PolytropicGasLaw) {
  const double pp = 1e6, vp = 3e-3, pw = 2e6, gamma = 1.4, h = 10.0;
  auto gas_volume = [&](double p) { return vp * std::pow(pp / p, 1.0 / gamma); };
  const double c = -(gas_volume(pw + h) - gas_volume(pw - h)) / (2.0 * h);
  EXPECT_LE(std::abs(accumulator_capacity(pp, vp, pw, gamma, true) - c) / c, 1e-8);

  const Network net = build_text(accumulator(R"("working_pressure":2e6,"gas_law":"polytropic")"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), 1.0 / (s * c)), 1e-8) << f;
  }
  const Network iso =
      build_text(accumulator(R"("working_pressure":2e6,"gas_law":"polytropic","polytropic_index":1)"));
  EXPECT_LE(rel_err(port_z(iso, "n", s_at(3.0)), 1.0 / (s_at(3.0) * (pp * vp / (pw * pw)))), 1e-12);
  // At P_W = P_P the two laws agree: C = V_P/(gamma P_P).
  EXPECT_LE(std::abs(accumulator_capacity(pp, vp, pp, gamma, true) - vp / (gamma * pp)) / (vp / (gamma * pp)),
            1e-14);
}

// Oracle: the messages of the cross-parameter check and of the declared bounds.
TEST(Accumulator, ParameterErrors) {
  EXPECT_TRUE(fails_with(accumulator(R"("working_pressure":9e5)"),
                         "test.json: /components/0/params/working_pressure: Accumulator 'acc': "
                         "working_pressure = 900000 violates working_pressure >= precharge_pressure "
                         "(precharge_pressure = 1e+06): below its precharge the diaphragm sits on "
                         "its stop and the gas is cut off"));
  EXPECT_NO_THROW(build_text(accumulator(R"("working_pressure":1e6)")));  // P_W = P_P is allowed
  EXPECT_TRUE(fails_with(accumulator(R"("working_pressure":2e6,"polytropic_index":2.5)"),
                         "test.json: /components/0/params/polytropic_index: Accumulator 'acc': "
                         "polytropic_index = 2.5 violates 1 <= polytropic_index <= 2"));
  EXPECT_TRUE(fails_with(accumulator(R"("working_pressure":2e6,"gas_law":"isothermal")"),
                         "test.json: /components/0/params/gas_law: Accumulator 'acc': gas_law = "
                         "\"isothermal\" violates gas_law in {paper, polytropic}"));
  EXPECT_TRUE(fails_with(accumulator(R"("working_pressure":2e6,"neck_inertance":-1)"),
                         "test.json: /components/0/params/neck_inertance: Accumulator 'acc': "
                         "neck_inertance = -1 violates neck_inertance >= 0"));
  EXPECT_TRUE(
      fails_with(R"({"components":[{"name":"acc","type":"Accumulator","ports":{"a":"n"},"params":{}}]})",
                 "test.json: /components/0/params: Accumulator 'acc': missing required parameter "
                 "'working_pressure' [Pa]: Working (mean) pressure P_W"));
}

// Oracle: the time-domain gas law p V^gamma = P_W V_W^gamma, differentiated
// numerically at P_W: C = -dV/dp (central difference), for both gas laws'
// mean volume V_W (paper: P_P V_P / P_W; polytropic: V_P (P_P/P_W)^(1/gamma)).
// The frequency-domain capacity is this derivative of the law the transient follows.
TEST(Accumulator, CapacityIsTheDerivativeOfTheGasLaw) {
  const double pp = 1e6, vp = 3e-3, pw = 2.5e6, gamma = 1.4;
  for (const bool polytropic : {false, true}) {
    const double vw = polytropic ? vp * std::pow(pp / pw, 1.0 / gamma) : pp * vp / pw;
    auto volume = [&](double p) { return vw * std::pow(pw / p, 1.0 / gamma); };
    const double h = 1.0;  // Pa
    const double c_fd = -(volume(pw + h) - volume(pw - h)) / (2.0 * h);
    const Network net = build_text(accumulator(R"("working_pressure":2.5e6,"gas_law":")" +
                                               std::string(polytropic ? "polytropic" : "paper") + "\""));
    for (double f : kFreqsHz) {
      const cplx s = s_at(f);
      EXPECT_LE(rel_err(port_z(net, "n", s), 1.0 / (s * c_fd)), 1e-8) << polytropic << " " << f;
    }
  }
}

}  // namespace hydronet
