// Finite or refused (issue 13): every number read is finite and in range,
// and a result that is not finite is an error naming the frequency and the
// output, never a NaN. Oracles: the rules as the headers state them
// (parameter.hpp usable_real, frequency_grid.hpp), and hand-made cases whose
// exact result overflows double (two valves of 1e308 in series: 2e308).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>

#include <hydronet/analysis/results.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::build_text;
using test::fails_with;
using test::input_error;
using test::s_at;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FiniteOrRefused, UsableRealsAreFiniteAndZeroOrNormal) {
  const double dmin = std::numeric_limits<double>::min();
  for (double ok : {0.0, -0.0, 1.0, -1e300, dmin, -dmin, std::numeric_limits<double>::max()})
    EXPECT_TRUE(usable_real(ok)) << ok;
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {1e-320, -1e-320, dmin / 2, std::nan(""), inf, -inf})
    EXPECT_FALSE(usable_real(bad)) << bad;
  // The declared rule alone would pass a subnormal "> 0"; the spec does not.
  EXPECT_FALSE(ParamSpec::real("length", "m", "l").greater_than(0).satisfies(1e-320));
  EXPECT_TRUE(ParamSpec::real("length", "m", "l").greater_than(0).satisfies(dmin));
}

// An unbounded parameter (a source's amplitude) obeys the rule too.
TEST(FiniteOrRefused, SubnormalValueOfAnUnboundedParameterIsRefused) {
  EXPECT_TRUE(fails_with(
      R"({"components":[{"name":"q","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":-1e-320}},)"
      R"({"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}}]})",
      "/components/0/params/flow: FlowSource 'q': flow = -1e-320 violates flow is finite and 0 or of "
      "magnitude"));
}

TEST(FiniteOrRefused, DerivedQuantityNamesComponentParametersAndPointer) {
  EXPECT_TRUE(fails_with(
      R"({"components":[{"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-300,"bulk_modulus":1e300}}]})",
      "/components/0/params/volume: Volume 'v': compliance V/beta = 0 from volume = 1e-300, bulk_modulus = "
      "1e+300 is "
      "not a finite, non-zero number"));
}

// The backstop: every value is in range, the exact impedance 2e308 of two
// valves of 1e308 in series is not a double; one valve alone is.
TEST(FiniteOrRefused, NonFiniteImpedanceNamesFrequencyAndPort) {
  const std::string valve_a =
      R"({"name":"a","type":"Valve","ports":{"a":"n","b":"m"},"params":{"loss_coefficient":1e308}})";
  const Network one =
      build_text(R"({"components":[)" + valve_a +
                 R"(,{"name":"v","type":"Volume","ports":{"a":"m"},"params":{"volume":1e-3}}]})");
  Eigen::MatrixXcd z;
  PortImpedance(one, {"n"}).compute(s_at(1.0), z);
  EXPECT_NEAR(z(0, 0).real(), 1e308, 1e294);
  const Network two = build_text(
      R"({"components":[)" + valve_a +
      R"(,{"name":"b","type":"Valve","ports":{"a":"m","b":"tank"},"params":{"loss_coefficient":1e308}}]})");
  PortImpedance pz(two, {"n"});
  const InputError e = input_error([&] { pz.compute(s_at(2.0), z); });
  EXPECT_TRUE(has(e.what(), "the result is not finite at f = 2 Hz: impedance Z(n, n) = inf")) << e.what();
  // Through the library's result call (what the CLI and Python print).
  const InputError r = input_error([&] { (void)port_impedance(two, {"n"}, {3.0}); });
  EXPECT_TRUE(has(r.what(), "f = 3 Hz: impedance Z(n, n)")) << r.what();
}

TEST(FiniteOrRefused, NonFiniteTransferRatioNamesFrequencyAndNodes) {
  const Network net = build_text(
      R"({"components":[{"name":"L","type":"Inertance","ports":{"a":"n","b":"m"},"params":{"inertance":1e300}},)"
      R"({"name":"v","type":"Volume","ports":{"a":"m"},"params":{"volume":1e-3}},)"
      R"({"name":"w","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}}]})");
  const InputError e = input_error([&] { (void)transfer_ratios(net, "n", {"m"}, {1e9}); });
  EXPECT_TRUE(has(e.what(), "f = 1e+09 Hz: transfer ratio p(m)/p(n)")) << e.what();
}

TEST(FiniteOrRefused, ResultCallsCheckTheirFrequencies) {
  const Network net = build_text(
      R"({"components":[{"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}}]})");
  for (double f : {1e300, 1e-300, 0.0, std::nan("")}) {
    const InputError e = input_error([&] { (void)port_impedance(net, {"n"}, {f}); });
    EXPECT_EQ(e.field(), "frequencies_hz") << f;
  }
  EXPECT_EQ(input_error([&] {
              (void)port_impedance(net, {"n"}, std::vector<double>(kMaxFrequencies + 1, 1.0));
            }).field(),
            "frequencies_hz");
}

}  // namespace
}  // namespace hydronet
