// LateralInput: the manoeuvre shapes against their definitions (values at the
// corners, the rate against a central difference), and the parse messages.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <hydronet/analysis/road_event.hpp>
#include <hydronet/analysis/transient.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

constexpr double kPi = 3.14159265358979323846;

double at(const LateralInput& l, double t) {
  double rate = 0;
  return l.value(t, &rate);
}

// The rate matches a central difference away from the breakpoints.
void expect_rate_consistent(const LateralInput& l, double t_end) {
  const auto bps = l.breakpoints();
  for (double t = 0.0013; t < t_end; t += 0.0371) {
    bool near_bp = false;
    for (double b : bps) near_bp |= std::fabs(t - b) < 2e-4;
    if (near_bp) continue;
    double rate = 0;
    l.value(t, &rate);
    const double h = 1e-6, fd = (at(l, t + h) - at(l, t - h)) / (2 * h);
    EXPECT_NEAR(rate, fd, 1e-5 * (1 + std::fabs(fd))) << l.spec() << " at t = " << t;
  }
}

TEST(LateralInput, SteadyTurnRampsAndHolds) {
  const LateralInput l = LateralInput::parse("turn:ay=3,ramp=2 s,t0=0.5");
  EXPECT_EQ(at(l, 0.4), 0.0);
  EXPECT_DOUBLE_EQ(at(l, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(at(l, 2.5), 3.0);
  EXPECT_DOUBLE_EQ(at(l, 100), 3.0);
  expect_rate_consistent(l, 4);
}

TEST(LateralInput, StepSteerRisesAsAHalfCosine) {
  const LateralInput l = LateralInput::parse("step_steer:ay=4,t0=1");
  EXPECT_EQ(at(l, 1.0), 0.0);
  EXPECT_NEAR(at(l, 1.075), 2.0, 1e-12);  // half way through the default 0.15 s rise
  EXPECT_DOUBLE_EQ(at(l, 1.15), 4.0);
  EXPECT_DOUBLE_EQ(at(l, 5), 4.0);
  expect_rate_consistent(l, 2);
}

TEST(LateralInput, SineWithDwellHoldsTheSecondPeak) {
  // FMVSS 126: 0.7 Hz; the second (negative) peak at 3/4 cycle held 0.5 s.
  const LateralInput l = LateralInput::parse("sine_dwell:ay=5");
  const double f = 0.7, t34 = 0.75 / f;
  EXPECT_NEAR(at(l, 0.25 / f), 5.0, 1e-12);
  EXPECT_NEAR(at(l, t34), -5.0, 1e-12);
  EXPECT_NEAR(at(l, t34 + 0.25), -5.0, 1e-12);
  EXPECT_NEAR(at(l, t34 + 0.5 + 0.125 / f), 5.0 * std::sin(2 * kPi * 0.875), 1e-12);
  EXPECT_EQ(at(l, 1 / f + 0.5 + 1e-9), 0.0);
  ASSERT_EQ(l.breakpoints().size(), 4u);
  EXPECT_NEAR(l.breakpoints()[3], 1 / f + 0.5, 1e-12);
  expect_rate_consistent(l, 2.5);
}

TEST(LateralInput, FishhookIsTheNhtsaTrapezoid) {
  const LateralInput l = LateralInput::parse("fishhook:ay=6,ramp=0.2,hold=0.1,dwell=1");
  EXPECT_DOUBLE_EQ(at(l, 0.1), 3.0);     // up the first ramp
  EXPECT_DOUBLE_EQ(at(l, 0.25), 6.0);    // the hold
  EXPECT_NEAR(at(l, 0.5), 0.0, 1e-12);   // half way through the 0.4 s reversal
  EXPECT_DOUBLE_EQ(at(l, 1.2), -6.0);    // the dwell
  EXPECT_NEAR(at(l, 1.8), -3.0, 1e-12);  // half way back
  EXPECT_EQ(at(l, 2.0), 0.0);
  expect_rate_consistent(l, 2.2);
}

TEST(LateralInput, TableIsLinearAndHeld) {
  const std::string path = test::write_temp("ay.csv", "t_s,ay\n0,0\n1,2\n2,2\n3,-1\n");
  const LateralInput l = LateralInput::parse("ay_table:file=" + path);
  EXPECT_DOUBLE_EQ(at(l, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(at(l, 2.5), 0.5);
  EXPECT_DOUBLE_EQ(at(l, 9), -1.0);
  EXPECT_EQ(l.breakpoints().size(), 4u);
}

TEST(LateralInput, ParseErrorsNameTheKeyAndTheRule) {
  auto message = [](const std::string& spec) {
    return std::string(test::input_error([&] { parse_transient_inputs({spec}); }).what());
  };
  EXPECT_NE(message("turn:ramp=1").find("needs ay="), std::string::npos);
  EXPECT_NE(message("turn:ay=1,rise=1").find("unknown key 'rise' (keys: ay, t0, ramp)"), std::string::npos);
  EXPECT_NE(message("step_steer:ay=1,rise=0").find("rise = 0 violates"), std::string::npos);
  EXPECT_NE(message("sine_dwell:ay=2000").find("violates -1000 <= ay <= 1000"), std::string::npos);
  EXPECT_NE(message("fishhook:ay=1 m").find("ay = \"1 m\""), std::string::npos);
  EXPECT_NE(message("ay_table:").find("needs file="), std::string::npos);
  EXPECT_NE(message("turnn:ay=1").find("lateral input (turn, step_steer"), std::string::npos);
  // Inputs land in the right list.
  const TransientInputs in = parse_transient_inputs({"turn:ay=1", "bump"});
  EXPECT_EQ(in.lateral.size(), 1u);
  EXPECT_EQ(in.road.size(), 1u);
}

}  // namespace
}  // namespace hydronet
