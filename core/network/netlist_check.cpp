#include <hydronet/network/netlist_check.hpp>

#include <algorithm>
#include <cctype>

#include <hydronet/network/fluid.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/network/strut_stiffness.hpp>

namespace hydronet {

NetlistCheck check_netlist(const Netlist& nl, const Registry& registry) {
  const Network net = nl.build(registry);
  const Fluid fluid = nl.fluid();
  NetlistCheck c;
  c.description = nl.description();
  c.num_components = net.components().size();
  for (const auto& comp : net.components()) ++c.components_by_type[comp->type()];
  c.num_nodes = net.node_names().size();
  c.unknowns = net.size();
  c.nonzeros = net.pattern().nnz();
  c.density = fluid.density;
  c.kinematic_viscosity = fluid.kinematic_viscosity;
  c.bulk_modulus = fluid.effective_bulk_modulus();
  std::map<std::string, int> uses;  // node name -> ports that name it
  for (const auto& e : nl.components())
    if (e.json.contains("ports"))
      for (auto it = e.json["ports"].begin(); it != e.json["ports"].end(); ++it)
        if (it->is_string()) ++uses[it->get<std::string>()];
  // A cylinder's strut is a mechanical port with one connection by design
  // (a system attaches it to the vehicle): no note for mechanical nodes.
  const std::vector<std::string> mech = mechanical_nodes(net);
  for (const auto& kv : uses)
    if (kv.first != kTankNode && kv.first.size() == kTankNode.size() &&
        std::equal(kv.first.begin(), kv.first.end(), kTankNode.begin(),
                   [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; }))
      c.notes.push_back("node '" + kv.first + "' is not the tank: the pressure reference is '" +
                        std::string(kTankNode) + "' (lower case)");
  for (const auto& kv : uses)
    if (kv.second == 1 && kv.first != kTankNode &&
        std::find(mech.begin(), mech.end(), kv.first) == mech.end()) {
      c.single_connection_nodes.push_back(kv.first);
      c.notes.push_back("node '" + kv.first +
                        "' has a single connection (a closed end or an injection point)");
    }
  return c;
}

}  // namespace hydronet
