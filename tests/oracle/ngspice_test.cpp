// Oracle: the electrical analogue solved by ngspice.
//
// A lumped hydraulic network is a linear RLC circuit under the analogy
//   pressure p [Pa] = voltage, flow q [m^3 s^-1] = current,
//   Valve R = resistor, Inertance L = inductor, Volume V/beta = capacitor to
//   ground, tank = ground (node 0),
// so the node voltages of the circuit driven by a 1 A AC current source at the
// port are the column Z(:, port) of hydronet's port impedance matrix. Each test
// writes a hydronet netlist and a SPICE deck from the same generated element
// list into a temp directory, runs `ngspice -b`, reads the probed node voltages
// (wrdata, 15 digits) and compares them with PortImpedance.
//
// ngspice is a required tool (tools/setup.sh installs it): without it these
// tests fail, they do not skip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

// Relative agreement required between hydronet and ngspice (issue requirement).
constexpr double kSpiceTolerance = 1e-6;

// A bulk modulus that is a power of two, so V = C * beta and V / beta are exact
// and the Volume's compliance equals the SPICE capacitance bit for bit.
constexpr double kBeta = 1073741824.0;  // 2^30 Pa

// The fluid written into every netlist of this file.
constexpr double kDensity = 870.0;              // kg m^-3
constexpr double kKinematicViscosity = 3.2e-5;  // m^2 s^-1

// Deterministic random numbers: mt19937 output mapped by hand, so the networks
// do not depend on the standard library's distribution algorithms.
class Rng {
 public:
  explicit Rng(std::uint32_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_()) / 4294967296.0; }  // [0, 1)
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(gen_() % static_cast<std::uint32_t>(hi - lo + 1));
  }

 private:
  std::mt19937 gen_;
};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One-line netlist and deck builder: every element is written to both.
class AnalogueWriter {
 public:
  void valve(const std::string& a, const std::string& b, double r) {
    add_component("Valve", {{"a", a}, {"b", b}}, {{"loss_coefficient", r}});
    spice("R", a, b, r);
  }
  void inertance(const std::string& a, const std::string& b, double l) {
    add_component("Inertance", {{"a", a}, {"b", b}}, {{"inertance", l}});
    spice("L", a, b, l);
  }
  void volume(const std::string& a, double c) {
    add_component("Volume", {{"a", a}}, {{"volume", c * kBeta}, {"bulk_modulus", kBeta}});
    spice("C", a, kTankNode, c);
  }
  // A lumped Pipe and, on the SPICE side, its ladder of Pi sections:
  // C/2N | R/N + L/N | C/2N per segment, with R = 128 mu l/(pi d^4),
  // L = rho l/A, C = A l/beta.
  void lumped_pipe(const std::string& a, const std::string& b, double length, double diameter, int segments) {
    const std::string name = "pipe" + std::to_string(++pipes_);
    json c;
    c["name"] = name;
    c["type"] = "Pipe";
    c["ports"] = {{"a", a}, {"b", b}};
    c["params"] = {{"length", length},     {"diameter", diameter}, {"model", "lumped"},
                   {"friction", "linear"}, {"segments", segments}, {"bulk_modulus", kBeta}};
    components_.push_back(c);
    ++elements_;
    const double area = M_PI * diameter * diameter / 4.0;
    const double r = 128.0 * kDensity * kKinematicViscosity * length / (M_PI * std::pow(diameter, 4));
    const double l = kDensity * length / area;
    const double cap = area * length / kBeta;
    std::string left = a;
    for (int k = 1; k <= segments; ++k) {
      const std::string mid = name + "_m" + std::to_string(k);
      const std::string right = k == segments ? b : name + "_n" + std::to_string(k);
      spice_only("C", left, kTankNode, cap / (2.0 * segments));
      spice_only("R", left, mid, r / segments);
      spice_only("L", mid, right, l / segments);
      spice_only("C", right, kTankNode, cap / (2.0 * segments));
      left = right;
    }
  }

  int elements() const { return elements_; }
  std::string netlist_text(const std::string& description) const {
    json doc;
    doc["description"] = description;
    doc["fluid"] = {
        {"density", kDensity}, {"kinematic_viscosity", kKinematicViscosity}, {"bulk_modulus", kBeta}};
    doc["components"] = components_;
    return doc.dump(1);
  }
  // The deck: elements, a 1 A AC source into `port`, and a control block that
  // sweeps and writes the probed node voltages to `data_file`.
  std::string deck(const std::string& title, const std::string& port, const std::vector<std::string>& probes,
                   const std::string& ac_command, const std::string& data_file) const {
    std::ostringstream d;
    d << title << "\n" << spice_.str();
    d << "I1 0 " << port << " DC 0 AC 1\n";
    // noopac: linear circuit, no operating point (many nodes float at DC).
    d << ".options pivrel=1e-8 noopac\n";
    d << ".control\nset numdgt=15\n" << ac_command << "\nwrdata " << data_file;
    for (const auto& p : probes) d << " v(" << p << ")";
    d << "\nquit\n.endc\n.end\n";
    return d.str();
  }

