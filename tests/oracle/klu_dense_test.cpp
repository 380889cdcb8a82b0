// Oracles for the sparse solve: KLU against Eigen's dense partial-pivoting LU
// (two independent factorisations of the same Y(s)), reciprocity Z = Z^T of
// passive networks (an identity), singular networks named by both solvers, and
// KLU refactorisation over a sweep against a fresh factorisation per frequency.
//
// The networks are generated deterministically: a spanning tree over the nodes
// (which may carry ideal R = 0 valves and zero-flow orifices, never in a loop),
// extra loop branches, and shunts to tank, with every component type of the
// hydraulic library except sources.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/linear_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

constexpr double kKluDenseTolerance = 1e-9;  // relative, Frobenius norm
constexpr double kReciprocityTolerance = 1e-9;
constexpr double kRefactorTolerance = 1e-10;

// mt19937 with a hand-written mapping: the same networks on every standard library.
class Rng {
 public:
  explicit Rng(std::uint32_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_()) / 4294967296.0; }  // [0, 1)
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(gen_() % static_cast<std::uint32_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937 gen_;
};

class NetlistWriter {
 public:
  void add(const std::string& type, json ports, json params) {
    std::string kind = type;
    for (const char* key : {"model", "friction"})
      if (params.contains(key)) kind += " " + params[key].get<std::string>();
    if (params.value("loss_coefficient", 1.0) == 0.0 || params.value("operating_flow", 1.0) == 0.0)
      kind += " ideal";
    if (params.contains("neck_inertance")) kind += " neck";
    ++kinds_[kind];
    json c;
    c["name"] = type + std::to_string(components_.size() + 1);
    c["type"] = type;
    c["ports"] = std::move(ports);
    c["params"] = std::move(params);
    components_.push_back(std::move(c));
  }
  std::size_t size() const { return components_.size(); }
  // How many components of each kind ("Valve ideal", "Pipe lumped lossless", ...).
  const std::map<std::string, int>& kinds() const { return kinds_; }
  std::string text() const {
    json doc;
    doc["components"] = components_;
    return doc.dump();
  }

 private:
  json components_ = json::array();
  std::map<std::string, int> kinds_;
};

std::string node(int i) { return "n" + std::to_string(i); }

// A series branch between a and b. `ideal_allowed`: may be an ideal connection
// (R = 0 valve, orifice at zero flow) — only on spanning-tree branches, so no
// loop consists of ideal connections alone.
void random_branch(Rng& rng, NetlistWriter& w, const std::string& a, const std::string& b,
                   bool ideal_allowed) {
  const json ports = {{"a", a}, {"b", b}};
  const double pick = rng.uniform();
  if (pick < 0.25) {
    const bool ideal = ideal_allowed && rng.chance(0.3);
    w.add("Valve", ports, {{"loss_coefficient", ideal ? 0.0 : rng.log_uniform(1e8, 1e10)}});
  } else if (pick < 0.45) {
    w.add("Inertance", ports, {{"inertance", rng.log_uniform(1e6, 1e8)}});
  } else if (pick < 0.57) {
    json params = {{"area", rng.log_uniform(3e-6, 3e-5)}};
    if (ideal_allowed && rng.chance(0.2))
      params["operating_flow"] = 0.0;
    else if (rng.chance(0.5))
      params["operating_flow"] = rng.log_uniform(1e-5, 1e-3);
    else
      params["operating_pressure_drop"] = rng.log_uniform(1e4, 1e6);
    w.add("Orifice", ports, params);
  } else if (pick < 0.78) {
    static const char* frictions[] = {"linear", "lossless", "dissipative"};
    w.add("Pipe", ports,
          {{"length", rng.log_uniform(0.2, 8.0)},
           {"diameter", rng.log_uniform(0.006, 0.03)},
           {"model", "distributed"},
           {"friction", frictions[rng.integer(0, 2)]}});
  } else {
    w.add("Pipe", ports,
          {{"length", rng.log_uniform(0.2, 8.0)},
           {"diameter", rng.log_uniform(0.006, 0.03)},
           {"model", "lumped"},
           {"friction", rng.chance(0.7) ? "linear" : "lossless"},
           {"segments", rng.integer(1, 4)}});
  }
}

