// Orifice: turbulent law q = C_d A sqrt(2 dp / rho) linearised at an operating
// point. Oracles: R = rho |q0| / (C_d^2 A^2), and from dp0 the equivalent
// R = 2 dp0 / q0 with q0 = C_d A sqrt(2 dp0 / rho); Z = R at every frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using test::build_text;
using test::fails_with;
using test::num;
using test::port_z;
using test::rel_err;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};

// Orifice n -> tank with the given params, in a fluid of density 900.
std::string orifice(const std::string& params) {
  return R"({"fluid":{"density":900,"kinematic_viscosity":3.2e-5,"bulk_modulus":1.1e9},)"
         R"("components":[{"name":"o","type":"Orifice","ports":{"a":"n","b":"tank"},"params":{)" +
         params + "}}]}";
}

void expect_constant_impedance(const Network& net, double r) {
  for (double f : {1e-6, 0.1, 3.0, 70.0, 900.0, 1e6})
    EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), r), 1e-12) << "f = " << f << " Hz";
}

}  // namespace

// Oracle: R = rho |q0| / (C_d^2 A^2) (default C_d = 0.61); the sign of q0 is ignored.
TEST(Orifice, ResistanceFromOperatingFlow) {
  const double rho = 900.0, area = 1e-5, q0 = 2e-4, cd = 0.61;
  const double r = rho * q0 / (cd * cd * area * area);
  expect_constant_impedance(build_text(orifice(R"("area":1e-5,"operating_flow":2e-4)")), r);
  expect_constant_impedance(build_text(orifice(R"("area":1e-5,"operating_flow":-2e-4)")), r);
}

// Oracle: R = 2 dp0 / q0, q0 = C_d A sqrt(2 dp0 / rho) (the secant form, not
// the code's rho q0/(C_d A)^2); dp0 = 0 gives R = 0 (zero slope at rest).
TEST(Orifice, ResistanceFromOperatingPressureDrop) {
  const double rho = 900.0, area = 2e-5, cd = 0.7, dp0 = 3e6;
  const double q0 = cd * area * std::sqrt(2.0 * dp0 / rho);
  expect_constant_impedance(
      build_text(orifice(R"("area":2e-5,"discharge_coefficient":0.7,"operating_pressure_drop":)" + num(dp0))),
      2.0 * dp0 / q0);
  const Network at_rest = build_text(orifice(R"("area":2e-5,"operating_pressure_drop":0)"));
  for (double f : kFreqsHz) EXPECT_LE(std::abs(port_z(at_rest, "n", s_at(f))), 1e-6);
}

// Oracle: the messages of the alternative check and of the declared bounds.
TEST(Orifice, ParameterErrors) {
  EXPECT_TRUE(fails_with(orifice(R"("area":1e-5,"operating_flow":1e-4,"operating_pressure_drop":1e5)"),
                         "test.json: /components/0/params: Orifice 'o': give only one of "
                         "operating_flow, operating_pressure_drop (both given)"));
  EXPECT_TRUE(fails_with(orifice(R"("area":1e-5)"),
                         "test.json: /components/0/params: Orifice 'o': give one of "
                         "operating_flow, operating_pressure_drop"));
  EXPECT_TRUE(fails_with(orifice(R"("area":0,"operating_flow":1e-4)"),
                         "test.json: /components/0/params/area: Orifice 'o': area = 0 violates "
                         "area > 0"));
  EXPECT_TRUE(fails_with(orifice(R"("area":1e-5,"discharge_coefficient":1.2,"operating_flow":1e-4)"),
                         "test.json: /components/0/params/discharge_coefficient: Orifice 'o': "
                         "discharge_coefficient = 1.2 violates 0 < discharge_coefficient <= 1"));
  EXPECT_TRUE(fails_with(orifice(R"("area":1e-5,"operating_pressure_drop":-100)"),
                         "test.json: /components/0/params/operating_pressure_drop: Orifice 'o': "
                         "operating_pressure_drop = -100 violates operating_pressure_drop >= 0"));
}

// Oracle: with a laminar region (transition_pressure_drop dp_t), the
// resistance is the derivative of the branch law dp = h(q) at q0, by central
// differences of the law written here: h = k q |q| above q_t = C_d A
// sqrt(2 dp_t/rho), k (q_t q/2 + q^3/(2 q_t)) below, k = rho/(2 (C_d A)^2).
// Operating points in the laminar region (by flow and by pressure drop, the
// latter solved here by bisection) and in the turbulent one.
TEST(Orifice, ResistanceIsTheDerivativeOfTheLawWithItsLaminarRegion) {
  const double rho = 900.0, cda = 0.61 * 1e-5, dp_t = 2e5;
  const double k = rho / (2 * cda * cda), q_t = cda * std::sqrt(2 * dp_t / rho);
  auto h = [&](double q) {
    return std::fabs(q) >= q_t ? k * q * std::fabs(q) : k * (q_t * q / 2 + q * q * q / (2 * q_t));
  };
  auto slope = [&](double q) {
    const double d = 1e-9 * q_t;
    return (h(q + d) - h(q - d)) / (2 * d);
  };
  for (double q0 : {0.0, 0.3 * q_t, 0.9 * q_t, 1.7 * q_t}) {
    const Network net = build_text(
        orifice(R"("area":1e-5,"operating_flow":)" + num(q0) + R"(,"transition_pressure_drop":2e5)"));
    for (double f : kFreqsHz) EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), slope(q0)), 1e-6) << q0;
  }
  for (double dp0 : {1e4, 1.5e5, 6e5}) {
    double lo = 0, hi = 10 * q_t;
    for (int i = 0; i < 200; ++i) (h(0.5 * (lo + hi)) < dp0 ? lo : hi) = 0.5 * (lo + hi);
    const Network net = build_text(orifice(R"("area":1e-5,"operating_pressure_drop":)" + num(dp0) +
                                           R"(,"transition_pressure_drop":2e5)"));
    for (double f : kFreqsHz) EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), slope(lo)), 1e-6) << dp0;
  }
  EXPECT_TRUE(fails_with(orifice(R"("area":1e-5,"operating_flow":0,"transition_pressure_drop":-1)"),
                         "test.json: /components/0/params/transition_pressure_drop: Orifice 'o': "
                         "transition_pressure_drop = -1 violates transition_pressure_drop >= 0"));
}

}  // namespace hydronet
