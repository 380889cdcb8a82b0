// Circuit diagrams of a netlist in Graphviz DOT (render with `dot -Tsvg`):
//
//   std::string dot = netlist_diagram(Netlist::load("circuit.json"), default_registry());
//
// Components are boxes labelled with their type, name and the parameters the
// netlist gives (SI, with a prefix: "Pipe p1\nL = 10 m, d = 12 mm"); named
// nodes are small circles (hydraulic) or diamonds (mechanical: a cylinder's
// strut) labelled with their names; every connection to the tank is its own
// small tank symbol; each sub-circuit instance is a cluster holding its
// components and inner nodes (nested instances nest). Node ids: "n:NODE",
// "c:COMPONENT", "t:COMPONENT:PORT" (tank), "a:ANCHOR"; clusters
// "cluster_INSTANCE". Every name and text is escaped, so any file content
// gives a well-formed DOT file.
#pragma once

#include <string>
#include <vector>

#include <hydronet/network/netlist.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

// A point outside the netlist that mechanical nodes attach to (a vehicle's
// strut), drawn in one cluster of its own.
struct DiagramAnchor {
  std::string name;                // unique among the anchors
  std::vector<std::string> lines;  // label lines (the first is the title)
  std::vector<std::string> nodes;  // netlist nodes attached to it
};

struct DiagramExtras {
  std::string title;          // graph label (default: the netlist's file)
  std::string anchors_label;  // label of the anchors' cluster
  std::vector<DiagramAnchor> anchors;
};

// The netlist's diagram (built first: InputError when it does not build).
// `netlist` may be null: the title and anchors alone (a system without a netlist).
std::string netlist_diagram(const Netlist* netlist, const Registry& registry,
                            const DiagramExtras& extras = {});
inline std::string netlist_diagram(const Netlist& netlist, const Registry& registry,
                                   const DiagramExtras& extras = {}) {
  return netlist_diagram(&netlist, registry, extras);
}

// `text` as a quoted DOT string that shows it as written: control characters
// and invalid UTF-8 as \xNN (escape_text), '"' and '\' escaped, so no text
// ends the string or reaches Graphviz's escapes (\N, \G, \l).
std::string dot_string(const std::string& text);
// The label lines as one quoted DOT string (each line escaped, joined by \n).
std::string dot_label(const std::vector<std::string>& lines);
// "12 mm", "3.5 MPa", "3 L": an SI value with its unit ("m", "Pa", "m^3", ...)
// in a compact engineering form (4 significant digits).
std::string engineering_value(double value, const std::string& unit);

}  // namespace hydronet