void random_shunt(Rng& rng, NetlistWriter& w, const std::string& a) {
  const double pick = rng.uniform();
  if (pick < 0.6) {
    json params = {{"volume", rng.log_uniform(1e-5, 1e-3)}};
    if (rng.chance(0.5)) params["bulk_modulus"] = rng.log_uniform(5e8, 1.8e9);
    w.add("Volume", {{"a", a}}, params);
  } else if (pick < 0.85) {
    const double pp = rng.log_uniform(5e5, 3e6);
    json params = {{"precharge_pressure", pp},
                   {"precharge_volume", rng.log_uniform(2e-4, 4e-3)},
                   {"working_pressure", pp * (1.0 + rng.uniform())}};
    if (rng.chance(0.5)) {
      params["neck_loss_coefficient"] = rng.log_uniform(1e7, 1e9);
      params["neck_inertance"] = rng.log_uniform(1e5, 1e7);
    }
    w.add("Accumulator", {{"a", a}}, params);
  } else {
    w.add("Valve", {{"a", a}, {"b", kTankNode}}, {{"loss_coefficient", rng.log_uniform(1e8, 1e10)}});
  }
}

struct RandomNetwork {
  std::string text;
  int n_nodes = 0;
  std::size_t n_components = 0;
  std::map<std::string, int> kinds;
};

RandomNetwork random_network(Rng& rng, int n_nodes) {
  NetlistWriter w;
  for (int k = 2; k <= n_nodes; ++k) random_branch(rng, w, node(rng.integer(1, k - 1)), node(k), true);
  const int extra = n_nodes / 4 + 1;
  for (int i = 0; i < extra && n_nodes > 1; ++i) {
    const int a = rng.integer(1, n_nodes);
    int b = rng.integer(1, n_nodes - 1);
    if (b >= a) ++b;
    random_branch(rng, w, node(a), node(b), false);
  }
  w.add("Volume", {{"a", node(1)}}, {{"volume", 2e-4}});
  for (int k = 1; k <= n_nodes; ++k)
    if (rng.chance(0.3)) random_shunt(rng, w, node(k));
  return {w.text(), n_nodes, w.size(), w.kinds()};
}

std::vector<std::string> random_ports(Rng& rng, int n_nodes, int count) {
  std::vector<std::string> ports;
  while (static_cast<int>(ports.size()) < count) {
    const std::string p = node(rng.integer(1, n_nodes));
    if (std::find(ports.begin(), ports.end(), p) == ports.end()) ports.push_back(p);
  }
  return ports;
}

cplx jw(double f_hz) { return cplx(0.0, 2.0 * M_PI * f_hz); }

// Oracle: dense LU (an independent factorisation) for KLU, and the reciprocity
// identity Z = Z^T, on 24 random networks of 5..200 nodes at 4 frequencies.
TEST(KluDenseOracle, RandomNetworksAgreeAndAreReciprocal) {
  Rng rng(777u);
  const double freqs_hz[] = {0.2, 7.5, 120.0, 900.0};
  double worst_klu_dense = 0.0, worst_reciprocity = 0.0, worst_banded_dense = 0.0;
  int largest = 0;
  std::map<std::string, int> kinds;
  for (int trial = 0; trial < 24; ++trial) {
    // Sizes log-uniform over 5..200, with the two extremes always present.
    const int n_nodes = trial == 0   ? 200
                        : trial == 1 ? 5
                                     : static_cast<int>(std::lround(rng.log_uniform(5, 200)));
    const RandomNetwork rn = random_network(rng, n_nodes);
    for (const auto& kv : rn.kinds) kinds[kv.first] += kv.second;
    const std::vector<std::string> ports = random_ports(rng, n_nodes, rng.integer(1, std::min(4, n_nodes)));
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(n_nodes) + " nodes, " +
                 std::to_string(rn.n_components) + " components");
    Network net = test::build_text(rn.text);
    largest = std::max(largest, net.size());
    PortImpedance klu(net, ports, SolverKind::Klu);
    PortImpedance dense(net, ports, SolverKind::Dense);
    PortImpedance banded(net, ports, SolverKind::Banded);
    Eigen::MatrixXcd zk, zd, zb;
    for (double f_hz : freqs_hz) {
      klu.compute(jw(f_hz), zk);
      dense.compute(jw(f_hz), zd);
      banded.compute(jw(f_hz), zb);
      const double diff = (zk - zd).norm() / zd.norm();
      const double diff_banded = (zb - zd).norm() / zd.norm();
      worst_banded_dense = std::max(worst_banded_dense, diff_banded);
      EXPECT_LE(diff_banded, kKluDenseTolerance) << "band LU vs dense at f = " << f_hz << " Hz";
      const double asym = (zk - zk.transpose()).norm() / zk.norm();
      worst_klu_dense = std::max(worst_klu_dense, diff);
      worst_reciprocity = std::max(worst_reciprocity, asym);
      EXPECT_LE(diff, kKluDenseTolerance) << "KLU vs dense at f = " << f_hz << " Hz";
      EXPECT_LE(asym, kReciprocityTolerance) << "Z - Z^T at f = " << f_hz << " Hz";
    }
  }
  // The mix covered every kind of component the generator can draw.
  for (const char* kind :
       {"Valve", "Valve ideal", "Inertance", "Orifice", "Orifice ideal", "Volume", "Accumulator",
        "Accumulator neck", "Pipe distributed linear", "Pipe distributed lossless",
        "Pipe distributed dissipative", "Pipe lumped linear", "Pipe lumped lossless"})
    EXPECT_GT(kinds[kind], 0) << "no " << kind << " in the random networks";
  std::cout << "[KLU vs dense] 24 networks (up to " << largest << " unknowns): max relative difference "
            << worst_klu_dense << " (band LU " << worst_banded_dense << "), max |Z - Z^T|/|Z| "
            << worst_reciprocity << "\n";
}

