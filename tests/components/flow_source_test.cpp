// FlowSource: injects Q = flow e^(j phase) into port b, drawn from port a; open
// circuit when sources are zeroed. Oracles: the hand-solved node pressures of
// a valve R in parallel with a volume C, p = Q R/(1 + sRC), and of two volumes.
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

// Solves Y(s) x = b with b the sources' excitation; returns the pressure at `node`.
cplx driven_pressure(const Network& net, const std::string& node, cplx s) {
  AcSolver ac(net);
  ac.factor(s);
  std::vector<cplx> x(static_cast<std::size_t>(net.size()));
  net.assemble_sources(x.data());
  ac.solve(x.data(), 1);
  return x[static_cast<std::size_t>(net.node_index(node))];
}

// Valve R = 1e9 from n to tank in parallel with a 1 L volume at n, plus `extra`.
std::string rc_node(const std::string& extra) {
  return R"({"components":[)"
         R"({"name":"v","type":"Valve","ports":{"a":"n","b":"tank"},"params":{"loss_coefficient":1e9}},)"
         R"({"name":"vol","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}})" +
         extra + "]}";
}

const double kR = 1e9, kC = 1e-3 / kBeta;
cplx rc_parallel(cplx s) { return kR / (1.0 + s * kR * kC); }

}  // namespace

// Oracle: zeroed, the source is an open circuit: Z_n = R || 1/(sC) = R/(1 + sRC)
// with or without it (R at s -> 0, 1/(sC) at s -> inf).
TEST(FlowSource, IsOpenWhenZeroed) {
  const Network with = build_text(
      rc_node(R"(,{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":1e-4}})"));
  const Network without = build_text(rc_node(""));
  for (double f : {1e-6, 0.1, 3.0, 70.0, 900.0, 1e6}) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(with, "n", s), rc_parallel(s)), 1e-12) << f;
    EXPECT_LE(rel_err(port_z(without, "n", s), rc_parallel(s)), 1e-12) << f;
  }
  EXPECT_LE(rel_err(port_z(with, "n", s_at(1e-6)), kR), 1e-8);
  EXPECT_LE(rel_err(port_z(with, "n", s_at(1e9)), 1.0 / (s_at(1e9) * kC)), 1e-6);
}

// Oracle: p_n = Q R/(1 + sRC), Q = flow e^(j phase); reversed ports draw the
// flow out of n, p_n = -Q R/(1 + sRC).
TEST(FlowSource, DrivesTheExpectedPressure) {
  const cplx q = std::polar(1e-4, 30.0 * M_PI / 180.0);
  const Network into =
      build_text(rc_node(R"(,{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},)"
                         R"("params":{"flow":1e-4,"phase_deg":30}})"));
  const Network out_of =
      build_text(rc_node(R"(,{"name":"src","type":"FlowSource","ports":{"a":"n","b":"tank"},)"
                         R"("params":{"flow":1e-4,"phase_deg":30}})"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(driven_pressure(into, "n", s), q * rc_parallel(s)), 1e-12) << f;
    EXPECT_LE(rel_err(driven_pressure(out_of, "n", s), -q * rc_parallel(s)), 1e-12) << f;
  }
  // s -> 0: all the flow through the valve, p = Q R.
  EXPECT_LE(rel_err(driven_pressure(into, "n", s_at(1e-6)), q * kR), 1e-8);
}

// Oracle: a source between two volumes C1 (at a) and C2 (at b) moves fluid from
// one to the other: p_b = Q/(sC2), p_a = -Q/(sC1).
TEST(FlowSource, BetweenTwoVolumes) {
  const double c1 = 1e-3 / kBeta, c2 = 4e-3 / kBeta;
  const Network net = build_text(
      R"({"components":[{"name":"src","type":"FlowSource","ports":{"a":"n1","b":"n2"},"params":{"flow":2e-4}},)"
      R"({"name":"v1","type":"Volume","ports":{"a":"n1"},"params":{"volume":1e-3}},)"
      R"({"name":"v2","type":"Volume","ports":{"a":"n2"},"params":{"volume":4e-3}}]})");
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(driven_pressure(net, "n2", s), 2e-4 / (s * c2)), 1e-12) << f;
    EXPECT_LE(rel_err(driven_pressure(net, "n1", s), -2e-4 / (s * c1)), 1e-12) << f;
  }
}

// Oracle: the parameter messages, and the topology rule that a source is no
// path to tank (a node fed only by a flow source floats).
TEST(FlowSource, Errors) {
  EXPECT_TRUE(
      fails_with(rc_node(R"(,{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"}})"),
                 "test.json: /components/2/params: FlowSource 'src': missing required parameter 'flow' "
                 "[m^3 s^-1]: Flow amplitude Q"));
  EXPECT_TRUE(fails_with(
      rc_node(R"(,{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":"big"}})"),
      "test.json: /components/2/params/flow: FlowSource 'src': flow = \"big\" must be a number or "
      "\"$NAME\" of a named parameter (in m^3 s^-1)"));
  EXPECT_TRUE(fails_with(
      R"({"components":[{"name":"src","type":"FlowSource","ports":{"a":"tank","b":"x"},"params":{"flow":1}}]})",
      "test.json: node x has no path to 'tank'"));
}

}  // namespace hydronet
