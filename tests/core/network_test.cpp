// The assembled Network (core/network/network.cpp): node numbering, the fixed
// CSC pattern, Y(s) = G + sC, sources and the topology checks. Oracles: the
// nodal admittance matrix of a valve ladder written out by hand, the identity
// assemble(s) = G + sC of a lumped network, and the port impedance of the
// ladder from series/parallel rules, solved densely (no KLU).
#include <gtest/gtest.h>

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/network.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::build_text;

constexpr double kR1 = 2e9, kR2 = 5e8, kVolume = 1e-3, kBeta = 1.1e9;  // build_text's fluid: beta = 1.1e9

// tank -R2- b -R1- a, with a volume (C = V/beta) at a.
const char* kLadder = R"({"components": [
  {"name": "v1", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 2e9}},
  {"name": "v2", "type": "Valve", "ports": {"a": "b", "b": "tank"}, "params": {"loss_coefficient": 5e8}},
  {"name": "vol", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-3}}]})";

Eigen::MatrixXcd dense(const Network& net, const std::vector<cplx>& values) {
  const SparsePattern& p = net.pattern();
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(p.n, p.n);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) y(p.row_idx[k], c) += values[k];
  return y;
}

// Dense LU with full pivoting and no rank threshold: admittances ~1e-11 sit
// next to loss coefficients ~1e9, which Eigen's default threshold calls zero.
Eigen::VectorXcd solve_dense(const Eigen::MatrixXcd& y, const Eigen::VectorXcd& b) {
  Eigen::FullPivLU<Eigen::MatrixXcd> lu(y);
  lu.setThreshold(0.0);
  return lu.solve(b);
}

Eigen::MatrixXcd assembled(const Network& net, cplx s) {
  std::vector<cplx> values(static_cast<std::size_t>(net.pattern().nnz()), cplx(7.0, 7.0));  // must be zeroed
  net.assemble(s, values.data());
  return dense(net, values);
}

TEST(Network, NodesNumberedInOrderOfFirstUseTankIsGround) {
  const Network net = build_text(kLadder);
  EXPECT_EQ(net.node_names(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(net.node_index("a"), 0);
  EXPECT_EQ(net.node_index("b"), 1);
  EXPECT_EQ(net.node_index(kTankNode), kGround);
  EXPECT_EQ(net.node_index("nowhere"), -2);
  ASSERT_GE(net.size(), 2);
  EXPECT_TRUE(net.unknowns()[0].is_node);
  EXPECT_EQ(net.unknowns()[0].domain, Domain::Hydraulic);
  ASSERT_EQ(net.components().size(), 3u);
  // component_ports: the nodes of each component's ports, tank as kGround.
  EXPECT_EQ(net.component_ports(1), (std::vector<int>{1, kGround}));
  EXPECT_EQ(net.component_ports(2), (std::vector<int>{0}));
}

TEST(Network, FindComponentByName) {
  const Network net = build_text(kLadder);
  ASSERT_NE(net.find_component("v2"), nullptr);
  EXPECT_EQ(net.find_component("v2")->name(), "v2");
  EXPECT_EQ(net.find_component("v3"), nullptr);
}

TEST(Network, PatternIsValidCompressedSparseColumn) {
  const Network net = build_text(kLadder);
  const SparsePattern& p = net.pattern();
  ASSERT_EQ(p.col_ptr.size(), static_cast<std::size_t>(p.n) + 1);
  EXPECT_EQ(p.col_ptr.front(), 0);
  EXPECT_EQ(p.col_ptr.back(), p.nnz());
  for (int c = 0; c < p.n; ++c) {
    ASSERT_LE(p.col_ptr[c], p.col_ptr[c + 1]);
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      EXPECT_GE(p.row_idx[k], 0);
      EXPECT_LT(p.row_idx[k], p.n);
      if (k > p.col_ptr[c]) {
        EXPECT_LT(p.row_idx[k - 1], p.row_idx[k]) << "column " << c;  // sorted, unique
      }
    }
  }
}

TEST(Network, NodalAdmittanceOfTheLadderByHand) {
  const Network net = build_text(kLadder);
  const cplx s = test::s_at(3.0);
  const Eigen::MatrixXcd y = assembled(net, s);
  // Unit flow into a, nothing into b; every other unknown (branch flows, if a
  // valve keeps one) is eliminated by the dense solve.
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(net.size());
  b[0] = 1.0;
  const Eigen::VectorXcd x = solve_dense(y, b);
  // p_a = Z q with Z = 1 / (sC + 1/(R1 + R2)); p_b = p_a R2/(R1 + R2).
  const cplx c_vol = kVolume / kBeta;
  const cplx z = 1.0 / (s * c_vol + 1.0 / (kR1 + kR2));
  EXPECT_LT(test::rel_err(x[0], z), 1e-12);
  EXPECT_LT(test::rel_err(x[1], z * kR2 / (kR1 + kR2)), 1e-12);
}

TEST(Network, AssembleEqualsGPlusSCForALumpedNetwork) {
  const Network net = build_text(kLadder);
  const int nnz = net.pattern().nnz();
  std::vector<double> g(nnz, 3.0), c(nnz, 3.0);  // must be zeroed
  std::string culprit = "untouched";
  ASSERT_TRUE(net.assemble_gc(g.data(), c.data(), &culprit));
  EXPECT_EQ(culprit, "untouched");
  for (double f : {0.1, 10.0, 1000.0}) {
    const cplx s = test::s_at(f);
    std::vector<cplx> gc(nnz);
    for (int k = 0; k < nnz; ++k) gc[k] = g[k] + s * c[k];
    const Eigen::MatrixXcd y = assembled(net, s), y_gc = dense(net, gc);
    EXPECT_LT((y - y_gc).norm(), 1e-12 * y.norm()) << f;
  }
}

// Oracle: the definition. assemble() sums the lumped G + sC once at build and
// stamps the rest per frequency; the sum of every component's own stamp(s)
// is the same matrix (to the rounding of a different order of the sum).
TEST(Network, AssembleIsTheSumOfEveryComponentsStamp) {
  const std::string text = R"({"components": [
    {"name": "v1", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 2e9}},
    {"name": "pd", "type": "Pipe", "ports": {"a": "b", "b": "c"}, "params": {"length": 3, "diameter": 0.012}},
    {"name": "l1", "type": "Inertance", "ports": {"a": "c", "b": "d"}, "params": {"inertance": 1e7}},
    {"name": "pl", "type": "Pipe", "ports": {"a": "d", "b": "tank"},
     "params": {"length": 1, "diameter": 0.01, "model": "lumped", "segments": 4}},
    {"name": "vol", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-3}}]})";
  for (const bool condensed : {false, true}) {
    BuildOptions options;
    options.condense_lumped_lines = condensed;  // the lumped pipe's sections, or their two-port
    const Network net = build_text(text, {}, options);
    for (double f : {0.1, 10.0, 1000.0}) {
      const cplx s = test::s_at(f);
      std::vector<cplx> sum(static_cast<std::size_t>(net.pattern().nnz()), cplx(0.0));
      for (const auto& c : net.components()) {
        std::vector<cplx> one(sum.size(), cplx(0.0));
        Stamp st = net.complex_stamp(one.data());
        c->stamp(s, st);
        for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += one[k];
      }
      const Eigen::MatrixXcd y = assembled(net, s), y_sum = dense(net, sum);
      EXPECT_LT((y - y_sum).norm(), 1e-15 * y.norm()) << f << (condensed ? " condensed" : "");
    }
  }
}

