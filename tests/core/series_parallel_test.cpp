// The series-parallel reduction of a one-port impedance (network/series_parallel.hpp).
// Oracles: the exact discrete ladder Z_c coth(N g) in closed form, and the
// sparse solves (KLU and the dense LU) of the same network's branch form.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::num;
using test::s_at;

// Z(port) through the reduction (checked to be used) and through `kind`.
struct Both {
  cplx reduced, sparse;
};
Both impedances(const Network& net, const std::string& port, cplx s, SolverKind kind) {
  PortImpedance red(net, {port});
  PortImpedance sp(net, {port}, kind);
  EXPECT_TRUE(red.reduced());
  EXPECT_FALSE(sp.reduced());
  Eigen::MatrixXcd a, b;
  red.compute(s, a);
  sp.compute(s, b);
  return {a(0, 0), b(0, 0)};
}

// The explicit ladder: N sections of Valve R/N + Inertance L/N, with C/2N of
// Volume at each end of each section (C/N at the inner nodes).
std::string explicit_ladder(int sections, double r, double l, double c, double beta) {
  std::ostringstream o;
  o << R"({"components": [)";
  const double vs = c * beta / sections;
  for (int k = 0; k < sections; ++k) {
    const std::string a = "n" + std::to_string(k), b = "n" + std::to_string(k + 1),
                      m = "m" + std::to_string(k);
    o << R"({"name": "r)" << k << R"(", "type": "Valve", "ports": {"a": ")" << a << R"(", "b": ")" << m
      << R"("}, "params": {"loss_coefficient": )" << num(r / sections) << "}},";
    o << R"({"name": "l)" << k << R"(", "type": "Inertance", "ports": {"a": ")" << m << R"(", "b": ")" << b
      << R"("}, "params": {"inertance": )" << num(l / sections) << "}},";
  }
  for (int k = 0; k <= sections; ++k)
    o << (k ? "," : "") << R"({"name": "c)" << k << R"(", "type": "Volume", "ports": {"a": "n)" << k
      << R"("}, "params": {"volume": )" << num((k == 0 || k == sections) ? vs / 2 : vs)
      << R"(, "bulk_modulus": )" << num(beta) << "}}";
  o << "]}";
  return o.str();
}

TEST(SeriesParallel, ExplicitLadderIsTheExactDiscreteLadder) {
  // A 10 m, 12 mm oil line (the ladder of bench/ladder_vs_ngspice.py).
  const double rho = 870, nu = 3.2e-5, beta = 1.1e9, len = 10, d = 0.012;
  const double area = M_PI * d * d / 4;
  const double r = 128 * rho * nu * len / (M_PI * std::pow(d, 4)), l = rho * len / area,
               c = area * len / beta;
  const int n = 2000;
  const Network net = test::build_text(explicit_ladder(n, r, l, c, beta));
  double worst = 0, worst_klu = 0;
  for (double f_hz : {0.1, 1.0, 13.0, 170.0, 1000.0}) {
    const cplx s = s_at(f_hz);
    const cplx zs = (r + s * l) / double(n), ys = s * c / double(n);
    const cplx zc = std::sqrt(zs / (ys * (1.0 + zs * ys / 4.0)));
    const cplx g = 2.0 * std::asinh(std::sqrt(zs * ys) / 2.0);  // cosh g = 1 + zy/2
    const cplx exact = zc / std::tanh(double(n) * g);
    const Both z = impedances(net, "n0", s, SolverKind::Klu);
    worst = std::max(worst, std::abs(z.reduced - exact) / std::abs(exact));
    worst_klu = std::max(worst_klu, std::abs(z.sparse - exact) / std::abs(exact));
  }
  std::cout << "[series-parallel] " << n << "-section explicit ladder: max relative error to the closed form "
            << worst << " (the sparse solve's: " << worst_klu << ")\n";
  EXPECT_LT(worst, 1e-11);
}

