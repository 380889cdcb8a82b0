// ReliefValve: q = G_l dp + ramp(dp - p_s) / K. Oracles: the frequency-domain
// conductance against a central difference of the law (written here) at
// operating drops below, inside and beyond the opening range; in the
// transient, a FlowSource filling a Volume behind the valve: p = q t / C
// exactly while closed, then the fully open steady state p_s + w/2 + K q.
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

constexpr double kSet = 5e6, kGradient = 1e10, kRange = 2e5, kLeak = 1e-13;

std::string relief(const std::string& extra) {
  return R"({"components":[{"name":"rv","type":"ReliefValve","ports":{"a":"n","b":"tank"},"params":{)"
         R"("set_pressure":5e6,"pressure_flow_gradient":1e10,"opening_range":2e5)" +
         extra + "}}]}";
}

double law(double dp) {
  const double e = dp - kSet;
  const double ramp = e <= 0 ? 0.0 : (e < kRange ? e * e / (2 * kRange) : e - kRange / 2);
  return kLeak * dp + ramp / kGradient;
}

}  // namespace

TEST(ReliefValve, ConductanceIsTheDerivativeOfTheLaw) {
  for (double dp0 : {1e6, kSet + 0.3 * kRange, kSet + 0.8 * kRange, kSet + 3 * kRange}) {
    const Network net =
        build_text(relief(R"(,"leakage_conductance":1e-13,"operating_pressure_drop":)" + num(dp0)));
    const double h = 1.0;  // Pa
    const double g = (law(dp0 + h) - law(dp0 - h)) / (2 * h);
    for (double f : {0.1, 30.0, 900.0}) EXPECT_LE(rel_err(port_z(net, "n", s_at(f)), 1.0 / g), 1e-6) << dp0;
  }
}

TEST(ReliefValve, FillingVolumeRisesThenHoldsTheOverridePressure) {
  const double q = 1e-4, c = 1e-2 / 1.1e9;  // Volume 10 L in build_text's oil (beta 1.1e9)
  const Network net = build_text(
      R"({"components":[{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":1e-4}},)"
      R"({"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-2}},)"
      R"({"name":"rv","type":"ReliefValve","ports":{"a":"n","b":"tank"},"params":{"set_pressure":5e6,)"
      R"("pressure_flow_gradient":1e10,"opening_range":2e5}}]})");
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("step:t0=0,rise=1e-3"));
  TransientOptions opt;
  opt.t_end = 3.0;  // closed until q t / C = p_s near 0.46 s; then a time constant K C = 0.09 s
  opt.dt_output = 0.01;
  opt.rtol = 1e-10;
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  const std::vector<double>& p = r.values[0];
  ASSERT_EQ(r.names[0], "pressure.n");
  for (std::size_t i = 1; i < r.time.size() && r.time[i] < 0.4; ++i)
    EXPECT_NEAR(p[i], q * (r.time[i] - 0.5e-3) / c, 1e-7 * kSet) << "t = " << r.time[i];
  EXPECT_NEAR(p.back(), kSet + kRange / 2 + kGradient * q, 1e-6 * kSet);
  // The linear model at dp0 = 0 (closed, no leakage) just keeps filling.
  opt.model = "linear";
  const TransientResult lin = transient(net, in, opt);
  EXPECT_NEAR(lin.values[0].back(), q * (3.0 - 0.5e-3) / c, 1e-6 * q * 3.0 / c);
}

TEST(ReliefValve, ParameterErrors) {
  EXPECT_TRUE(fails_with(relief(R"(,"opening_range":0)"), "opening_range = 0 violates opening_range > 0"));
  EXPECT_TRUE(
      fails_with(R"({"components":[{"name":"rv","type":"ReliefValve","ports":{"a":"n","b":"tank"},"params":{)"
                 R"("set_pressure":0,"pressure_flow_gradient":1e10}}]})",
                 "test.json: /components/0/params/set_pressure: ReliefValve 'rv': set_pressure = 0 violates "
                 "set_pressure > 0"));
}

}  // namespace hydronet