 private:
  void add_component(const std::string& type, json ports, json params) {
    json c;
    // "valve7" here is R7 in the deck.
    std::string lower = type;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    c["name"] = lower + std::to_string(++count_);
    c["type"] = type;
    c["ports"] = std::move(ports);
    c["params"] = std::move(params);
    components_.push_back(std::move(c));
    ++elements_;
  }
  static std::string spice_node(const std::string& n) { return n == kTankNode ? "0" : n; }
  void spice(const std::string& kind, const std::string& a, const std::string& b, double v) {
    // Same number as the hydronet component (add_component was just called).
    spice_ << kind << count_ << " " << spice_node(a) << " " << spice_node(b) << " " << num(v) << "\n";
  }
  void spice_only(const std::string& kind, const std::string& a, const std::string& b, double v) {
    spice_ << kind << "x" << ++extra_ << " " << spice_node(a) << " " << spice_node(b) << " " << num(v)
           << "\n";
  }

  json components_ = json::array();
  std::ostringstream spice_;
  int count_ = 0, extra_ = 0, pipes_ = 0, elements_ = 0;
};

struct SpiceResult {
  std::string netlist_text;  // the hydronet netlist as written next to the deck
  std::vector<double> freq_hz;
  std::vector<std::vector<cplx>> v;  // v[probe][frequency]
};

bool ngspice_on_path() { return std::system("command -v ngspice >/dev/null 2>&1") == 0; }

// Writes netlist and deck to a temp directory, runs ngspice, parses wrdata's
// columns (frequency, re, im per probe). Failures are reported as gtest
// failures with the ngspice log.
SpiceResult run_ngspice(const AnalogueWriter& w, const std::string& base, const std::string& port,
                        const std::vector<std::string>& probes, const std::string& ac_command) {
  SpiceResult res;
  const std::string netlist_path =
      test::write_temp("spice/" + base + ".json", w.netlist_text("ngspice oracle " + base));
  res.netlist_text = test::slurp(netlist_path);
  const std::filesystem::path dir = std::filesystem::path(netlist_path).parent_path();
  const std::string data_path = (dir / (base + ".data")).string();
  const std::string log_path = (dir / (base + ".log")).string();
  std::filesystem::remove(data_path);
  const std::string deck_path = test::write_temp(
      "spice/" + base + ".cir", w.deck("* hydronet oracle " + base, port, probes, ac_command, data_path));
  const std::string cmd = "ngspice -b '" + deck_path + "' >'" + log_path + "' 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << "ngspice failed: " << cmd << "\n" << test::slurp(log_path);
  std::ifstream in(data_path);
  if (!in) {
    ADD_FAILURE() << "ngspice wrote no data file " << data_path << "\n" << test::slurp(log_path);
    return res;
  }
  res.v.assign(probes.size(), {});
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> cols;
    double x;
    while (ls >> x) cols.push_back(x);
    if (cols.empty()) continue;
    if (cols.size() != 3 * probes.size()) {
      ADD_FAILURE() << "unexpected wrdata line (" << cols.size() << " columns, expected " << 3 * probes.size()
                    << "): " << line;
      res.freq_hz.clear();
      return res;
    }
    res.freq_hz.push_back(cols[0]);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      EXPECT_EQ(cols[3 * k], cols[0]) << "frequency columns differ in: " << line;
      res.v[k].emplace_back(cols[3 * k + 1], cols[3 * k + 2]);
    }
  }
  return res;
}

// max over frequencies and probes of |V_spice - Z(probe, port)| / |Z(probe, port)|,
// with ports = probes (probes[0] is the port).
double compare_with_hydronet(const std::vector<std::string>& probes, const SpiceResult& spice) {
  Network net = test::build_text(spice.netlist_text);
  PortImpedance pz(net, probes);
  Eigen::MatrixXcd z;
  double worst = 0.0;
  for (std::size_t i = 0; i < spice.freq_hz.size(); ++i) {
    const double f_hz = spice.freq_hz[i];
    pz.compute(cplx(0.0, 2.0 * M_PI * f_hz), z);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const cplx ours = z(static_cast<Eigen::Index>(k), 0);
      const cplx theirs = spice.v[k][i];
      const double err = test::rel_err(theirs, ours);
      worst = std::max(worst, err);
      EXPECT_LE(err, kSpiceTolerance) << "V(" << probes[k] << ") at f = " << f_hz << " Hz: ngspice " << theirs
                                      << ", hydronet Z(" << probes[k] << ", " << probes[0] << ") = " << ours;
    }
  }
  return worst;
}

