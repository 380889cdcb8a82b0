// PressureSource: p_b - p_a = P = pressure e^(j phase); a short when sources are
// zeroed. Oracles: the hand-solved divider of a source feeding a valve R into a
// volume C: p_n = P/(1 + sRC), source flow q = P sC/(1 + sRC).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using test::build_text;
using test::fails_with;
using test::port_z;
using test::rel_err;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};
constexpr double kBeta = 1.1e9;  // bulk modulus of build_text's default fluid

// x = Y(s)^-1 b, b the sources' excitation (all unknowns).
std::vector<cplx> driven(const Network& net, cplx s) {
  AcSolver ac(net);
  ac.factor(s);
  std::vector<cplx> x(static_cast<std::size_t>(net.size()));
  net.assemble_sources(x.data());
  ac.solve(x.data(), 1);
  return x;
}

cplx at_node(const Network& net, const std::vector<cplx>& x, const std::string& node) {
  return x[static_cast<std::size_t>(net.node_index(node))];
}

cplx at_unknown(const Network& net, const std::vector<cplx>& x, const std::string& name) {
  for (std::size_t i = 0; i < net.unknowns().size(); ++i)
    if (net.unknowns()[i].name == name) return x[i];
  ADD_FAILURE() << "no unknown " << name;
  return 0.0;
}

// Source (ports a, b) -> node m; valve R = 1e9 from m to n; 1 L volume at n.
std::string divider(const std::string& a, const std::string& b, const std::string& params) {
  return R"({"components":[{"name":"ps","type":"PressureSource","ports":{"a":")" + a + R"(","b":")" + b +
         R"("},"params":{)" + params +
         R"(}},)"
         R"({"name":"v","type":"Valve","ports":{"a":"m","b":"n"},"params":{"loss_coefficient":1e9}},)"
         R"({"name":"vol","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}}]})";
}

const double kR = 1e9, kC = 1e-3 / kBeta;

}  // namespace

// Oracle: zeroed, the source is a short: Z_n = R || 1/(sC) = R/(1 + sRC)
// (-> R at s -> 0, -> 1/(sC) at s -> inf), and Z_m = 0 at the node it holds.
TEST(PressureSource, IsShortWhenZeroed) {
  const Network net = build_text(divider("tank", "m", R"("pressure":1e5)"));
  for (double f : {1e-6, 0.1, 3.0, 70.0, 900.0, 1e6}) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), kR / (1.0 + s * kR * kC)), 1e-12) << f;
    EXPECT_LE(std::abs(port_z(net, "m", s)), 1e-6) << f;
  }
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e-6)), kR), 1e-8);
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e9)), 1.0 / (s_at(1e9) * kC)), 1e-6);
}

// Oracle: p_m = P, p_n = P/(1 + sRC), source flow (a -> b, into m)
// q = P sC/(1 + sRC); P = pressure e^(j phase). Reversed ports give -P.
TEST(PressureSource, DrivesTheExpectedPressureAndFlow) {
  const cplx p = std::polar(1e5, -60.0 * M_PI / 180.0);
  const Network net = build_text(divider("tank", "m", R"("pressure":1e5,"phase_deg":-60)"));
  const Network reversed = build_text(divider("m", "tank", R"("pressure":1e5,"phase_deg":-60)"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const cplx h = 1.0 / (1.0 + s * kR * kC);
    const std::vector<cplx> x = driven(net, s);
    EXPECT_LE(rel_err(at_node(net, x, "m"), p), 1e-12) << f;
    EXPECT_LE(rel_err(at_node(net, x, "n"), p * h), 1e-12) << f;
    EXPECT_LE(rel_err(at_unknown(net, x, "ps.q"), p * s * kC * h), 1e-12) << f;
    const std::vector<cplx> y = driven(reversed, s);
    EXPECT_LE(rel_err(at_node(reversed, y, "n"), -p * h), 1e-12) << f;
  }
  // s -> 0: no flow, the volume sits at P; s -> inf: p_n -> P/(sRC).
  EXPECT_LE(rel_err(at_node(net, driven(net, s_at(1e-6)), "n"), p), 1e-8);
  EXPECT_LE(rel_err(at_node(net, driven(net, s_at(1e9)), "n"), p / (s_at(1e9) * kR * kC)), 1e-6);
}

// Oracle: two ideal pressure sources in parallel leave their flows undefined:
// the solver reports a singular network naming the frequency.
TEST(PressureSource, ParallelSourcesAreSingular) {
  const Network net = build_text(
      R"({"components":[{"name":"p1","type":"PressureSource","ports":{"a":"tank","b":"m"},"params":{"pressure":1}},)"
      R"({"name":"p2","type":"PressureSource","ports":{"a":"tank","b":"m"},"params":{"pressure":2}}]})");
  AcSolver ac(net);
  try {
    ac.factor(s_at(3.0));
    ADD_FAILURE() << "no SingularError";
  } catch (const SingularError& e) {
    EXPECT_NE(std::string(e.what()).find("the network is singular at f = 3 Hz"), std::string::npos)
        << e.what();
  }
}

// Oracle: the parameter messages.
TEST(PressureSource, ParameterErrors) {
  EXPECT_TRUE(fails_with(divider("tank", "m", ""),
                         "test.json: /components/0/params: PressureSource 'ps': missing required "
                         "parameter 'pressure' [Pa]: Pressure amplitude P"));
  EXPECT_TRUE(fails_with(divider("tank", "m", R"("pressure":1e5,"phase":10)"),
                         "test.json: /components/0/params/phase: PressureSource 'ps': unknown "
                         "parameter 'phase'"));
}

}  // namespace hydronet
