#include <hydronet/network/network.hpp>

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

namespace hydronet {

Network::~Network() = default;

const Component* Network::find_component(const std::string& name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

int Network::node_index(const std::string& node) const {
  if (node == kTankNode) return kGround;
  auto it = node_index_.find(node);
  return it == node_index_.end() ? -2 : it->second;
}

std::vector<std::string> Network::node_names() const {
  std::vector<std::string> out;
  for (const auto& u : unknowns_)
    if (u.is_node) out.push_back(u.name);
  return out;
}

void Network::assemble(cplx s, cplx* values) const {
  const std::size_t nnz = lumped_g_.size();
  for (std::size_t k = 0; k < nnz; ++k) values[k] = lumped_g_[k] + s * lumped_c_[k];
  Stamp st(values, slot_to_value_.data());
  for (const Component* c : dynamic_) c->stamp(s, st);
}

void Network::assemble_sources(cplx* rhs) const {
  std::fill(rhs, rhs + pattern_.n, cplx(0.0));
  SourceStamp st(rhs);
  for (const auto& c : components_) c->stamp_source(st);
}

bool Network::has_sources() const {
  return std::any_of(components_.begin(), components_.end(), [](const auto& c) { return c->is_source(); });
}

bool Network::assemble_gc(double* g, double* c, std::string* culprit) const {
  // The sums were formed at build (finish, step 5); dynamic_ lists, in order,
  // the components without a G + sC form.
  if (!dynamic_.empty()) {
    if (culprit) *culprit = dynamic_.front()->label();
    return false;
  }
  std::copy(lumped_g_.begin(), lumped_g_.end(), g);
  std::copy(lumped_c_.begin(), lumped_c_.end(), c);
  return true;
}

std::vector<int> Network::component_positions(std::size_t i) const {
  std::vector<int> pos;
  for (int k = component_slots_.at(i).first; k < component_slots_.at(i).second; ++k)
    pos.push_back(slot_to_value_[static_cast<std::size_t>(k)]);
  std::sort(pos.begin(), pos.end());
  pos.erase(std::unique(pos.begin(), pos.end()), pos.end());
  return pos;
}

void NetworkBuilder::add(std::unique_ptr<Component> component, std::vector<std::string> port_nodes,
                         std::vector<Domain> port_domains) {
  if (port_nodes.size() != port_domains.size())
    throw std::logic_error("hydronet: NetworkBuilder::add: port and domain counts differ");
  pending_.push_back({std::move(component), std::move(port_nodes), std::move(port_domains)});
}

namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

class BuilderContext : public SetupContext {
 public:
  BuilderContext(std::vector<UnknownInfo>& unknowns, std::vector<std::pair<int, int>>& entries)
      : unknowns_(unknowns), entries_(entries) {}
  void bind(const Component* c, const std::vector<int>* ports) {
    component_ = c;
    ports_ = ports;
  }
  int port(std::size_t i) const override { return ports_->at(i); }
  int add_unknown(const std::string& suffix, UnknownKind kind) override {
    const Domain d = (kind == UnknownKind::Displacement || kind == UnknownKind::Force) ? Domain::Mechanical
                                                                                       : Domain::Hydraulic;
    unknowns_.push_back({component_->name() + "." + suffix, kind, d, false});
    return static_cast<int>(unknowns_.size()) - 1;
  }
  int entry(int row, int col) override {
    if (row < 0 || col < 0) return -1;
    entries_.emplace_back(row, col);
    return static_cast<int>(entries_.size()) - 1;
  }

 private:
  std::vector<UnknownInfo>& unknowns_;
  std::vector<std::pair<int, int>>& entries_;
  const Component* component_ = nullptr;
  const std::vector<int>* ports_ = nullptr;
};

}  // namespace

Network NetworkBuilder::finish(const std::string& file) {
  Network net;
  Diagnostics diags;

  // 1. Nodes, in order of first appearance; a node keeps one domain. Each
  // port's node is looked up once (port_index, kGround for the tank).
  std::vector<std::vector<int>> port_index(pending_.size());
  std::vector<std::size_t> first_user;  // node -> the pending component that used it first (messages)
  for (std::size_t c = 0; c < pending_.size(); ++c) {
    const Pending& p = pending_[c];
    std::vector<int>& idx = port_index[c];
    idx.reserve(p.port_nodes.size());
    for (std::size_t i = 0; i < p.port_nodes.size(); ++i) {
      const std::string& node = p.port_nodes[i];
      if (node == kTankNode) {
        if (p.port_domains[i] != Domain::Hydraulic)
          diags.error(file, "", p.component->label(),
                      "a mechanical port cannot connect to the hydraulic reference 'tank'");
        idx.push_back(kGround);
        continue;
      }
      const auto [it, fresh] = net.node_index_.try_emplace(node, static_cast<int>(net.unknowns_.size()));
      if (fresh) {
        const bool mech = p.port_domains[i] == Domain::Mechanical;
        net.unknowns_.push_back(
            {node, mech ? UnknownKind::Displacement : UnknownKind::Pressure, p.port_domains[i], true});
        first_user.push_back(c);
      } else if (net.unknowns_[it->second].domain != p.port_domains[i]) {
        diags.error(file, "", p.component->label(),
                    "node '" + node + "' joins a mechanical and a hydraulic port (first used by " +
                        pending_[first_user[it->second]].component->label() + ")");
      }
      idx.push_back(it->second);
    }
  }
  diags.throw_if_any();

  // 2. Structural check: every hydraulic node needs a path to the reference.
  const int n_nodes = static_cast<int>(net.unknowns_.size());
  DisjointSets sets(n_nodes + 1);
  const int ref = n_nodes;
  for (std::size_t c = 0; c < pending_.size(); ++c) {
    const Topology t = pending_[c].component->topology();
    const std::vector<int>& idx = port_index[c];
    auto at = [&](std::size_t i) { return idx[i] == kGround ? ref : idx[i]; };
    if (t.joins_ports)
      for (std::size_t i = 1; i < idx.size(); ++i) sets.unite(at(0), at(i));
    if (t.shunts_to_reference && !idx.empty()) sets.unite(at(0), ref);
  }
  std::map<int, std::vector<std::string>> floating;
  for (int i = 0; i < n_nodes; ++i) {
    if (net.unknowns_[i].domain != Domain::Hydraulic) continue;
    if (sets.find(i) != sets.find(ref)) floating[sets.find(i)].push_back(net.unknowns_[i].name);
  }
  for (const auto& kv : floating) {
    diags.error(file, "", "",
                "node" + std::string(kv.second.size() > 1 ? "s " : " ") + join(kv.second) +
                    (kv.second.size() > 1 ? " have" : " has") +
                    " no path to 'tank': the sub-network floats and its pressure is undefined "
                    "(connect it to tank, or add a Volume, Accumulator or Pipe compliance)");
  }
  diags.throw_if_any();

  // 3. Setup: internal unknowns and reserved entries.
  std::vector<std::pair<int, int>> entries;
  BuilderContext ctx(net.unknowns_, entries);
  net.components_.reserve(pending_.size());
  net.component_ports_.reserve(pending_.size());
  net.component_slots_.reserve(pending_.size());
  for (std::size_t c = 0; c < pending_.size(); ++c) {
    Pending& p = pending_[c];
    std::vector<int> ports = std::move(port_index[c]);
    ctx.bind(p.component.get(), &ports);
    const auto first_slot = static_cast<int>(entries.size());
    p.component->setup(ctx);
    net.component_slots_.emplace_back(first_slot, static_cast<int>(entries.size()));
    net.components_.push_back(std::move(p.component));
    net.component_ports_.push_back(std::move(ports));
  }
  pending_.clear();

  // Mechanical nodes always get a diagonal entry: analyses that prescribe a
  // strut's motion replace its row by delta = value (StrutStiffness).
  for (int i = 0; i < static_cast<int>(net.unknowns_.size()); ++i)
    if (net.unknowns_[i].is_node && net.unknowns_[i].domain == Domain::Mechanical) entries.emplace_back(i, i);

  // 4. Fixed CSC pattern; map each reserved slot to its value position.
  // The entries bucketed by column (a counting sort), then each column's rows
  // sorted and made unique.
  const int n = static_cast<int>(net.unknowns_.size());
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0), rows(entries.size());
  for (const auto& e : entries) ++start[e.second + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& e : entries) rows[fill[e.second]++] = e.first;
  }
  SparsePattern& pat = net.pattern_;
  pat.n = n;
  pat.col_ptr.assign(n + 1, 0);
  pat.row_idx.reserve(entries.size());
  for (int c = 0; c < n; ++c) {
    const auto first = rows.begin() + start[c], last = rows.begin() + start[c + 1];
    std::sort(first, last);
    pat.row_idx.insert(pat.row_idx.end(), first, std::unique(first, last));
    pat.col_ptr[c + 1] = static_cast<int>(pat.row_idx.size());
  }
  net.slot_to_value_.resize(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int r = entries[k].first, c = entries[k].second;
    auto first = pat.row_idx.begin() + pat.col_ptr[c];
    auto last = pat.row_idx.begin() + pat.col_ptr[c + 1];
    net.slot_to_value_[k] = static_cast<int>(std::lower_bound(first, last, r) - pat.row_idx.begin());
  }

  // 5. The lumped part of Y(s) = G + sC, summed once for every frequency.
  net.lumped_g_.assign(static_cast<std::size_t>(pat.nnz()), 0.0);
  net.lumped_c_.assign(static_cast<std::size_t>(pat.nnz()), 0.0);
  GCStamp gc(net.lumped_g_.data(), net.lumped_c_.data(), net.slot_to_value_.data());
  for (const auto& c : net.components_)
    if (!c->stamp_gc(gc)) net.dynamic_.push_back(c.get());
  return net;
}

}  // namespace hydronet