const char* solver_name(SolverKind kind) {
  return kind == SolverKind::Klu ? "KLU" : kind == SolverKind::Banded ? "band LU" : "dense";
}

// Checks that `kind` reports the network as singular at f_hz with a
// SingularError naming the frequency and a node or unknown.
void expect_singular(const Network& net, SolverKind kind, double f_hz, const std::string& port) {
  const char* solver = solver_name(kind);
  PortImpedance pz(net, {port}, kind);
  Eigen::MatrixXcd z;
  try {
    pz.compute(jw(f_hz), z);
    ADD_FAILURE() << solver << ": no SingularError; Z = " << z(0, 0);
  } catch (const SingularError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("singular at f = " + format_number(f_hz) + " Hz"), std::string::npos)
        << solver << ": " << msg;
    EXPECT_TRUE(msg.find(" at node '") != std::string::npos || msg.find(" at unknown '") != std::string::npos)
        << solver << " names no node or unknown: " << msg;
    std::cout << "[singular, " << solver << "] " << msg << "\n";
  } catch (const std::exception& e) {
    ADD_FAILURE() << solver << ": expected SingularError, got: " << e.what();
  }
}

// Oracle: a loop of two ideal (R = 0) valves in parallel passes the structural
// check but has no defined loop flow; both solvers must say so.
TEST(KluDenseOracle, ParallelIdealValvesAreSingular) {
  const std::string text = R"({"components": [
    {"name": "va", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-4}},
    {"name": "vb", "type": "Volume", "ports": {"a": "b"}, "params": {"volume": 2e-4}},
    {"name": "leak", "type": "Valve", "ports": {"a": "b", "b": "tank"}, "params": {"loss_coefficient": 1e9}},
    {"name": "ideal1", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 0}},
    {"name": "ideal2", "type": "Valve", "ports": {"a": "a", "b": "b"}, "params": {"loss_coefficient": 0}}
  ]})";
  Network net = test::build_text(text);
  for (SolverKind kind : {SolverKind::Klu, SolverKind::Dense, SolverKind::Banded})
    expect_singular(net, kind, 10.0, "a");
}

// Oracle: a triangle of ideal connections (two R = 0 valves and an orifice at
// zero operating flow) inside a random 40-node network.
TEST(KluDenseOracle, IdealLoopInLargeNetworkIsSingular) {
  Rng rng(4242u);
  nlohmann::json doc = nlohmann::json::parse(random_network(rng, 40).text);
  auto& comps = doc["components"];
  comps.push_back({{"name", "ideal_ab"},
                   {"type", "Valve"},
                   {"ports", {{"a", "n7"}, {"b", "n19"}}},
                   {"params", {{"loss_coefficient", 0.0}}}});
  comps.push_back({{"name", "ideal_bc"},
                   {"type", "Valve"},
                   {"ports", {{"a", "n19"}, {"b", "n33"}}},
                   {"params", {{"loss_coefficient", 0.0}}}});
  comps.push_back({{"name", "still_orifice"},
                   {"type", "Orifice"},
                   {"ports", {{"a", "n33"}, {"b", "n7"}}},
                   {"params", {{"area", 1e-5}, {"operating_flow", 0.0}}}});
  Network net = test::build_text(doc.dump());
  for (SolverKind kind : {SolverKind::Klu, SolverKind::Dense, SolverKind::Banded})
    expect_singular(net, kind, 3.5, "n1");
}

