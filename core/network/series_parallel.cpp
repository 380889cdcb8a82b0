#include <hydronet/network/series_parallel.hpp>

#include <cmath>
#include <numeric>
#include <unordered_map>

namespace hydronet {

namespace {

// 1/z = conj(z)/|z|^2 where |z|^2 is well inside the double range (every
// impedance and admittance of a hydraulic network), else by Smith's method
// (no overflow or underflow of |z|^2). 0 gives NaN, which evaluate() reports
// as not finite.
inline cplx reciprocal(cplx z) {
  const double a = z.real(), b = z.imag(), d = a * a + b * b;
  if (d > 1e-290 && d < 1e290) {
    const double r = 1.0 / d;
    return {a * r, -b * r};
  }
  if (std::fabs(a) >= std::fabs(b)) {
    const double t = b / a, r = 1.0 / (a + b * t);
    return {r, -t * r};
  }
  const double t = a / b, r = 1.0 / (a * t + b);
  return {t * r, -r};
}

// Union-find with path halving, over the graph nodes.
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

std::uint64_t pair_key(int u, int v) {
  if (u > v) std::swap(u, v);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) | static_cast<std::uint32_t>(v);
}

}  // namespace

std::optional<SeriesParallelImpedance> SeriesParallelImpedance::plan(const Network& network, int port,
                                                                     bool pressures) {
  const int n = network.size();
  if (port < 0 || port >= n) return std::nullopt;
  std::vector<TwoTerminalElement> elements;
  for (const auto& c : network.components())
    if (!c->two_terminal_elements(elements)) return std::nullopt;

  // Graph nodes: the network's unknowns, and the reference as node n.
  const int ground = n;
  auto node = [&](int u) { return u == kGround ? ground : u; };
  for (const TwoTerminalElement& e : elements)
    if (e.a < kGround || e.a >= n || e.b < kGround || e.b >= n) return std::nullopt;

  // Ideal connections (a zero impedance) join their nodes into one.
  std::vector<int> parent(static_cast<std::size_t>(n) + 1);
  std::iota(parent.begin(), parent.end(), 0);
  auto is_short = [](const TwoTerminalElement& e) { return e.series && e.constant == 0.0 && e.per_s == 0.0; };
  auto is_open = [](const TwoTerminalElement& e) { return !e.series && e.constant == 0.0 && e.per_s == 0.0; };
  for (const TwoTerminalElement& e : elements)
    if (is_short(e)) parent[find_root(parent, node(e.a))] = find_root(parent, node(e.b));
  const int root_port = find_root(parent, port), root_ground = find_root(parent, ground);
  if (root_port == root_ground) return std::nullopt;

  // The edges: every other element whose terminals differ (a loop carries no flow).
  SeriesParallelImpedance sp;
  std::vector<int> end_u, end_v;
  std::vector<char> admittance;  // the form its slot holds now
  for (const TwoTerminalElement& e : elements) {
    if (is_short(e) || is_open(e)) continue;
    const int u = find_root(parent, node(e.a)), v = find_root(parent, node(e.b));
    if (u == v) continue;
    sp.constant_.push_back(e.constant);
    sp.per_s_.push_back(e.per_s);
    end_u.push_back(u);
    end_v.push_back(v);
    admittance.push_back(e.series ? 0 : 1);
  }
  const int m = static_cast<int>(end_u.size());
  // Every node an element touches must reach the reference through the edges
  // kept: one joined to the rest only by zero admittances (a closed valve
  // without leakage) has no defined pressure, and the sparse solve says so.
  {
    std::vector<int> reach(parent.size());
    std::iota(reach.begin(), reach.end(), 0);
    for (int e = 0; e < m; ++e) reach[find_root(reach, end_u[e])] = find_root(reach, end_v[e]);
    const int grounded = find_root(reach, root_ground);
    for (const TwoTerminalElement& e : elements)
      for (const int t : {e.a, e.b})
        if (find_root(reach, find_root(parent, node(t))) != grounded) return std::nullopt;
  }
  elements = {};

  // Each node's incident edges (CSR, the initial edges). A merged edge keeps
  // the slot of one operand and the other forwards to it, so these lists stay
  // valid: every live edge reached from a node's list ends at that node.
  std::vector<int> first(static_cast<std::size_t>(n) + 2, 0), incident(2 * static_cast<std::size_t>(m));
  for (int e = 0; e < m; ++e) ++first[end_u[e] + 1], ++first[end_v[e] + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int e = 0; e < m; ++e) incident[fill[end_u[e]]++] = e, incident[fill[end_v[e]]++] = e;
  }
  std::vector<int> forward(m);
  std::iota(forward.begin(), forward.end(), 0);
  std::vector<char> dead(m, 0);
  auto live = [&](int e) {
    while (forward[e] != e) {
      forward[e] = forward[forward[e]];
      e = forward[e];
    }
    return e;
  };
  auto other_end = [&](int e, int x) { return end_u[e] == x ? end_v[e] : end_u[e]; };

  // combine(keep, gone, as_admittance): slot keep <- keep + gone, in the form
  // the merge adds in (impedances in series, admittances in parallel).
  std::vector<char> summed(m, 0);  // the slot holds a sum, not its element's value
  auto combine = [&](int keep, int gone, bool as_admittance) {
    sp.ops_.push_back({keep, gone, admittance[keep] != as_admittance, admittance[gone] != as_admittance,
                       !summed[keep], !summed[gone]});
    admittance[keep] = as_admittance;
    summed[keep] = 1;
    forward[gone] = keep;
  };
  std::vector<int> degree(static_cast<std::size_t>(n) + 1, 0);
  std::unordered_map<std::uint64_t, int> between;  // node pair -> its one live edge
  between.reserve(static_cast<std::size_t>(m));
  // Enters edge e at its ends; a parallel edge already there absorbs it.
  // Returns the ends whose degree fell, for the work list.
  auto enter = [&](int e) {
    const auto [it, fresh] = between.try_emplace(pair_key(end_u[e], end_v[e]), e);
    if (fresh) return false;
    combine(it->second, e, true);
    --degree[end_u[e]];
    --degree[end_v[e]];
    return true;
  };
  for (int e = 0; e < m; ++e) {
    ++degree[end_u[e]];
    ++degree[end_v[e]];
    enter(e);
  }

  std::vector<int> work;
  auto consider = [&](int x) {
    if (x != root_port && x != root_ground && degree[x] > 0 && degree[x] <= 2) work.push_back(x);
  };
  for (int x = 0; x <= n; ++x) consider(x);
  while (!work.empty()) {
    const int x = work.back();
    work.pop_back();
    if (x == root_port || x == root_ground || degree[x] == 0 || degree[x] > 2) continue;
    int edge[2] = {-1, -1}, found = 0;
    for (int k = first[x]; k < first[x + 1] && found < 2; ++k) {
      const int e = live(incident[k]);
      if (!dead[e] && e != edge[0]) edge[found++] = e;
    }
    if (found != degree[x]) return std::nullopt;  // the bookkeeping is inconsistent: no plan
    degree[x] = 0;
    if (found == 1) {  // a dead end: its edge carries no flow
      const int y = other_end(edge[0], x);
      if (pressures) sp.eliminated_.push_back({x, -1, y, y});
      dead[edge[0]] = 1;
      between.erase(pair_key(x, y));
      --degree[y];
      consider(y);
      continue;
    }
    const int u = other_end(edge[0], x), w = other_end(edge[1], x);
    between.erase(pair_key(x, u));
    between.erase(pair_key(x, w));
    combine(edge[0], edge[1], false);  // in series through x
    if (pressures) sp.eliminated_.push_back({x, static_cast<std::int32_t>(sp.ops_.size() - 1), u, w});
    if (u == w) {  // a loop through x (parallel edges merge first, so not reached)
      dead[edge[0]] = 1;
      degree[u] -= 2;
      consider(u);
      continue;
    }
    end_u[edge[0]] = u;
    end_v[edge[0]] = w;
    if (enter(edge[0])) {
      consider(u);
      consider(w);
    }
  }

  // Reduced: exactly one live edge at the port, to the reference.
  int result = -1;
  for (int k = first[root_port]; k < first[root_port + 1]; ++k) {
    const int e = live(incident[k]);
    if (dead[e] || e == result) continue;
    if (result >= 0 || other_end(e, root_port) != root_ground) return std::nullopt;
    result = e;
  }
  if (result < 0 || degree[root_port] != 1) return std::nullopt;
  sp.result_ = result;
  sp.result_admittance_ = admittance[result] != 0;
  sp.result_leaf_ = !summed[result];
  sp.values_.assign(static_cast<std::size_t>(m), cplx(0.0));
  if (pressures) {
    sp.pressures_ = true;
    sp.port_node_ = root_port;
    sp.root_.resize(static_cast<std::size_t>(n) + 1);
    for (int x = 0; x <= n; ++x) sp.root_[x] = find_root(parent, x);
    sp.summand_a_.assign(sp.ops_.size(), cplx(0.0));
    sp.summand_b_.assign(sp.ops_.size(), cplx(0.0));
    sp.node_pressure_.assign(static_cast<std::size_t>(n) + 1, cplx(0.0));
  }
  return sp;
}

