// CheckValve: q = G_l dp + ramp(dp - p_c) / R_o. Oracles: the frequency-domain
// conductance against a central difference of the law (written here) at
// operating drops below, inside and beyond the opening range; in the
// transient, a sine FlowSource on a Volume behind a check valve to tank:
// while it is closed (dp < p_c, reverse flow included) the pressure is
// exactly the integral of the source flow over C.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <hydronet/analysis/transient.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::build_text;
using test::fails_with;
using test::num;
using test::port_z;
using test::rel_err;
using test::s_at;

constexpr double kCrack = 3e5, kLoss = 2e9, kRange = 5e4, kLeak = 1e-12;
constexpr double kPi = 3.14159265358979323846;

std::string check(const std::string& extra) {
  return R"({"components":[{"name":"cv","type":"CheckValve","ports":{"a":"n","b":"tank"},"params":{)"
         R"("cracking_pressure":3e5,"open_loss_coefficient":2e9,"opening_range":5e4)" +
         extra + "}}]}";
}

double law(double dp) {
  const double e = dp - kCrack;
  const double ramp = e <= 0 ? 0.0 : (e < kRange ? e * e / (2 * kRange) : e - kRange / 2);
  return kLeak * dp + ramp / kLoss;
}

}  // namespace

TEST(CheckValve, ConductanceIsTheDerivativeOfTheLaw) {
  for (double dp0 : {-1e5, 0.0, kCrack + 0.2 * kRange, kCrack + 0.9 * kRange, kCrack + 4 * kRange}) {
    const Network net =
        build_text(check(R"(,"leakage_conductance":1e-12,"operating_pressure_drop":)" + num(dp0)));
    const double h = 0.1;  // Pa
    const double g = (law(dp0 + h) - law(dp0 - h)) / (2 * h);
    for (double f : {0.1, 30.0, 900.0}) EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), 1.0 / g), 1e-6) << dp0;
  }
}

// Source q(t) = Q sin(2 pi f t) into n; Volume C at n; check valve n -> tank.
// p rises to the cracking pressure, the valve vents the peak, and on the
// reverse half-wave it stays shut: there p falls by exactly int q dt / C.
TEST(CheckValve, BlocksReverseFlow) {
  const double q = 1e-4, f = 2.0, c = 1e-3 / 1.1e9;
  const Network net = build_text(
      R"({"components":[{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":1e-4}},)"
      R"({"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}},)"
      R"({"name":"cv","type":"CheckValve","ports":{"a":"n","b":"tank"},"params":{"cracking_pressure":3e5,)"
      R"("open_loss_coefficient":2e9,"opening_range":5e4}}]})");
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("sine:f=2"));
  TransientOptions opt;
  opt.t_end = 0.5;
  opt.dt_output = 0.005;
  opt.rtol = 1e-10;
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  const std::vector<double>& p = r.values[0];
  const double peak_closed = 2 * q / (2 * kPi * f) / c;  // the undisturbed swing, far above p_c
  ASSERT_GT(peak_closed, 10 * kCrack);
  double highest = 0;
  for (double v : p) highest = std::max(highest, v);
  EXPECT_LT(highest, kCrack + kRange / 2 + kLoss * q * 1.01);  // vented
  // Reverse half-wave: from 0.3 s (p has fallen 1.7 MPa below p_c since the
  // flow reversed at 0.25 s) the valve is shut, so p(t) - p(0.3) = int q / C.
  const auto k0 = static_cast<std::size_t>(std::lround(0.3 / opt.dt_output));
  for (std::size_t k = k0 + 1; k < r.time.size(); ++k) {
    const double w = 2 * kPi * f;
    const double integral = q / w * (std::cos(w * r.time[k0]) - std::cos(w * r.time[k])) / c;
    EXPECT_NEAR(p[k] - p[k0], integral, 1e-6 * peak_closed) << "t = " << r.time[k];
  }
  EXPECT_LT(p.back(), -kCrack);  // well below the tank: no reverse flow fills it
}

TEST(CheckValve, ParameterErrors) {
  EXPECT_TRUE(fails_with(check(R"(,"opening_range":-1)"), "opening_range = -1 violates opening_range > 0"));
  EXPECT_TRUE(fails_with(
      R"({"components":[{"name":"cv","type":"CheckValve","ports":{"a":"n","b":"tank"},"params":{)"
      R"("cracking_pressure":-5,"open_loss_coefficient":2e9}}]})",
      "test.json: /components/0/params/cracking_pressure: CheckValve 'cv': cracking_pressure = -5 violates "
      "cracking_pressure >= 0"));
}

}  // namespace hydronet
