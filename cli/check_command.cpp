// hydronet check FILE: validate a netlist, a vehicle or a system and summarise it;
// hydronet describe FILE: list its parameters (named and per component) with
// values and units, its outputs, roads, ports and attachments.
// The kind of file is told by its keys (docs/cli.md, `check`): "bodies" is a
// vehicle, "vehicle" a system, anything else a netlist.
#include <cstdio>
#include <optional>

#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist_check.hpp>
#include <hydronet/network/strut_stiffness.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {

struct CheckOptions {
  std::string file, json_out;
  std::vector<std::string> sets;
  bool quiet = false;
};

void print_parameters(const ParameterTable& table, const char* indent) {
  for (const auto& kv : table)
    std::printf("%s%-16s = %-14s%s%s\n", indent, kv.first.c_str(), format_number(kv.second.value).c_str(),
                kv.second.overridden ? " (--set)" : "",
                kv.second.doc.empty() ? "" : ("  " + escape_text(kv.second.doc)).c_str());
}

void print_netlist_check(const Netlist& nl, const NetlistCheck& c) {
  if (!c.description.empty()) std::printf("  %s\n", escape_text(c.description).c_str());
  std::printf("  components: %zu (", c.num_components);
  bool first = true;
  for (const auto& kv : c.components_by_type) {
    std::printf("%s%d %s", first ? "" : ", ", kv.second, kv.first.c_str());
    first = false;
  }
  std::printf(")\n  nodes: %zu plus tank; unknowns: %d; matrix non-zeros: %d\n", c.num_nodes, c.unknowns,
              c.nonzeros);
  std::printf("  fluid: rho = %g kg m^-3, nu = %g m^2 s^-1, beta_e = %g Pa\n", c.density,
              c.kinematic_viscosity, c.bulk_modulus);
  if (!nl.parameters().empty()) {
    std::printf("  parameters:\n");
    print_parameters(nl.parameters(), "    ");
  }
  for (const auto& note : c.notes) std::printf("  note: %s\n", escape_text(note).c_str());
}

int run_check(const CheckOptions& o) {
  const FileKind kind = file_kind(o.file);
  if (kind == FileKind::Netlist) {
    const Netlist nl = load_with_overrides(o.file, o.sets);
    const NetlistCheck c = check_netlist(nl, default_registry());  // throws before anything is printed
    std::printf("%s: OK (netlist)\n", escape_text(o.file).c_str());
    print_netlist_check(nl, c);
    return 0;
  }
  // A vehicle or a system: built whole, attachments included.
  const System sys = load_system(o.file, o.sets);
  const SystemModel m = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  std::optional<NetlistCheck> c;
  if (sys.netlist()) c = check_netlist(*sys.netlist(), default_registry());
  std::printf("%s: OK (%s)\n", escape_text(o.file).c_str(), kind_name(kind));
  if (!m.description.empty()) std::printf("  %s\n", escape_text(m.description).c_str());
  std::printf("  vehicle %s: %d DOF (%s), %zu struts, %zu road inputs\n", escape_text(m.vehicle.file).c_str(),
              m.vehicle.num_dofs(), join(m.vehicle.dofs).c_str(), m.vehicle.struts.size(),
              m.vehicle.road_inputs.size());
  if (!sys.vehicle().parameters().empty()) {
    std::printf("  vehicle parameters:\n");
    print_parameters(sys.vehicle().parameters(), "    ");
  }
  if (const Netlist* nl = sys.netlist()) {
    std::printf("  netlist %s:\n", escape_text(nl->file()).c_str());
    print_netlist_check(*nl, *c);
    for (const Attachment& a : m.attachments)
      std::printf("  attach: %s -> strut %s\n", a.node.c_str(), m.vehicle.struts[a.strut].name.c_str());
  }
  return 0;
}

// --- describe -------------------------------------------------------------

// A component parameter as the netlist gives it: a number, "$NAME" (with its
// value), a choice, or the type's default.
json component_json(const json& c, const ComponentType* type, const ParameterTable& table) {
  json out = {{"name", c.value("name", "")}, {"type", c.value("type", "")}};
  json params = json::array();
  const json given = c.contains("params") && c["params"].is_object() ? c["params"] : json::object();
  if (type == nullptr) {  // a sub-circuit instance: its params as written
    for (auto it = given.begin(); it != given.end(); ++it)
      params.push_back({{"name", it.key()}, {"given", *it}});
  } else {
    for (const ParamSpec& spec : type->params) {
      json p = {{"name", spec.name}, {"unit", spec.unit}};
      if (given.contains(spec.name)) {
        const json& v = given[spec.name];
        p["given"] = v;
        if (v.is_string() && !v.get<std::string>().empty() && v.get<std::string>()[0] == '$') {
          const auto t = table.find(v.get<std::string>().substr(1));
          if (t != table.end()) p["value"] = t->second.value;
        } else {
          p["value"] = v;
        }
      } else {
        p["default"] = spec.default_text();
      }
      params.push_back(p);
    }
  }
  out["params"] = params;
  if (c.contains("ports")) out["ports"] = c["ports"];
  return out;
}

