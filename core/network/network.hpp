// Network: the immutable assembled model — nodes, components, unknowns and the
// fixed sparsity pattern of Y(s). Built once (from a netlist, or in code with
// NetworkBuilder); analyses keep their own workspaces, so one Network can be
// shared by threads.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/component.hpp>

namespace hydronet {

// Name of the pressure reference node.
inline const std::string kTankNode = "tank";

struct UnknownInfo {
  std::string name;  // node name, or "<component>.<suffix>" for internal unknowns
  UnknownKind kind;
  Domain domain;
  bool is_node;  // a named node (a junction of ports)
};

// Compressed sparse column pattern of the n x n system matrix.
struct SparsePattern {
  int n = 0;
  std::vector<int> col_ptr;  // size n+1
  std::vector<int> row_idx;  // size nnz, sorted within each column
  int nnz() const { return static_cast<int>(row_idx.size()); }
};

class Network {
 public:
  Network(Network&&) noexcept = default;
  Network& operator=(Network&&) noexcept = default;
  ~Network();

  int size() const { return pattern_.n; }
  const SparsePattern& pattern() const { return pattern_; }
  const std::vector<UnknownInfo>& unknowns() const { return unknowns_; }
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  const Component* find_component(const std::string& name) const;
  // Unknown index of each port of component i (kGround for tank), in the
  // order of its type's declared ports.
  const std::vector<int>& component_ports(std::size_t i) const { return component_ports_[i]; }
  // Unknown index of a named node; kGround for "tank"; -2 when no such node.
  int node_index(const std::string& node) const;
  std::vector<std::string> node_names() const;  // named nodes, in index order (no tank)

  // values[k] = Y(s) at pattern position k (size nnz); overwrites them. The
  // lumped components' G + sC is summed once at build, so a frequency costs
  // one pass over the pattern plus the stamps of the components whose Y(s)
  // is not G + sC (distributed lines, condensed lumped pipes).
  void assemble(cplx s, cplx* values) const;
  // rhs (size n) = independent-source excitation. Zeroes first.
  void assemble_sources(cplx* rhs) const;
  bool has_sources() const;
  // Real G and C (size nnz each) of a lumped realisation Y(s) = G + sC.
  // Returns false and names the first non-lumped component in `culprit`.
  bool assemble_gc(double* g, double* c, std::string* culprit) const;
  // Pattern positions of the entries component i reserved at setup (the ones
  // its stamp and its time-domain law may write).
  std::vector<int> component_positions(std::size_t i) const;
  // A real stamp into pattern-sized g and c (one component's stamp_gc or
  // law_jacobian); does not zero them.
  GCStamp real_stamp(double* g, double* c) const { return GCStamp(g, c, slot_to_value_.data()); }
  // A complex stamp into pattern-sized values (one component's stamp(s)); does not zero them.
  Stamp complex_stamp(cplx* values) const { return Stamp(values, slot_to_value_.data()); }

 private:
  friend class NetworkBuilder;
  Network() = default;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<std::vector<int>> component_ports_;
  std::vector<UnknownInfo> unknowns_;
  std::map<std::string, int> node_index_;
  SparsePattern pattern_;
  std::vector<int> slot_to_value_;                    // reserved slot -> position in pattern values
  std::vector<std::pair<int, int>> component_slots_;  // component -> [first, last) of its slots
  std::vector<double> lumped_g_, lumped_c_;           // sum of every lumped component's stamp_gc (size nnz)
  std::vector<const Component*> dynamic_;             // components whose stamp depends on s otherwise
};

// Assembles a Network. Nodes are named by the ports that meet there; "tank" is
// the reference. finish() checks the topology (every node needs a path to the
// reference) and reports into `diags`, naming the nodes.
class NetworkBuilder {
 public:
  // port_nodes[i] is the node of the component type's i-th port.
  void add(std::unique_ptr<Component> component, std::vector<std::string> port_nodes,
           std::vector<Domain> port_domains);
  // Room for `components` adds (a large netlist is not copied while it grows).
  void reserve(std::size_t components) { pending_.reserve(components); }
  // Returns the network, or throws InputError with all problems found.
  Network finish(const std::string& file = "");

 private:
  struct Pending {
    std::unique_ptr<Component> component;
    std::vector<std::string> port_nodes;
    std::vector<Domain> port_domains;
  };
  std::vector<Pending> pending_;
};

}  // namespace hydronet
