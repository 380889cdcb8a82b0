// What `hydronet check NETLIST` reports, as data: the netlist builds (else
// InputError with every diagnostic), a summary of what it holds, and notes on
// legal but suspicious things. Front ends (CLI, Python) print or return it.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <hydronet/network/netlist.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

struct NetlistCheck {
  std::string description;
  std::size_t num_components = 0;
  std::map<std::string, int> components_by_type;  // type -> count, sorted by type
  std::size_t num_nodes = 0;                      // named nodes, tank not counted
  int unknowns = 0;
  int nonzeros = 0;                // of the sparsity pattern
  double density = 0;              // rho [kg m^-3]
  double kinematic_viscosity = 0;  // nu [m^2 s^-1]
  double bulk_modulus = 0;         // effective beta_e [Pa]
  // Nodes touched by one port only (not tank), sorted: legal (a closed line
  // end, an injection point) but a misspelt node name looks the same.
  std::vector<std::string> single_connection_nodes;
  std::vector<std::string> notes;  // one sentence per note, e.g. about those nodes
};

// Throws InputError (all diagnostics at once) when the netlist does not build.
NetlistCheck check_netlist(const Netlist& netlist, const Registry& registry);

}  // namespace hydronet