TEST(SeriesParallel, ExplicitLadderTransferIsOneOverCoshNg) {
  // The far end of N symmetric sections, open: p_N / p_0 = 1 / cosh(N g).
  const double r = 1.3e9, l = 7.7e7, c = 1.0e-12, beta = 1.1e9;
  const int n = 2000;
  const Network net = test::build_text(explicit_ladder(n, r, l, c, beta));
  const std::string far = "n" + std::to_string(n), mid = "n" + std::to_string(n / 2);
  TransferRatio red(net, "n0", {far, mid, "n0"});
  TransferRatio klu(net, "n0", {far, mid, "n0"}, SolverKind::Klu);
  ASSERT_TRUE(red.reduced());
  EXPECT_FALSE(klu.reduced());
  double worst = 0, worst_klu = 0, worst_mid = 0;
  Eigen::VectorXcd h, hk;
  for (double f_hz : {0.1, 1.0, 13.0, 170.0, 1000.0}) {
    const cplx s = s_at(f_hz);
    const cplx zs = (r + s * l) / double(n), ys = s * c / double(n);
    const cplx g = 2.0 * std::asinh(std::sqrt(zs * ys) / 2.0);  // cosh g = 1 + zy/2
    const cplx exact = 1.0 / std::cosh(double(n) * g);
    red.compute(s, h);
    klu.compute(s, hk);
    worst = std::max(worst, std::abs(h[0] - exact) / std::abs(exact));
    worst_klu = std::max(worst_klu, std::abs(hk[0] - exact) / std::abs(exact));
    // Half way along: cosh((N - k) g) / cosh(N g) for k = N/2.
    const cplx exact_mid = std::cosh(double(n - n / 2) * g) / std::cosh(double(n) * g);
    worst_mid = std::max(worst_mid, std::abs(h[1] - exact_mid) / std::abs(exact_mid));
    EXPECT_LT(std::abs(h[2] - 1.0), 1e-15);  // p_0 / p_0
  }
  std::cout << "[series-parallel] " << n << "-section ladder, p_N/p_0: max relative error to 1/cosh(Ng) "
            << worst << " (the sparse solve's: " << worst_klu << "); half way: " << worst_mid << "\n";
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_mid, 1e-10);
}

// Every component with two-terminal elements, nested in series and parallel,
// with a dead-end branch, a loop through an ideal connection and a part that
// meets the rest only at the tank.
constexpr const char* kMixed = R"({"components": [
  {"name": "v1", "type": "Valve", "ports": {"a": "p", "b": "a"}, "params": {"loss_coefficient": 2e9}},
  {"name": "v2", "type": "Valve", "ports": {"a": "p", "b": "a"}, "params": {"loss_coefficient": 5e9}},
  {"name": "i1", "type": "Inertance", "ports": {"a": "a", "b": "b"}, "params": {"inertance": 3e7}},
  {"name": "o1", "type": "Orifice", "ports": {"a": "b", "b": "c"}, "params": {"area": 2e-5, "operating_flow": 3e-4}},
  {"name": "pl", "type": "Pipe", "ports": {"a": "c", "b": "d"}, "params": {"length": 3, "diameter": 0.016, "model": "lumped", "segments": 6}},
  {"name": "acc", "type": "Accumulator", "ports": {"a": "d"}, "params": {"precharge_pressure": 2e6, "precharge_volume": 3e-4, "working_pressure": 3.5e6, "neck_loss_coefficient": 1e8, "neck_inertance": 2e6}},
  {"name": "acc0", "type": "Accumulator", "ports": {"a": "b"}, "params": {"precharge_pressure": 1e6, "precharge_volume": 1e-4, "working_pressure": 2e6}},
  {"name": "cv", "type": "CheckValve", "ports": {"a": "a", "b": "tank"}, "params": {"cracking_pressure": 1e5, "open_loss_coefficient": 4e9, "operating_pressure_drop": 2e5}},
  {"name": "rv", "type": "ReliefValve", "ports": {"a": "c", "b": "e"}, "params": {"set_pressure": 5e6, "pressure_flow_gradient": 1e10, "leakage_conductance": 1e-11}},
  {"name": "ve", "type": "Volume", "ports": {"a": "e"}, "params": {"volume": 2e-4}},
  {"name": "ideal", "type": "Valve", "ports": {"a": "e", "b": "f"}, "params": {"loss_coefficient": 0}},
  {"name": "vf", "type": "Valve", "ports": {"a": "f", "b": "e"}, "params": {"loss_coefficient": 1e9}},
  {"name": "vp", "type": "Volume", "ports": {"a": "p"}, "params": {"volume": 1e-4}},
  {"name": "dead1", "type": "Valve", "ports": {"a": "a", "b": "x"}, "params": {"loss_coefficient": 1e9}},
  {"name": "dead2", "type": "Inertance", "ports": {"a": "x", "b": "y"}, "params": {"inertance": 1e7}},
  {"name": "q", "type": "FlowSource", "ports": {"a": "tank", "b": "c"}, "params": {"flow": 1e-4}},
  {"name": "src", "type": "PressureSource", "ports": {"a": "tank", "b": "g"}, "params": {"pressure": 1e5}},
  {"name": "vg", "type": "Valve", "ports": {"a": "g", "b": "d"}, "params": {"loss_coefficient": 7e9}},
  {"name": "far1", "type": "Valve", "ports": {"a": "tank", "b": "h"}, "params": {"loss_coefficient": 1e9}},
  {"name": "far2", "type": "Volume", "ports": {"a": "h"}, "params": {"volume": 1e-4}}
]})";

