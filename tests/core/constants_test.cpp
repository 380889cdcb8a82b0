// Named constants (core/base/constants.hpp, analysis/iso2631.hpp). Oracles:
// the defining values (CGPM g_n, 1 km/h = 1/3.6 m/s) and the bit identity
// two_pi * x == 2.0 * M_PI * x that the refactoring to named constants relies on.
#include <gtest/gtest.h>

#include <cmath>

#include <hydronet/analysis/iso2631.hpp>
#include <hydronet/base/constants.hpp>

namespace hydronet {
namespace {

TEST(Constants, DefiningValues) {
  EXPECT_EQ(standard_gravity, 9.80665);
  EXPECT_EQ(72.0 / kmh_per_m_per_s, 20.0);
  EXPECT_EQ(two_pi, 2.0 * M_PI);
  for (double x : {0.1, 1.0 / 3.0, 80.0, 12345.678}) EXPECT_EQ(two_pi * x, 2.0 * M_PI * x) << x;
}

TEST(Constants, Iso2631Factors) {
  EXPECT_EQ(iso2631::k_vertical, 1.0);
  EXPECT_EQ(iso2631::k_pitch, 0.4);
  EXPECT_EQ(iso2631::k_roll, 0.63);
  // The comfort range holds the 23 one-third-octave bands 0.5 .. 80 Hz.
  EXPECT_EQ(iso2631::band_low_hz, 0.5);
  EXPECT_EQ(iso2631::band_high_hz, 80.0);
  EXPECT_EQ(third_octave_bands().size(), 23u);
}

}  // namespace
}  // namespace hydronet