json named_json(const ParameterTable& table) {
  json out = json::array();
  for (const auto& kv : table)
    out.push_back({{"name", kv.first}, {"value", kv.second.value}, {"doc", kv.second.doc}});
  return out;
}

json netlist_json(const Netlist& nl) {
  const Registry& reg = default_registry();
  json out = {
      {"file", nl.file()}, {"description", nl.description()}, {"parameters", named_json(nl.parameters())}};
  json comps = json::array();
  for (const auto& e : nl.components())
    comps.push_back(component_json(e.json, reg.find(e.json.value("type", "")), nl.parameters()));
  out["components"] = comps;
  json subs = json::object();
  for (const auto& [name, sc] : nl.subcircuits()) {
    json sj = {{"ports", sc.ports}, {"parameters", named_json(sc.parameters)}};
    json sc_comps = json::array();
    for (const auto& e : sc.components)
      sc_comps.push_back(component_json(e.json, reg.find(e.json.value("type", "")), sc.parameters));
    sj["components"] = sc_comps;
    subs[name] = sj;
  }
  out["subcircuits"] = subs;
  const Network net = nl.build(reg);
  std::vector<std::string> hydraulic;
  const std::vector<std::string> mech = mechanical_nodes(net);
  for (const auto& n : net.node_names())
    if (std::find(mech.begin(), mech.end(), n) == mech.end()) hydraulic.push_back(n);
  out["ports"] = {{"hydraulic", hydraulic}, {"mechanical", mech}};
  return out;
}

json describe_json(const std::string& path, const std::vector<std::string>& sets) {
  const FileKind kind = file_kind(path);
  if (kind == FileKind::Netlist) {
    json out = netlist_json(load_with_overrides(path, sets));
    out["kind"] = "netlist";
    return out;
  }
  const System sys = load_system(path, sets);
  const SystemModel m = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  json out = {{"kind", kind_name(kind)}, {"file", path}, {"description", m.description}};
  json veh = {{"file", m.vehicle.file},
              {"dofs", m.vehicle.dofs},
              {"parameters", named_json(sys.vehicle().parameters())}};
  json struts = json::array();
  for (const auto& s : m.vehicle.struts) struts.push_back(s.name);
  veh["struts"] = struts;
  json roads = json::array();
  for (const auto& r : m.vehicle.road_inputs) roads.push_back({{"name", r.name}, {"x", r.x}, {"y", r.y}});
  veh["roads"] = roads;
  json outputs = json::array();
  for (const auto& d : standard_outputs(m.vehicle)) outputs.push_back({{"name", d.name}, {"unit", d.unit}});
  veh["outputs"] = outputs;
  out["vehicle"] = veh;
  if (const Netlist* nl = sys.netlist()) {
    out["netlist"] = netlist_json(*nl);
    json attach = json::array();
    for (const Attachment& a : m.attachments)
      attach.push_back({{"node", a.node}, {"strut", m.vehicle.struts[a.strut].name}});
    out["attach"] = attach;
  }
  out["units"] = {{"x", "m"}, {"y", "m"}};
  return out;
}

std::string show_value(const json& p) {
  if (p.contains("value") && p["value"].is_number()) {
    std::string s = format_number(p["value"].get<double>());
    if (p["given"].is_string()) s += " (" + p["given"].get<std::string>() + ")";
    return s;
  }
  if (p.contains("given")) return p["given"].is_string() ? p["given"].get<std::string>() : p["given"].dump();
  return p.value("default", "") + " (default)";
}

void print_components(const json& comps, const char* indent) {
  for (const auto& c : comps) {
    std::printf("%s%s %s\n", indent, c["type"].get<std::string>().c_str(),
                c["name"].get<std::string>().c_str());
    for (const auto& p : c["params"]) {
      const std::string unit = p.value("unit", "");
      std::printf("%s  %-28s %-26s %s\n", indent,
                  (c["name"].get<std::string>() + "." + p["name"].get<std::string>()).c_str(),
                  escape_text(show_value(p)).c_str(), unit.empty() ? "" : ("[" + unit + "]").c_str());
    }
  }
}