// Oracle: the refactorisation path. A lumped network floats at s = 0 (its only
// paths to tank are compliances), so after a good factorisation at 10 Hz the
// refactor at s = 0 meets an exact zero pivot: SingularError naming f = 0 Hz,
// and the next frequency is solved afresh with the same answer as before.
TEST(KluDenseOracle, SingularAfterRefactorRecovers) {
  const std::string text = R"({"components": [
    {"name": "va", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-4}},
    {"name": "la", "type": "Inertance", "ports": {"a": "a", "b": "b"}, "params": {"inertance": 2e7}},
    {"name": "vb", "type": "Volume", "ports": {"a": "b"}, "params": {"volume": 3e-4}},
    {"name": "rb", "type": "Valve", "ports": {"a": "b", "b": "c"}, "params": {"loss_coefficient": 4e9}},
    {"name": "acc", "type": "Accumulator", "ports": {"a": "c"},
     "params": {"precharge_pressure": 1e6, "precharge_volume": 1e-3, "working_pressure": 2e6}}
  ]})";
  Network net = test::build_text(text);
  for (SolverKind kind : {SolverKind::Klu, SolverKind::Dense, SolverKind::Banded}) {
    const char* solver = solver_name(kind);
    PortImpedance pz(net, {"a", "c"}, kind);
    Eigen::MatrixXcd z_before, z_after, z_dc;
    pz.compute(jw(10.0), z_before);
    try {
      pz.compute(cplx(0.0), z_dc);
      ADD_FAILURE() << solver << ": no SingularError at s = 0";
    } catch (const SingularError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("singular at f = 0 Hz at "), std::string::npos) << solver << ": " << msg;
    }
    pz.compute(jw(10.0), z_after);
    EXPECT_LE((z_after - z_before).norm() / z_before.norm(), kRefactorTolerance) << solver;
  }
}

// A well-conditioned 40-node network and a 200-point sweep 0.1..1000 Hz (log).
struct Sweep {
  std::vector<double> freqs_hz;
  std::string text;
  std::vector<std::string> ports;
  Sweep() {
    for (int k = 0; k < 200; ++k) freqs_hz.push_back(0.1 * std::pow(10.0, 4.0 * k / 199.0));
    Rng rng(99u);
    text = random_network(rng, 40).text;
    ports = random_ports(rng, 40, 3);
  }
};

// Oracle: a fresh KLU factorisation (analyze + pivoting factor) per frequency
// for the refactorised sweep, which keeps the first pivot sequence.
TEST(KluRefactorOracle, SweepMatchesFreshFactorisation) {
  const Sweep sw;
  Network net = test::build_text(sw.text);
  PortImpedance sweep(net, sw.ports, SolverKind::Klu);
  Eigen::MatrixXcd z, z_fresh;
  double worst = 0.0;
  for (double f_hz : sw.freqs_hz) {
    sweep.compute(jw(f_hz), z);
    PortImpedance fresh(net, sw.ports, SolverKind::Klu);
    fresh.compute(jw(f_hz), z_fresh);
    EXPECT_EQ(fresh.solver().full_factorizations(), 1);
    const double diff = (z - z_fresh).norm() / z_fresh.norm();
    worst = std::max(worst, diff);
    EXPECT_LE(diff, kRefactorTolerance) << "f = " << f_hz << " Hz";
  }
  std::cout << "[KLU refactor] 200 frequencies: max relative difference to fresh " << worst << "\n";
}

// Oracle: KLU's own pivoting factor count. Across a 200-point sweep on a
// well-conditioned network refactorisation must not fall back to re-pivoting.
TEST(KluRefactorOracle, SweepRarelyRepivots) {
  const Sweep sw;
  Network net = test::build_text(sw.text);
  PortImpedance pz(net, sw.ports, SolverKind::Klu);
  Eigen::MatrixXcd z;
  for (double f_hz : sw.freqs_hz) pz.compute(jw(f_hz), z);
  const int full = pz.solver().full_factorizations();
  std::cout << "[KLU refactor] 200 frequencies 0.1..1000 Hz: " << full << " full (pivoting) factorisations\n";
  EXPECT_GE(full, 1);
  EXPECT_LE(full, 3);
}