#define REQUIRE_NGSPICE()                                                                     \
  do {                                                                                        \
    if (!ngspice_on_path())                                                                   \
      FAIL() << "ngspice is not on PATH: this oracle test needs it (Debian package ngspice; " \
                "tools/setup.sh installs it)";                                                \
  } while (0)

std::string node(int i) { return "n" + std::to_string(i); }

// Oracle: ngspice AC analysis of the electrical analogue. A random connected
// network (spanning tree + extra loops, series R-L branches, leaks and volumes,
// two lumped pipes as RLC ladders) of >= 50 elements, hydraulic-size values.
TEST(SpiceOracle, RandomLumpedNetworkMatchesNgspice) {
  REQUIRE_NGSPICE();
  Rng rng(20240607u);
  AnalogueWriter w;
  const int n_nodes = 22;
  int series = 0;
  auto branch = [&](const std::string& a, const std::string& b, int kind) {
    if (kind == 0) {
      w.valve(a, b, rng.log_uniform(1e8, 1e10));
    } else if (kind == 1) {
      w.inertance(a, b, rng.log_uniform(1e6, 1e8));
    } else {  // R and L in series through a node of their own
      const std::string mid = "s" + std::to_string(++series);
      w.valve(a, mid, rng.log_uniform(1e8, 1e10));
      w.inertance(mid, b, rng.log_uniform(1e6, 1e8));
    }
  };
  std::set<std::pair<int, int>> edges;
  for (int k = 2; k <= n_nodes; ++k) {  // spanning tree: k hangs from an earlier node
    const int parent = rng.integer(1, k - 1);
    edges.insert({parent, k});
    branch(node(parent), node(k), rng.integer(0, 2));
  }
  for (int added = 0; added < 12;) {  // extra loops
    int a = rng.integer(1, n_nodes), b = rng.integer(1, n_nodes);
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    if (!edges.insert({a, b}).second) continue;
    branch(node(a), node(b), rng.integer(0, 2));
    ++added;
  }
  for (int k = 1; k <= n_nodes; ++k)
    if (k == 1 || rng.uniform() < 0.6) w.volume(node(k), rng.log_uniform(1e-13, 1e-10));
  for (int i = 0; i < 3; ++i) w.valve(node(rng.integer(2, n_nodes)), kTankNode, rng.log_uniform(1e8, 1e10));
  w.lumped_pipe(node(3), node(17), 4.0, 0.02, 3);
  w.lumped_pipe(node(9), node(21), rng.uniform() * 3.0 + 1.0, 0.012, 3);
  ASSERT_GE(w.elements(), 50);

  const std::vector<std::string> probes = {"n1", "n3", "n7", "n12", "n17", "n21", "s2"};
  const SpiceResult spice = run_ngspice(w, "random_network", "n1", probes, "ac dec 3 0.1 200");
  ASSERT_GE(spice.freq_hz.size(), 5u);
  EXPECT_NEAR(spice.freq_hz.front(), 0.1, 1e-12);
  EXPECT_NEAR(spice.freq_hz.back(), 200.0, 1e-9);
  const double worst = compare_with_hydronet(probes, spice);
  std::cout << "[ngspice oracle] " << w.elements() << " elements, " << spice.freq_hz.size()
            << " frequencies 0.1..200 Hz, " << probes.size() << " probes: max relative difference " << worst
            << "\n";
}

// Oracle: ngspice on the RLC ladder of a lumped Pipe (3 Pi sections, linear
// friction) between a port and a termination (valve to tank and a volume).
TEST(SpiceOracle, LumpedPipeMatchesRlcLadder) {
  REQUIRE_NGSPICE();
  AnalogueWriter w;
  w.lumped_pipe("a", "b", 5.0, 0.016, 3);
  w.valve("b", kTankNode, 2.0e9);
  w.volume("b", 4.0e-12);
  w.inertance("a", "c", 3.0e6);
  w.volume("c", 1.0e-12);
  const std::vector<std::string> probes = {"a", "b", "c"};
  const SpiceResult spice = run_ngspice(w, "lumped_pipe", "a", probes, "ac dec 5 0.1 200");
  ASSERT_GE(spice.freq_hz.size(), 5u);
  const double worst = compare_with_hydronet(probes, spice);
  std::cout << "[ngspice oracle] lumped pipe, " << spice.freq_hz.size()
            << " frequencies: max relative difference " << worst << "\n";
}

}  // namespace
}  // namespace hydronet