void print_named(const json& params, const char* indent) {
  for (const auto& p : params)
    std::printf("%s%-16s = %-14s %s\n", indent, p["name"].get<std::string>().c_str(),
                format_number(p["value"].get<double>()).c_str(),
                escape_text(p["doc"].get<std::string>()).c_str());
}

void print_netlist(const json& n) {
  std::printf("netlist %s\n", escape_text(n["file"].get<std::string>()).c_str());
  if (!n["parameters"].empty()) {
    std::printf("  named parameters (--set NAME=VALUE):\n");
    print_named(n["parameters"], "    ");
  }
  std::printf("  components (--set COMPONENT.PARAM=VALUE):\n");
  print_components(n["components"], "    ");
  for (auto it = n["subcircuits"].begin(); it != n["subcircuits"].end(); ++it) {
    std::printf("  sub-circuit %s (ports %s; components INSTANCE/NAME):\n", it.key().c_str(),
                join((*it)["ports"].get<std::vector<std::string>>()).c_str());
    print_named((*it)["parameters"], "    ");
    print_components((*it)["components"], "    ");
  }
  std::printf("  hydraulic nodes: %s\n",
              join(n["ports"]["hydraulic"].get<std::vector<std::string>>()).c_str());
  std::printf("  mechanical nodes: %s\n",
              join(n["ports"]["mechanical"].get<std::vector<std::string>>()).c_str());
}

int run_describe(const CheckOptions& o) {
  const bool table = prepare_outputs({{"--json", o.json_out}}, o.quiet);
  const json d = describe_json(o.file, o.sets);
  if (table) {
    std::printf("# %s (%s)\n", escape_text(o.file).c_str(), d["kind"].get<std::string>().c_str());
    if (d["kind"] == "netlist") {
      print_netlist(d);
    } else {
      const json& v = d["vehicle"];
      std::printf("vehicle %s\n  DOFs: %s\n  struts: %s\n", escape_text(v["file"].get<std::string>()).c_str(),
                  join(v["dofs"].get<std::vector<std::string>>()).c_str(),
                  join(v["struts"].get<std::vector<std::string>>()).c_str());
      std::printf("  roads:");
      for (const auto& r : v["roads"])
        std::printf(" %s (x %s m, y %s m)", r["name"].get<std::string>().c_str(),
                    format_number(r["x"].get<double>()).c_str(), format_number(r["y"].get<double>()).c_str());
      std::printf("\n  outputs (per m of road input):\n");
      for (const auto& out : v["outputs"])
        std::printf("    %-34s [%s]\n", out["name"].get<std::string>().c_str(),
                    out["unit"].get<std::string>().c_str());
      if (!v["parameters"].empty()) {
        std::printf("  named parameters (--set NAME=VALUE):\n");
        print_named(v["parameters"], "    ");
      }
      if (d.contains("netlist")) {
        print_netlist(d["netlist"]);
        std::printf("attach:\n");
        for (const auto& a : d["attach"])
          std::printf("  %s -> strut %s\n", a["node"].get<std::string>().c_str(),
                      a["strut"].get<std::string>().c_str());
      }
    }
  }
  write_outputs({{o.json_out, o.json_out.empty() ? "" : dump_json(d, 1) + "\n"}});
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a netlist, a vehicle or a system and summarise it");
  cmd->add_option("FILE", o->file, "Netlist, vehicle or system JSON file (told apart by their keys)")
      ->required();
  add_set_option(cmd, o->sets, "Override NAME=VALUE or COMPONENT.PARAM=VALUE (repeatable)");
  commands.add(cmd, [o] { return run_check(*o); });

  auto d = std::make_shared<CheckOptions>();
  CLI::App* desc = app.add_subcommand(
      "describe",
      "List the parameters (values, units), components, nodes, outputs, roads and attachments of a file");
  desc->add_option("FILE", d->file, "Netlist, vehicle or system JSON file (told apart by their keys)")
      ->required();
  add_set_option(desc, d->sets, "Override NAME=VALUE or COMPONENT.PARAM=VALUE (repeatable)");
  add_json_option(desc, d->json_out, "Write the description as JSON to FILE");
  desc->add_flag("--quiet", d->quiet, "Do not print the listing");
  commands.add(desc, [d] { return run_describe(*d); });
}

}  // namespace hydronet::cli
