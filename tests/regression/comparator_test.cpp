// The golden-result comparator. Oracles: the tolerance rule |a - b| <=
// absolute + relative max(|b|, zero_floor) evaluated by hand at the boundary and
// sha256sum's digests. The regress workflow through the CLI:
// regress_workflow_cli_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/regression.hpp>
#include <hydronet/base/sha256.hpp>

namespace hydronet {
namespace {

using nlohmann::json;

TEST(RegressionComparator, RelativeToleranceJustInsideAndOutside) {
  Tolerance t;
  t.relative = 1e-6;
  EXPECT_LE(deviation_ratio(1.0 + 0.999e-6, 1.0, t), 1.0);
  EXPECT_GT(deviation_ratio(1.0 + 1.001e-6, 1.0, t), 1.0);
  EXPECT_LE(deviation_ratio(-2.0 - 1.998e-6, -2.0, t), 1.0);
  EXPECT_GT(deviation_ratio(-2.0 - 2.002e-6, -2.0, t), 1.0);
}

TEST(RegressionComparator, AbsoluteToleranceAndZeroFloor) {
  Tolerance t;
  t.relative = 1e-3;
  t.absolute = 1e-9;
  EXPECT_LE(deviation_ratio(0.99e-9, 0.0, t), 1.0);  // only the absolute part applies at 0
  EXPECT_GT(deviation_ratio(1.01e-9, 0.0, t), 1.0);
  t.absolute = 0.0;
  t.zero_floor = 1e-3;                               // values below the floor are judged as if they were 1e-3
  EXPECT_LE(deviation_ratio(0.99e-6, 0.0, t), 1.0);  // 1e-3 * 1e-3 = 1e-6 allowed
  EXPECT_GT(deviation_ratio(1.01e-6, 0.0, t), 1.0);
  EXPECT_LE(deviation_ratio(1.0 + 0.99e-3, 1.0, t), 1.0);  // above the floor: relative
}

TEST(RegressionComparator, ComplexValuesUseTheModulusOfTheDifference) {
  Tolerance t;
  t.relative = 1e-6;
  const std::complex<double> b(3.0, 4.0);                                         // |b| = 5, allowance 5e-6
  EXPECT_LE(deviation_ratio(b + std::complex<double>(3e-6, 3.9e-6), b, t), 1.0);  // |d| = 4.92e-6
  EXPECT_GT(deviation_ratio(b + std::complex<double>(3e-6, 4.1e-6), b, t), 1.0);  // |d| = 5.08e-6
}

TEST(RegressionComparator, NanAndInfAlwaysFail) {
  Tolerance t;
  t.relative = 1.0;
  t.absolute = 1e300;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(deviation_ratio(nan, 1.0, t) <= 1.0);
  EXPECT_FALSE(deviation_ratio(inf, 1.0, t) <= 1.0);
  EXPECT_FALSE(deviation_ratio(1.0, nan, t) <= 1.0);
  EXPECT_FALSE(deviation_ratio(std::complex<double>(nan, 0), {1, 0}, t) <= 1.0);
  EXPECT_FALSE(frequency_ratio(nan, 1.0, t) <= 1.0);
}

TEST(RegressionComparator, MovedResonanceWithinAndBeyondTheFrequencyTolerance) {
  Tolerance t;
  t.frequency_relative = 1e-3;
  const json expected = {
      {"modes", {{{"frequency_hz", 2.0}, {"damping_ratio", 0.1}, {"dominant_dof", "roll"}}}}};
  json moved = expected;
  moved["modes"][0]["frequency_hz"] = 2.0 * (1 + 0.9e-3);
  for (const auto& q : compare_case("modes", expected, moved, t, json::object()))
    EXPECT_TRUE(q.pass) << q.quantity;
  moved["modes"][0]["frequency_hz"] = 2.0 * (1 + 1.1e-3);
  bool frequency_failed = false;
  for (const auto& q : compare_case("modes", expected, moved, t, json::object()))
    if (q.quantity == "frequency_hz") frequency_failed = !q.pass;
  EXPECT_TRUE(frequency_failed);
  // Impedance peaks use the same rule.
  const json ez = {
      {"frequencies_hz", {1.0}}, {"ports", {"a"}}, {"impedance", {{{{1.0, 0.0}}}}}, {"peaks_hz", {5.0}}};
  json az = ez;
  az["peaks_hz"][0] = 5.0 * (1 + 2e-3);
  bool peak_failed = false;
  for (const auto& q : compare_case("impedance", ez, az, t, json::object()))
    if (q.quantity == "peaks_hz") peak_failed = !q.pass;
  EXPECT_TRUE(peak_failed);
}

TEST(RegressionComparator, PerQuantityToleranceOverridesTheDefault) {
  Tolerance t;
  t.relative = 1e-9;
  const json ef = {{"rms", {{"a_w", 1.0}, {"sws.fl", 1.0}}}},
             af = {{"rms", {{"a_w", 1.0 + 1e-6}, {"sws.fl", 1.0}}}};
  for (const auto& q : compare_case("response", ef, af, t, json::object()))
    if (q.quantity == "rms.a_w") {
      EXPECT_FALSE(q.pass);
    }
  const json per = {{"rms.a_w", {{"relative", 1e-5}}}};
  for (const auto& q : compare_case("response", ef, af, t, per)) EXPECT_TRUE(q.pass) << q.quantity;
}

TEST(RegressionComparator, Sha256MatchesKnownDigests) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

}  // namespace
}  // namespace hydronet