TEST(SeriesParallel, EveryTwoTerminalComponentAgreesWithTheSparseSolves) {
  const Network net = test::build_text(kMixed);
  for (const std::string port : {"p", "a", "c", "d", "e", "x"})
    for (double f_hz : {0.01, 0.7, 9.0, 120.0, 3000.0})
      for (SolverKind kind : {SolverKind::Klu, SolverKind::Dense}) {
        const Both z = impedances(net, port, s_at(f_hz), kind);
        EXPECT_LT(std::abs(z.reduced - z.sparse), 1e-12 * std::abs(z.sparse))
            << "port " << port << " at " << f_hz << " Hz: " << z.reduced << " vs " << z.sparse;
      }
}

TEST(SeriesParallel, TransferRatiosAgreeWithTheSparseSolves) {
  // From several nodes to every node: in series, on a dead end (x, y), behind an
  // ideal connection (f), shorted to the tank by a zeroed source (g), and on a
  // part that meets the rest only at the tank (h).
  const Network net = test::build_text(kMixed);
  const std::vector<std::string> to = {"p", "a", "b", "c", "d", "e", "f", "x", "y", "g", "h"};
  for (const std::string from : {"p", "c", "e", "y"}) {
    TransferRatio red(net, from, to);
    TransferRatio klu(net, from, to, SolverKind::Klu);
    ASSERT_TRUE(red.reduced()) << from;
    Eigen::VectorXcd h, hk;
    for (double f_hz : {0.01, 0.7, 9.0, 120.0, 3000.0}) {
      red.compute(s_at(f_hz), h);
      klu.compute(s_at(f_hz), hk);
      for (Eigen::Index k = 0; k < h.size(); ++k)
        EXPECT_LT(std::abs(h[k] - hk[k]), 1e-12 * std::max(1.0, std::abs(hk[k])))
            << "p(" << to[k] << ")/p(" << from << ") at " << f_hz << " Hz: " << h[k] << " vs " << hk[k];
    }
  }
}

TEST(SeriesParallel, OnlyOnePortOfTwoTerminalElementsIsReduced) {
  const Network mixed = test::build_text(kMixed);
  EXPECT_FALSE(PortImpedance(mixed, {"p", "a"}).reduced());              // a matrix: the sparse solve
  EXPECT_FALSE(PortImpedance(mixed, {"p"}, SolverKind::Klu).reduced());  // asked for by name
  const Network distributed = test::build_text(R"({"components": [
    {"name": "pd", "type": "Pipe", "ports": {"a": "p", "b": "q"}, "params": {"length": 4, "diameter": 0.02}},
    {"name": "vq", "type": "Volume", "ports": {"a": "q"}, "params": {"volume": 1e-4}}]})");
  EXPECT_FALSE(PortImpedance(distributed, {"p"}).reduced());
  // A pressure source across the port: zeroed, it shorts the port to the tank.
  const Network shorted = test::build_text(R"({"components": [
    {"name": "src", "type": "PressureSource", "ports": {"a": "tank", "b": "p"}, "params": {"pressure": 1e5}},
    {"name": "vp", "type": "Volume", "ports": {"a": "p"}, "params": {"volume": 1e-4}}]})");
  EXPECT_FALSE(PortImpedance(shorted, {"p"}).reduced());
}

TEST(SeriesParallel, ABridgeKeepsTheSparseSolve) {
  // Wheatstone: p-a, p-b, a-b, a-tank, b-tank; no node joins just two elements.
  const Network bridge = test::build_text(R"({"components": [
    {"name": "r1", "type": "Valve", "ports": {"a": "p", "b": "a"}, "params": {"loss_coefficient": 1e9}},
    {"name": "r2", "type": "Valve", "ports": {"a": "p", "b": "b"}, "params": {"loss_coefficient": 2e9}},
    {"name": "r3", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 3e9}},
    {"name": "c1", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-4}},
    {"name": "c2", "type": "Volume", "ports": {"a": "b"}, "params": {"volume": 2e-4}}]})");
  PortImpedance pz(bridge, {"p"});
  EXPECT_FALSE(pz.reduced());
  // The same bridge hung off the tank beside a reducible port: decoupled, reduced.
  const Network beside = test::build_text(R"({"components": [
    {"name": "r0", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 1e9}},
    {"name": "r1", "type": "Valve", "ports": {"a": "tank", "b": "a"}, "params": {"loss_coefficient": 1e9}},
    {"name": "r2", "type": "Valve", "ports": {"a": "tank", "b": "b"}, "params": {"loss_coefficient": 2e9}},
    {"name": "r3", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 3e9}},
    {"name": "r4", "type": "Valve", "ports": {"a": "a", "b": "k"}, "params": {"loss_coefficient": 3e9}},
    {"name": "r5", "type": "Valve", "ports": {"a": "b", "b": "k"}, "params": {"loss_coefficient": 3e9}},
    {"name": "c1", "type": "Volume", "ports": {"a": "k"}, "params": {"volume": 1e-4}}]})");
  const Both z = impedances(beside, "p", s_at(3.0), SolverKind::Klu);
  EXPECT_EQ(z.reduced, cplx(1e9, 0.0));
  EXPECT_LT(std::abs(z.sparse - 1e9), 1e-6);
  // No flow from p reaches the bridge: its pressures are 0, as the sparse solve says.
  TransferRatio red(beside, "p", {"a", "b", "k"}), klu(beside, "p", {"a", "b", "k"}, SolverKind::Klu);
  ASSERT_TRUE(red.reduced());
  Eigen::VectorXcd h, hk;
  red.compute(s_at(3.0), h);
  klu.compute(s_at(3.0), hk);
  for (Eigen::Index k = 0; k < h.size(); ++k) {
    EXPECT_EQ(h[k], cplx(0.0));
    EXPECT_LT(std::abs(hk[k]), 1e-15);
  }
}

