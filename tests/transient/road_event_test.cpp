// Road events and source waveforms: their closed-form shapes, slopes against
// central differences, and the parser's rules.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <hydronet/analysis/road_event.hpp>
#include <hydronet/base/diagnostics.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

TEST(RoadEvent, BumpPotholeAndRampHaveTheirClosedForms) {
  const RoadEvent bump = RoadEvent::parse("bump:height=40 mm,length=0.8,start=3");
  double slope = 0;
  EXPECT_EQ(bump.height(2.9, 0, &slope), 0.0);
  EXPECT_NEAR(bump.height(3.4, 0, &slope), 0.04, 1e-15);  // the crest at start + L/2
  EXPECT_NEAR(slope, 0.0, 1e-15);
  EXPECT_NEAR(bump.height(3.2, 1, &slope), 0.02, 1e-15);  // both tracks by default
  EXPECT_EQ(bump.height(3.81, 0, &slope), 0.0);
  const RoadEvent hole = RoadEvent::parse("pothole:depth=0.1,length=1,start=0,track=right");
  EXPECT_NEAR(hole.height(0.5, 1, &slope), -0.1, 1e-15);
  EXPECT_EQ(hole.height(0.5, 0, &slope), 0.0);  // not on the left track
  const RoadEvent ramp = RoadEvent::parse("ramp:height=0.05,length=2,start=1");
  EXPECT_NEAR(ramp.height(2.0, 0, &slope), 0.025, 1e-15);
  EXPECT_EQ(ramp.height(100.0, 0, &slope), 0.05);
  EXPECT_EQ(slope, 0.0);
  // Slopes: central differences of the heights.
  for (const RoadEvent* e : {&bump, &hole, &ramp})
    for (double s = 0.05; s < 4; s += 0.0731) {
      const double h = 1e-6;
      double d0 = 0, d1 = 0, d = 0;
      const double fd = (e->height(s + h, 1, &d0) - e->height(s - h, 1, &d1)) / (2 * h);
      e->height(s, 1, &d);
      EXPECT_NEAR(d, fd, 1e-6) << e->spec() << " at s = " << s;
    }
  EXPECT_EQ(bump.breakpoints(), (std::vector<double>{3.0, 3.8}));
}

TEST(RoadEvent, TableIsLinearAndHeldOutside) {
  const std::string path =
      test::write_temp("profile.csv", "s_m,left_m,right_m\n0,0,0\n1,0.1,-0.1\n3,0.1,0\n");
  const RoadEvent t = RoadEvent::parse("table:file=" + path);
  double slope = 0;
  EXPECT_NEAR(t.height(0.5, 0, &slope), 0.05, 1e-15);
  EXPECT_NEAR(slope, 0.1, 1e-15);
  EXPECT_NEAR(t.height(0.5, 1, &slope), -0.05, 1e-15);
  EXPECT_NEAR(t.height(2.0, 1, &slope), -0.05, 1e-15);
  EXPECT_EQ(t.height(5.0, 0, &slope), 0.1);
  EXPECT_EQ(t.height(-1.0, 0, &slope), 0.0);
  const std::string bad = test::write_temp("profile_bad.csv", "0,0\n1,0.1\n0.5,0.2\n");
  EXPECT_NE(std::string(test::input_error([&] { RoadEvent::parse("table:file=" + bad); }).what())
                .find("must be above the previous row's 1 (increasing)"),
            std::string::npos);
}

TEST(Waveform, StepPulseAndSine) {
  const Waveform p = Waveform::parse("pulse:t0=1 ms,rise=1e-3,width=2e-3,fall=4e-3");
  double rate = 0;
  EXPECT_EQ(p.value(0.5e-3, &rate), 0.0);
  EXPECT_NEAR(p.value(1.5e-3, &rate), 0.5, 1e-12);
  EXPECT_NEAR(rate, 1e3, 1e-9);
  EXPECT_EQ(p.value(3e-3, &rate), 1.0);
  EXPECT_NEAR(p.value(6e-3, &rate), 0.5, 1e-12);  // half way down the 4 ms fall
  EXPECT_NEAR(rate, -250.0, 1e-9);
  EXPECT_EQ(p.value(9e-3, &rate), 0.0);
  EXPECT_EQ(p.breakpoints(), (std::vector<double>{1e-3, 2e-3, 4e-3, 8e-3}));
  const Waveform s = Waveform::parse("sine:f=2,cycles=3");
  EXPECT_NEAR(s.value(0.125, &rate), 1.0, 1e-15);
  EXPECT_NEAR(rate, 0.0, 1e-12);
  EXPECT_EQ(s.value(1.6, &rate), 0.0);  // after its 3 cycles
  const Waveform st = Waveform::parse("step:t0=0.1,rise=0.01");
  EXPECT_EQ(st.value(1.0, &rate), 1.0);
}

TEST(Waveform, RefusedSpecsNameTheRule) {
  auto msg = [](const std::string& spec) {
    return std::string(test::input_error([&] { Waveform::parse(spec); }).what());
  };
  EXPECT_NE(msg("sine").find("a sine needs f=FREQUENCY"), std::string::npos);
  EXPECT_NE(msg("step:rise=0").find("rise = 0 violates 1e-09 <= rise"), std::string::npos);
  EXPECT_NE(msg("step:t0=1 m").find("has the dimension of length, expected time"), std::string::npos);
  EXPECT_NE(msg("step:t0=1,t0=2").find("key 't0' given twice"), std::string::npos);
  EXPECT_NE(msg("saw").find("unknown waveform 'saw'"), std::string::npos);
  EXPECT_NE(msg("step:t0").find("expected key=value"), std::string::npos);
}

}  // namespace
}  // namespace hydronet