TEST(Network, SourcesAssembleIntoTheRightHandSide) {
  const Network passive = build_text(kLadder);
  EXPECT_FALSE(passive.has_sources());
  std::vector<cplx> rhs0(passive.size(), cplx(5.0));
  passive.assemble_sources(rhs0.data());
  for (const cplx& v : rhs0) EXPECT_EQ(v, cplx(0.0));

  // 1e-4 m^3/s into b through a source drawn from tank: with Z_b of the ladder
  // seen from b (R2 parallel to R1 + 1/(sC)), p_b = Z_b q.
  const Network driven = build_text(R"({"components": [
    {"name": "v1", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 2e9}},
    {"name": "v2", "type": "Valve", "ports": {"a": "b", "b": "tank"}, "params": {"loss_coefficient": 5e8}},
    {"name": "vol", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-3}},
    {"name": "src", "type": "FlowSource", "ports": {"a": "tank", "b": "b"}, "params": {"flow": 1e-4}}]})");
  EXPECT_TRUE(driven.has_sources());
  const cplx s = test::s_at(2.0);
  Eigen::VectorXcd rhs(driven.size());
  driven.assemble_sources(rhs.data());
  const Eigen::VectorXcd x = solve_dense(assembled(driven, s), rhs);
  const cplx branch = kR1 + 1.0 / (s * (kVolume / kBeta));
  const cplx zb = 1.0 / (1.0 / kR2 + 1.0 / branch);
  EXPECT_LT(test::rel_err(x[driven.node_index("b")], zb * 1e-4), 1e-12);
}

TEST(Network, FloatingNodesAreNamed) {
  try {
    (void)build_text(R"({"components": [
      {"name": "v", "type": "Valve", "ports": {"a": "p", "b": "q"}, "params": {"loss_coefficient": 1e9}},
      {"name": "w", "type": "Valve", "ports": {"a": "r", "b": "tank"}, "params": {"loss_coefficient": 1e9}}]})");
    FAIL() << "a floating pair of nodes was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no path to 'tank'"), std::string::npos) << what;
    EXPECT_NE(what.find("p"), std::string::npos) << what;
    EXPECT_NE(what.find("q"), std::string::npos) << what;
    EXPECT_EQ(what.find("r have"), std::string::npos) << what;  // r reaches tank
    EXPECT_EQ(e.diagnostics().size(), 1u) << what;              // one floating sub-network, one error
  }
}

}  // namespace
}  // namespace hydronet