TEST(SeriesParallel, ZeroValuedElementsJoinOrDropTheirNodes) {
  // An orifice at zero flow (R = 0: an ideal connection) and a closed check
  // valve without leakage (no connection), each beside elements that keep
  // every node defined.
  const Network net = test::build_text(R"({"components": [
    {"name": "vp", "type": "Volume", "ports": {"a": "p"}, "params": {"volume": 1e-4}},
    {"name": "o0", "type": "Orifice", "ports": {"a": "p", "b": "a"}, "params": {"area": 2e-5, "operating_flow": 0}},
    {"name": "ra", "type": "Valve", "ports": {"a": "a", "b": "tank"}, "params": {"loss_coefficient": 1e9}},
    {"name": "shut", "type": "CheckValve", "ports": {"a": "a", "b": "b"}, "params": {"cracking_pressure": 1e5, "open_loss_coefficient": 4e9}},
    {"name": "rb", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 3e9}},
    {"name": "vb", "type": "Volume", "ports": {"a": "b"}, "params": {"volume": 2e-4}}]})");
  for (double f_hz : {0.3, 30.0}) {
    const Both z = impedances(net, "p", s_at(f_hz), SolverKind::Klu);
    EXPECT_LT(std::abs(z.reduced - z.sparse), 1e-12 * std::abs(z.sparse)) << f_hz << " Hz";
  }
  // A closed relief valve (no leakage) as the only way to r and s: their
  // pressures are undefined. Not reduced; the sparse solve reports it.
  const Network floating = test::build_text(R"({"components": [
    {"name": "vp", "type": "Volume", "ports": {"a": "p"}, "params": {"volume": 1e-4}},
    {"name": "shut", "type": "ReliefValve", "ports": {"a": "p", "b": "r"}, "params": {"set_pressure": 5e6, "pressure_flow_gradient": 1e10}},
    {"name": "rs", "type": "Valve", "ports": {"a": "r", "b": "s"}, "params": {"loss_coefficient": 1e9}}]})");
  PortImpedance pz(floating, {"p"});
  EXPECT_FALSE(pz.reduced());
  Eigen::MatrixXcd z;
  EXPECT_THROW(pz.compute(s_at(1.0), z), SingularError);
  EXPECT_FALSE(TransferRatio(floating, "p", {"r"}).reduced());
}

TEST(SeriesParallel, WhereTheReductionHasNoValueTheSparseSolveNamesTheCause) {
  // At s = 0 the closed ladder has no path to the tank: the reduction gives no
  // finite value, and the sparse solve reports the singular network as before.
  const Network net = test::build_text(explicit_ladder(3, 1e9, 1e7, 1e-12, 1e9));
  PortImpedance red(net, {"n0"});
  PortImpedance klu(net, {"n0"}, choose_solver(net.pattern()));  // the fallback's solver
  ASSERT_TRUE(red.reduced());
  Eigen::MatrixXcd z;
  std::string a, b;
  try {
    red.compute(cplx(0.0), z);
  } catch (const SingularError& e) {
    a = e.what();
  }
  try {
    klu.compute(cplx(0.0), z);
  } catch (const SingularError& e) {
    b = e.what();
  }
  EXPECT_NE(a.find("singular at f = 0 Hz"), std::string::npos) << a;
  EXPECT_EQ(a, b);
  // And it goes on at the next frequency.
  Eigen::MatrixXcd zk;
  red.compute(s_at(5.0), z);
  klu.compute(s_at(5.0), zk);
  EXPECT_LT(std::abs(z(0, 0) - zk(0, 0)), 1e-12 * std::abs(zk(0, 0)));
}

}  // namespace
}  // namespace hydronet
