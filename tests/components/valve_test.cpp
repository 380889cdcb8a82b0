// Valve: p_a - p_b = R q. Oracles: Z = R (constant), an ideal connection at
// R = 0, and the RC low-pass 1/(1 + sRC) of a valve feeding a volume.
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

std::string valve_to_tank(const std::string& r) {
  return R"({"components":[{"name":"v","type":"Valve","ports":{"a":"n","b":"tank"},)"
         R"("params":{"loss_coefficient":)" +
         r + "}}]}";
}

// Valve n -> m, Volume V at m (C = V / beta).
std::string valve_volume(double r, double v) {
  return R"({"components":[{"name":"v","type":"Valve","ports":{"a":"n","b":"m"},)"
         R"("params":{"loss_coefficient":)" +
         num(r) +
         R"(}},)"
         R"({"name":"vol","type":"Volume","ports":{"a":"m"},"params":{"volume":)" +
         num(v) + "}}]}";
}

}  // namespace

// Oracle: Z = R at every frequency, including s -> 0 and s -> infinity.
TEST(Valve, ImpedanceToTankIsTheLossCoefficient) {
  const double r = 1.0e9;
  const Network net = build_text(valve_to_tank("1e9"));
  for (double f : kFreqsHz) EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), r), 1e-12) << f;
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e-6)), r), 1e-12);
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e6)), r), 1e-12);
}

// Oracle: R = 0 is an ideal connection: to tank Z = 0; in series with a
// Volume the port sees the volume alone, Z = 1/(sC).
TEST(Valve, ZeroLossIsAnIdealConnection) {
  const Network shorted = build_text(valve_to_tank("0"));
  for (double f : kFreqsHz) EXPECT_LE(std::abs(port_z(shorted, "n", s_at(f))), 1e-6);

  const double v = 1e-3, c = v / kBeta;
  const Network net = build_text(valve_volume(0.0, v));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), 1.0 / (s * c)), 1e-12) << f;
  }
}

// Oracle: valve R into a volume C is the low-pass H = p_m/p_n = 1/(1 + sRC);
// |H| = 1/sqrt(2) at the corner 1/(2 pi R C); H -> 1 (s -> 0), H -> 1/(sRC) (s -> inf).
TEST(Valve, IntoVolumeIsFirstOrderLowPass) {
  const double r = 1e9, v = 1e-3, c = v / kBeta;
  const Network net = build_text(valve_volume(r, v));
  TransferRatio tr(net, "n", {"m"});
  Eigen::VectorXcd h;
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    tr.compute(s, h);
    EXPECT_LE(rel_err(h[0], 1.0 / (1.0 + s * r * c)), 1e-12) << f;
  }
  const double f_corner = 1.0 / (2.0 * M_PI * r * c);
  tr.compute(s_at(f_corner), h);
  EXPECT_NEAR(std::abs(h[0]), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::arg(h[0]), -M_PI / 4.0, 1e-12);
  tr.compute(s_at(1e-6), h);
  EXPECT_LE(std::abs(h[0] - 1.0), 1e-8);
  tr.compute(s_at(1e9), h);  // relative distance from 1/(sRC) is f_corner/f ~ 2e-7
  EXPECT_LE(rel_err(h[0], 1.0 / (s_at(1e9) * r * c)), 1e-6);
}

// Oracle: the message text of ParamSpec at_least(0) and of a missing parameter.
TEST(Valve, ParameterErrors) {
  EXPECT_TRUE(fails_with(valve_to_tank("-1"),
                         "test.json: /components/0/params/loss_coefficient: Valve 'v': "
                         "loss_coefficient = -1 violates loss_coefficient >= 0"));
  EXPECT_TRUE(fails_with(R"({"parameters":{"R_A":-5},"components":[{"name":"v","type":"Valve",)"
                         R"("ports":{"a":"n","b":"tank"},"params":{"loss_coefficient":"$R_A"}}]})",
                         "test.json: /components/0/params/loss_coefficient: Valve 'v': "
                         "loss_coefficient = $R_A = -5 violates loss_coefficient >= 0"));
  EXPECT_TRUE(
      fails_with(R"({"components":[{"name":"v","type":"Valve","ports":{"a":"n","b":"tank"}}]})",
                 "test.json: /components/0/params: Valve 'v': missing required parameter "
                 "'loss_coefficient' [kg s^-1 m^-4]: Linear loss coefficient R (0: ideal connection)"));
}

}  // namespace hydronet
