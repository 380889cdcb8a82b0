// A system's circuit diagram in Graphviz DOT: the netlist's diagram
// (hydronet/network/diagram.hpp) with the vehicle's struts as a cluster of
// their own and each cylinder's strut node tied to the strut it is attached
// to ("attach" in the system file).
//
//   std::string dot = system_diagram(System::load("system.json"), default_registry());
#pragma once

#include <string>

#include <hydronet/network/diagram.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

// InputError when the system does not build.
std::string system_diagram(const System& system, const Registry& registry);

}  // namespace hydronet
