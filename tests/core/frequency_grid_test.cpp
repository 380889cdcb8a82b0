// Frequency lists and grids (core/base/frequency_grid.cpp). Oracles: grids
// written out by hand (equal steps, equal ratios), the end points exactly, and
// the input rules of the header (finite, > 0, STOP >= START, COUNT integral).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/frequency_grid.hpp>

namespace hydronet {
namespace {

TEST(FrequencyGrid, LinearGridHasEqualStepsAndExactEnds) {
  EXPECT_EQ(linear_grid(1.0, 5.0, 5), (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(linear_grid(2.0, 3.0, 3), (std::vector<double>{2.0, 2.5, 3.0}));
  EXPECT_EQ(linear_grid(7.0, 9.0, 1), (std::vector<double>{7.0}));  // one point: START
  EXPECT_TRUE(linear_grid(1.0, 2.0, 0).empty());
}

TEST(FrequencyGrid, LogGridHasEqualRatiosAndExactEnds) {
  const std::vector<double> g = log_grid(1.0, 1000.0, 4);  // decades: 1, 10, 100, 1000
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g.front(), 1.0);
  EXPECT_EQ(g.back(), 1000.0);  // exact, not 1000 (1 +- ulp)
  EXPECT_NEAR(g[1], 10.0, 1e-13 * 10.0);
  EXPECT_NEAR(g[2], 100.0, 1e-13 * 100.0);
  // A non-decade example: 0.5 .. 80 Hz in 9 points, ratio 160^(1/8).
  const std::vector<double> h = log_grid(0.5, 80.0, 9);
  const double ratio = std::pow(160.0, 1.0 / 8.0);
  for (std::size_t k = 1; k < h.size(); ++k) EXPECT_NEAR(h[k] / h[k - 1], ratio, 1e-13) << k;
  EXPECT_EQ(h.back(), 80.0);
  EXPECT_EQ(log_grid(3.0, 30.0, 1), (std::vector<double>{3.0}));
}

TEST(FrequencyGrid, ListParsesEveryItemInOrder) {
  EXPECT_EQ(parse_frequency_list("1,2.5,10"), (std::vector<double>{1.0, 2.5, 10.0}));
  EXPECT_EQ(parse_frequency_list("1e3"), (std::vector<double>{1000.0}));
  EXPECT_EQ(parse_frequency_list("10,1"), (std::vector<double>{10.0, 1.0}));  // order kept
}

TEST(FrequencyGrid, ListRefusesNonNumbersAndNonPositiveOrInfiniteFrequencies) {
  for (const char* bad : {"", "1,,2", "abc", "1,2x", "0", "-1", "1,0,2", "inf", "nan", "1e999"})
    EXPECT_THROW(parse_frequency_list(bad), InputError) << "'" << bad << "'";
}

TEST(FrequencyGrid, RangeAndCountAreBounded) {
  for (const char* bad : {"1e308", "1e300", "1e-300", "9.9e-7", "1.01e9"})
    EXPECT_THROW(parse_frequency_list(bad), InputError) << "'" << bad << "'";
  EXPECT_EQ(parse_frequency_list("1e-6,1e9"), (std::vector<double>{kMinFrequencyHz, kMaxFrequencyHz}));
  EXPECT_EQ(parse_frequency_sweep("1:2:100000").size(), 100000u);
  EXPECT_THROW(check_frequencies({1.0, 1e300}), InputError);
  EXPECT_THROW(check_frequencies(std::vector<double>(100001, 1.0)), InputError);
  EXPECT_NO_THROW(check_frequencies(std::vector<double>(100000, 1.0)));
  try {
    parse_frequency_sweep("1:10:10000000");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sweep_hz");
    EXPECT_NE(std::string(e.what()).find("1..100000"), std::string::npos) << e.what();
  }
}

TEST(FrequencyGrid, ListMessageNamesTheBadItem) {
  try {
    parse_frequency_list("1,abc,3");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
  }
}

TEST(FrequencyGrid, SweepLinearByDefaultAndLogOnRequest) {
  EXPECT_EQ(parse_frequency_sweep("1:5:5"), (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_frequency_sweep("1:5:5:lin"), (std::vector<double>{1, 2, 3, 4, 5}));
  const std::vector<double> g = parse_frequency_sweep("1:100:3:log");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], 1.0);
  EXPECT_NEAR(g[1], 10.0, 1e-13 * 10.0);
  EXPECT_EQ(g[2], 100.0);
  EXPECT_EQ(parse_frequency_sweep("4:4:1"), (std::vector<double>{4.0}));
}

TEST(FrequencyGrid, SweepRefusesMalformedRanges) {
  for (const char* bad : {"1:5", "1:5:5:log:x", "a:5:5", "1:b:5", "1:5:c", "1:5:2.5", "1:5:0", "1:5:-3",
                          "1:5:2e7", "1:5:100001", "1e-308:1e308:5:log", "1e-7:1:3", "1:2e9:3", "0:5:5",
                          "-1:5:5", "1:0:5", "5:1:5", "1:5:5:exp"})
    EXPECT_THROW(parse_frequency_sweep(bad), InputError) << "'" << bad << "'";
}

}  // namespace
}  // namespace hydronet