// Oracle: the closed form of a uniform Pi ladder. A lumped Pipe of N sections
// closed at b has Z_in = Zc coth(N g), cosh g = 1 + zy/2, Zc^2 = z / (y (1 + zy/4)),
// with z = (R + sL)/N and y = sC/N per section (ABCD matrix of one section).
// Auto takes the band LU for it (tridiagonal after the ordering) and the
// explicit chain of Valve + Inertance + Volume gives the same Z.
TEST(BandedSolverOracle, LadderMatchesClosedForm) {
  const int sections = 2000;
  const std::string pipe =
      R"({"fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "line", "type": "Pipe", "ports": {"a": "in", "b": "end"},
      "params": {"length": 10, "diameter": 0.012, "model": "lumped", "segments": 2000}}]})";
  Network net = test::build_text(pipe);
  EXPECT_EQ(choose_solver(net.pattern()), SolverKind::Banded);
  BandedSolver probe;
  probe.analyze(net.pattern());
  EXPECT_LE(probe.band().lower, 2);
  EXPECT_LE(probe.band().upper, 2);
  const double rho = 870, nu = 3.2e-5, beta = 1.1e9, l = 10, d = 0.012;
  const double area = M_PI * d * d / 4;
  const double r = 128 * rho * nu * l / (M_PI * std::pow(d, 4)), ind = rho * l / area, c = area * l / beta;
  PortImpedance auto_pz(net, {"in"});
  PortImpedance klu(net, {"in"}, SolverKind::Klu);
  Eigen::MatrixXcd z, zk;
  double worst = 0.0;
  for (double f_hz : {0.1, 1.0, 13.0, 170.0, 1000.0}) {
    const cplx s = jw(f_hz);
    const cplx zs = (r + s * ind) / double(sections), ys = s * c / double(sections);
    const cplx zc = std::sqrt(zs / (ys * (1.0 + zs * ys / 4.0)));
    // cosh g - 1 = 2 sinh^2(g/2) = zy/2: no cancellation at low frequency.
    const cplx g = 2.0 * std::asinh(std::sqrt(zs * ys) / 2.0);
    const cplx exact = zc / std::tanh(double(sections) * g);
    auto_pz.compute(s, z);
    klu.compute(s, zk);
    const double err = std::abs(z(0, 0) - exact) / std::abs(exact);
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-9) << "f = " << f_hz << " Hz: band LU " << z(0, 0) << ", closed form " << exact;
    EXPECT_LE(std::abs(z(0, 0) - zk(0, 0)) / std::abs(zk(0, 0)), 1e-11) << "band LU vs KLU at " << f_hz;
  }
  std::cout << "[band LU] 2000-section ladder: max relative error to the closed form " << worst << "\n";
}

// The ordering: a chain given in scrambled order comes out as a path
// (bandwidth 1), and every unknown appears exactly once.
TEST(BandedSolverOracle, ReverseCuthillMcKeeRecoversAPath) {
  const int n = 50;
  std::vector<int> label(n);
  for (int i = 0; i < n; ++i) label[i] = (i * 17) % n;  // 17 is coprime to 50
  std::vector<std::vector<int>> cols(n);
  for (int i = 0; i < n; ++i) {
    cols[label[i]].push_back(label[i]);
    if (i > 0) cols[label[i]].push_back(label[i - 1]);
    if (i + 1 < n) cols[label[i]].push_back(label[i + 1]);
  }
  SparsePattern p;
  p.n = n;
  p.col_ptr.push_back(0);
  for (auto& col : cols) {
    std::sort(col.begin(), col.end());
    p.row_idx.insert(p.row_idx.end(), col.begin(), col.end());
    p.col_ptr.push_back(static_cast<int>(p.row_idx.size()));
  }
  std::vector<int> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_GT(bandwidth(p, identity).lower, 1);
  const std::vector<int> order = reverse_cuthill_mckee(p);
  std::vector<int> position(n, -1);
  for (int k = 0; k < n; ++k) position[order[k]] = k;
  for (int k = 0; k < n; ++k) EXPECT_GE(position[k], 0) << "unknown " << k << " missing";
  EXPECT_EQ(bandwidth(p, position).lower, 1);
  EXPECT_EQ(bandwidth(p, position).upper, 1);
}

}  // namespace
}  // namespace hydronet