cplx SeriesParallelImpedance::evaluate(cplx s) {
  const double sr = s.real(), si = s.imag();
  auto element = [&](std::int32_t k) { return cplx(constant_[k] + sr * per_s_[k], si * per_s_[k]); };
  const std::size_t count = ops_.size();
  for (std::size_t k = 0; k < count; ++k) {
    const Op& op = ops_[k];
    cplx a = op.leaf_dst ? element(op.dst) : values_[op.dst];
    cplx b = op.leaf_src ? element(op.src) : values_[op.src];
    if (op.invert_dst) a = reciprocal(a);
    if (op.invert_src) b = reciprocal(b);
    values_[op.dst] = a + b;
    if (pressures_) summand_a_[k] = a, summand_b_[k] = b;
  }
  const cplx v = result_leaf_ ? element(result_) : values_[result_];
  const cplx z = result_admittance_ ? reciprocal(v) : v;
  if (pressures_) {
    // Back from the port: every node was eliminated between two that outlived it.
    node_pressure_[port_node_] = z;
    for (auto e = eliminated_.rbegin(); e != eliminated_.rend(); ++e) {
      const cplx pu = node_pressure_[e->u];
      if (e->op < 0) {
        node_pressure_[e->node] = pu;
        continue;
      }
      const cplx a = summand_a_[e->op], b = summand_b_[e->op];  // impedances to u and to w
      node_pressure_[e->node] = (b * pu + a * node_pressure_[e->w]) * reciprocal(a + b);
    }
  }
  return z;
}

}  // namespace hydronet
