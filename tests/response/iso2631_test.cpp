// ISO 2631-1 weightings and one-third-octave bands (core/iso2631.*) against the
// table of modelling notes 4.2: |Wk|, |Wd|, |We| at the 23 exact centres
// 10^(n/10), n = -3..19, to the table's printed 4 digits; band edges
// f_c 10^(+-1/20); exactly 23 bands over 0.5-80 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <hydronet/analysis/iso2631.hpp>

namespace hydronet::test {
namespace {

// Notes 4.2 (nominal centres 0.5 ... 80 Hz).
const double kWk[23] = {.4188,  .4588, .4767, .4825, .4846, .4935, .5308, .6335, .8071, .9648, 1.0392, 1.0544,
                        1.0374, .9884, .8989, .7743, .6373, .5103, .4031, .3160, .2451, .1857, .1339};
const double kWd[23] = {.8540, .9443, .9914, 1.0110, 1.0071, .9707, .8913, .7733, .6398, .5143, .4081, .3226,
                        .2550, .2017, .1597, .1266,  .1004,  .0796, .0630, .0496, .0387, .0295, .0213};
const double kWe[23] = {.8635, .9389, .9423, .8798, .7683, .6372, .5127, .4070, .3218, .2543, .2012, .1594,
                        .1263, .1002, .0795, .0631, .0501, .0397, .0315, .0248, .0194, .0147, .0106};
const double kNominal[23] = {0.5, 0.63, 0.8,  1,  1.25, 1.6, 2,    2.5, 3.15, 4,  5, 6.3,
                             8,   10,   12.5, 16, 20,   25,  31.5, 40,  50,   63, 80};

// Rounding tolerance of a 4-digit table: 6e-4 relative or 1e-4 absolute.
void expect_table(double value, double printed, const char* what, double f) {
  const double err = std::abs(value - printed);
  EXPECT_TRUE(err <= 6e-4 * std::abs(printed) || err <= 1e-4)
      << what << " at " << f << " Hz: " << value << " vs table " << printed;
}

TEST(Iso2631, WeightingsMatchTableAtExactCentres) {
  for (int i = 0; i < 23; ++i) {
    const double f = std::pow(10.0, (i - 3) / 10.0);
    ASSERT_NEAR(f, kNominal[i], 0.03 * kNominal[i]);
    expect_table(std::abs(iso2631_weighting(Weighting::Wk, f)), kWk[i], "Wk", f);
    expect_table(std::abs(iso2631_weighting(Weighting::Wd, f)), kWd[i], "Wd", f);
    expect_table(std::abs(iso2631_weighting(Weighting::We, f)), kWe[i], "We", f);
  }
  // ISO 2631-1 Table 3 spot values (3 digits): Wk 0.482 at 1 Hz, 1.054 at 6.3 Hz.
  EXPECT_NEAR(std::abs(iso2631_weighting(Weighting::Wk, 1.0)), 0.482, 0.0006);
  EXPECT_NEAR(std::abs(iso2631_weighting(Weighting::Wk, std::pow(10.0, 0.8))), 1.054, 0.0006);
}

TEST(Iso2631, BandsAreExactThirdOctaves) {
  const std::vector<ThirdOctaveBand> bands = third_octave_bands();
  ASSERT_EQ(bands.size(), 23u);
  EXPECT_EQ(third_octave_bands(0.5, 80.0).size(), 23u);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const double fc = std::pow(10.0, (static_cast<double>(i) - 3.0) / 10.0);
    EXPECT_NEAR(bands[i].centre_hz, fc, 1e-12 * fc);
    EXPECT_NEAR(bands[i].lower_hz, fc * std::pow(10.0, -1.0 / 20.0), 1e-12 * fc);
    EXPECT_NEAR(bands[i].upper_hz, fc * std::pow(10.0, 1.0 / 20.0), 1e-12 * fc);
    // Geometric centre of its edges; adjacent bands share their edge.
    EXPECT_NEAR(std::sqrt(bands[i].lower_hz * bands[i].upper_hz), fc, 1e-12 * fc);
    if (i > 0) {
      EXPECT_NEAR(bands[i].lower_hz, bands[i - 1].upper_hz, 1e-12 * fc);
    }
  }
  EXPECT_NEAR(bands.front().lower_hz, 0.4467, 1e-4);
  EXPECT_NEAR(bands.back().upper_hz, 89.125, 1e-3);
  // Centres inside [f_min, f_max] only.
  EXPECT_EQ(third_octave_bands(1.0, 10.0).size(), 11u);
  EXPECT_EQ(third_octave_bands(0.55, 0.6).size(), 0u);
}

}  // namespace
}  // namespace hydronet::test
