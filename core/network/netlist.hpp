// Netlist reader: JSON file(s) -> Network. Format: docs/netlist-format.md.
//
//   Netlist nl = Netlist::load("circuit.json");   // file + includes, parameters
//   nl.set("R_A", 1.6e9);                          // same as --set R_A=1.6e9
//   Network net = nl.build(default_registry());    // validated, immutable
//
// Every problem in the files is collected and reported at once (InputError),
// each naming file, JSON Pointer, component, value and the rule it breaks.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/parameter.hpp>
#include <hydronet/network/fluid.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

struct ComponentEntry {
  nlohmann::json json;
  std::string file;
  std::string pointer;  // e.g. "/components/3"
};

// A reusable sub-circuit ("subcircuits": {NAME: {...}}), instantiated by a
// component whose "type" is NAME.
struct SubcircuitDef {
  std::string name, file, pointer, doc;
  std::vector<std::string> ports;  // inner nodes shared with the outside
  ParameterTable parameters;       // defaults; an instance's params override
  std::vector<ComponentEntry> components;
};

// One component as Netlist::build made it (for diagrams and listings): its
// flattened name ("I/ddv_st1" inside instance I: the instance path is the name
// up to its last '/'), type, port nodes in the type's port order and the
// resolved parameters.
struct BuiltComponent {
  std::string name, type;
  std::vector<std::string> nodes;
  ParamValues params;
};

// An override of one component parameter ("cyl.bore_diameter=0.05"): the
// value replaces what the netlist gives, read with the parameter's own rules.
struct ComponentOverride {
  std::string component;  // flattened name: "cyl", or "inst/cyl" inside an instance
  std::string param;
  nlohmann::json value;  // a number, or a string (a choice)
};

struct Expanded;
struct Expansion;
struct IncludeState;

class Netlist {
 public:
  // Reads `path` and its includes. Throws InputError.
  static Netlist load(const std::string& path);
  // Same from text already in memory (tests); includes resolve against base_dir.
  static Netlist parse(const std::string& text, const std::string& file_label,
                       const std::string& base_dir = ".");

  // Overrides a named parameter. Throws InputError if the netlist defines no
  // parameter of that name (names the file and the defined names).
  void set(const std::string& name, double value);
  // "NAME=VALUE" (an override given as text; errors carry the field "set").
  // "COMPONENT.PARAM=VALUE" overrides a component parameter (set_component);
  // COMPONENT is the flattened name ("inst/cyl" inside instance "inst"), and
  // "inst.cyl.PARAM" is read as "inst/cyl.PARAM" when no component is named "inst.cyl".
  void set_from_string(const std::string& assignment);
  // Overrides parameter `param` of component `component`; checked by build()
  // (unknown component or parameter: InputError with the field "set").
  void set_component(const std::string& component, const std::string& param, const nlohmann::json& value);
  const std::vector<ComponentOverride>& component_overrides() const { return overrides_; }

  // Builds the network. Throws InputError with every problem found.
  Network build(const Registry& registry, const BuildOptions& options = {}) const;
  // Same, also listing the components built, in netlist order.
  Network build(const Registry& registry, const BuildOptions& options,
                std::vector<BuiltComponent>& built) const;
  // The fluid as read (after parameters); throws InputError if invalid.
  Fluid fluid() const;

  const std::string& file() const { return file_; }
  // Every file read: the netlist and its includes (for input hashes).
  const std::vector<std::string>& files() const { return files_; }
  const std::string& description() const { return description_; }
  const ParameterTable& parameters() const { return parameters_; }
  const std::vector<ComponentEntry>& components() const { return components_; }
  const std::map<std::string, SubcircuitDef>& subcircuits() const { return subcircuits_; }

 private:
  // build(), listing the components into `built` when it is not null (the
  // listing holds every resolved parameter: most callers need none of it).
  Network build_network(const Registry& registry, const BuildOptions& options,
                        std::vector<BuiltComponent>* built) const;
  void read_subcircuit(const std::string& name, const nlohmann::json& def, const std::string& file,
                       const std::string& ptr, Diagnostics& diags);
  void expand(const std::vector<ComponentEntry>& entries, const std::string& prefix,
              const std::map<std::string, std::string>& port_map, const ParameterTable* table, Expansion& x,
              Diagnostics& diags, const Registry& registry) const;
  void read_document(nlohmann::json& doc, const std::string& file, const std::string& base_dir, bool is_main,
                     IncludeState& includes, Diagnostics& diags);
  // Stages of read_document, in order.
  void read_includes(const nlohmann::json& inc, const std::string& file, const std::string& base_dir,
                     IncludeState& includes, Diagnostics& diags);
  void read_subcircuits(const nlohmann::json& subs, const std::string& file, Diagnostics& diags);
  void read_fluid(const nlohmann::json& fluid, const std::string& file, Diagnostics& diags);
  void read_components(nlohmann::json& doc, const std::string& file, Diagnostics& diags);

  std::string file_;
  std::vector<std::string> files_;
  std::string description_;
  ParameterTable parameters_;
  nlohmann::json fluid_;
  std::string fluid_file_;
  bool has_fluid_ = false;
  std::vector<ComponentEntry> components_;
  std::map<std::string, SubcircuitDef> subcircuits_;
  std::vector<ComponentOverride> overrides_;
};

}  // namespace hydronet
