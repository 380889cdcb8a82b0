// Inertance: p_a - p_b = s L q. Oracles: Z = sL to tank; with a Volume behind
// it the series resonance Z = sL + 1/(sC), zero at f0 = 1/(2 pi sqrt(LC)).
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
constexpr double kBeta = 1.1e9;  // bulk modulus of build_text's default fluid

std::string inertance(const std::string& params, const std::string& b = "tank",
                      const std::string& extra = "") {
  return R"({"components":[{"name":"L","type":"Inertance","ports":{"a":"n","b":")" + b + R"("},"params":{)" +
         params + "}}" + extra + "]}";
}

}  // namespace

// Oracle: Z = sL; |Z| -> 0 as s -> 0 and Z/s = L at every frequency.
TEST(Inertance, ImpedanceToTankIsSL) {
  const double l = 3.3e7;  // rho l / A of 3 m of oil in a 10 mm bore
  const Network net = build_text(inertance(R"("inertance":)" + num(l)));
  for (double f : {1e-6, 0.1, 3.0, 70.0, 900.0, 1e6}) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), s * l), 1e-12) << f;
  }
  EXPECT_LT(std::abs(port_z(net, "n", s_at(1e-9))), 1.0);  // ~0.2 Pa s m^-3: a short at DC
}

// Oracle: L in series with a Volume C: Z = sL + 1/(sC), zero at f0 = 1/(2 pi sqrt(LC));
// capacitive (Im Z < 0) below f0 and inductive above.
TEST(Inertance, SeriesResonanceWithVolume) {
  const double l = 3.3e7, v = 2e-4, c = v / kBeta;
  const Network net = build_text(
      inertance(R"("inertance":)" + num(l), "m",
                R"(,{"name":"vol","type":"Volume","ports":{"a":"m"},"params":{"volume":)" + num(v) + "}}"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), s * l + 1.0 / (s * c)), 1e-12) << f;
  }
  const double f0 = 1.0 / (2.0 * M_PI * std::sqrt(l * c));
  EXPECT_LT(std::abs(port_z(net, "n", s_at(f0))), 1e-9 * 2.0 * M_PI * f0 * l);
  EXPECT_LT(port_z(net, "n", s_at(0.9 * f0)).imag(), 0.0);
  EXPECT_GT(port_z(net, "n", s_at(1.1 * f0)).imag(), 0.0);
}

// Oracle: the messages of greater_than(0) and of a missing parameter.
TEST(Inertance, ParameterErrors) {
  EXPECT_TRUE(fails_with(inertance(R"("inertance":0)"),
                         "test.json: /components/0/params/inertance: Inertance 'L': inertance = 0 "
                         "violates inertance > 0"));
  EXPECT_TRUE(fails_with(inertance(""),
                         "test.json: /components/0/params: Inertance 'L': missing required "
                         "parameter 'inertance' [kg m^-4]: Inertance L"));
}

}  // namespace hydronet
