#include <hydronet/network/diagram.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <utility>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/limits.hpp>

namespace hydronet {

std::string dot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : escape_text(text)) {
    if (c == '"' || c == '\\') out += '\\';
    // Graphviz reads "&name;" in a label as an entity: keep '&' literal.
    if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out + "\"";
}

std::string dot_label(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) {
    const std::string q = dot_string(line);
    out += (out.empty() ? "" : "\\n") + q.substr(1, q.size() - 2);
  }
  return "\"" + out + "\"";
}

namespace {

// %.4g without the exponent's '+' and leading zeros: 1e9, 2.5e-5.
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  std::string s = buf;
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e), exp = s.substr(e + 1);
  const bool neg = exp[0] == '-';
  exp = exp.substr(exp[0] == '-' || exp[0] == '+' ? 1 : 0);
  while (exp.size() > 1 && exp[0] == '0') exp.erase(0, 1);
  return mant + "e" + (neg ? "-" : "") + exp;
}

struct Scale {
  double factor;
  const char* unit;
};

// The units a value may be shown in, largest first (the SI unit among them),
// written as the tables write units: symbols with signed exponents, no '/'.
const std::vector<Scale>* scales(const std::string& unit) {
  static const std::map<std::string, std::vector<Scale>> table{
      {"m", {{1, "m"}, {1e-3, "mm"}, {1e-6, "\xc2\xb5m"}}},
      {"Pa", {{1e9, "GPa"}, {1e6, "MPa"}, {1e3, "kPa"}, {1, "Pa"}}},
      {"m^3", {{1, "m^3"}, {1e-3, "L"}, {1e-6, "mL"}}},
      {"m^2", {{1, "m^2"}, {1e-4, "cm^2"}, {1e-6, "mm^2"}}},
      {"m^3 s^-1", {{1e-3 / 60, "L min^-1"}}},
      {"N s m^-1", {{1e3, "kN s m^-1"}, {1, "N s m^-1"}}},
      {"kg s^-1 m^-4", {{1, "Pa s m^-3"}}},
      {"kg m^-4", {{1, "kg m^-4"}}},
      {"kg m^-3", {{1, "kg m^-3"}}},
      {"m^3 s^-1 Pa^-1", {{1, "m^3 s^-1 Pa^-1"}}},
  };
  const auto it = table.find(unit);
  return it == table.end() ? nullptr : &it->second;
}

// Short symbols of the usual parameters ("diameter" -> "d"); others keep their name.
std::string symbol(const std::string& param) {
  static const std::map<std::string, std::string> table{
      {"length", "L"},
      {"diameter", "d"},
      {"loss_coefficient", "R"},
      {"precharge_pressure", "P_P"},
      {"precharge_volume", "V_P"},
      {"working_pressure", "P_W"},
      {"polytropic_index", "gamma"},
      {"bore_diameter", "bore"},
      {"rod_diameter", "rod"},
      {"dead_volume_top", "V_top"},
      {"dead_volume_bottom", "V_bottom"},
      {"area_top", "S_top"},
      {"area_bottom", "S_bottom"},
      {"volume", "V"},
      {"inertance", "L"},
      {"area", "A"},
      {"discharge_coefficient", "C_d"},
      {"bulk_modulus", "beta"},
      {"flow", "Q"},
      {"pressure", "P"},
      {"leakage_coefficient", "G_L"},
      {"friction_damping", "c_f"},
      {"neck_loss_coefficient", "R_n"},
      {"neck_inertance", "L_n"},
  };
  const auto it = table.find(param);
  return it == table.end() ? param : it->second;
}

}  // namespace

std::string engineering_value(double value, const std::string& unit) {
  if (!std::isfinite(value)) return format_number(value) + (unit == "1" || unit.empty() ? "" : " " + unit);
  if (unit == "1" || unit.empty()) return short_number(value);
  const std::vector<Scale>* s = scales(unit);
  if (!s) return short_number(value) + " " + unit;
  const Scale* pick = &s->back();
  if (value == 0.0) {
    for (const auto& c : *s)
      if (c.factor == 1.0) pick = &c;
  } else {
    for (auto it = s->rbegin(); it != s->rend(); ++it)
      if (std::fabs(value) >= it->factor * (1 - 1e-12)) pick = &*it;
  }
  return short_number(value / pick->factor) + " " + pick->unit;
}

namespace {

// The part of a flattened name before its last '/': the instance it is in.
std::string parent_path(const std::string& name) {
  const std::size_t slash = name.rfind('/');
  return slash == std::string::npos ? "" : name.substr(0, slash);
}

std::string last_segment(const std::string& name) {
  const std::size_t slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

struct Instance {
  std::string type, doc;
};

// Instance paths ("I", "I/J") -> sub-circuit type, as Netlist::build expands them.
void collect_instances(const Netlist& nl, const Registry& registry,
                       const std::vector<ComponentEntry>& entries, const std::string& prefix, int depth,
                       std::map<std::string, Instance>& out) {
  if (depth > kMaxSubcircuitDepth) return;
  for (const auto& e : entries) {
    const nlohmann::json& c = e.json;
    if (!c.is_object() || !c.contains("type") || !c["type"].is_string() || !c.contains("name") ||
        !c["name"].is_string())
      continue;
    const std::string type = c["type"].get<std::string>();
    const auto sc = nl.subcircuits().find(type);
    if (sc == nl.subcircuits().end() || registry.find(type)) continue;
    const std::string path = prefix + c["name"].get<std::string>();
    std::string doc = c.contains("doc") && c["doc"].is_string() ? c["doc"].get<std::string>() : "";
    out[path] = {type, doc};
    collect_instances(nl, registry, sc->second.components, path + "/", depth + 1, out);
  }
}

// Breaks text into lines of about `width` characters at spaces.
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  for (const auto& word : split(text, ' ')) {
    if (word.empty()) continue;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The parameters the netlist gives, two to a line: "L = 1 m, d = 20 mm".
std::vector<std::string> parameter_lines(const BuiltComponent& b, const ComponentType& type) {
  std::vector<std::string> items, choices, lines;
  for (const ParamSpec& spec : type.params) {
    if (!b.params.has(spec.name) || !b.params.given(spec.name)) continue;
    const ParamValue& v = b.params.at(spec.name);
    if (spec.kind == ParamKind::Choice) {
      choices.push_back(v.text);
      continue;
    }
    std::string item =
        symbol(spec.name) + " = " +
        (spec.kind == ParamKind::Integer ? short_number(v.real) : engineering_value(v.real, spec.unit));
    if (!v.reference.empty()) item += " (" + v.reference + ")";
    items.push_back(item);
  }
  for (std::size_t i = 0; i < items.size(); i += 2)
    lines.push_back(items[i] + (i + 1 < items.size() ? ", " + items[i + 1] : ""));
  if (!choices.empty()) lines.push_back(join(choices, ", "));
  return lines;
}

std::string id(const char* kind, const std::string& name) {
  return dot_string(std::string(kind) + ":" + name);
}

}  // namespace

std::string netlist_diagram(const Netlist* netlist, const Registry& registry, const DiagramExtras& extras) {
  std::vector<BuiltComponent> built;
  std::map<std::string, Instance> instances;
  if (netlist) {
    (void)netlist->build(registry, {}, built);
    collect_instances(*netlist, registry, netlist->components(), "", 0, instances);
  }
  // The statements of each cluster ("" is the top level), then the edges.
  std::map<std::string, std::vector<std::string>> body;
  std::vector<std::string> edges;
  std::map<std::string, bool> node_mechanical;
  for (const auto& b : built) {
    const ComponentType& type = *registry.find(b.type);
    for (std::size_t i = 0; i < b.nodes.size(); ++i)
      if (b.nodes[i] != kTankNode)
        node_mechanical[b.nodes[i]] =
            node_mechanical[b.nodes[i]] || type.ports[i].domain == Domain::Mechanical;
  }
  for (const auto& [node, mechanical] : node_mechanical) {
    const std::string label = dot_label({last_segment(node)});
    body[parent_path(node)].push_back(
        id("n", node) +
        (mechanical ? " [shape=diamond, style=filled, fillcolor=\"#d9d9d9\", label=" + label + "]"
                    : " [shape=circle, width=0.12, fixedsize=true, label=\"\", xlabel=" + label + "]"));
  }
  for (const auto& b : built) {
    const ComponentType& type = *registry.find(b.type);
    bool transducer = false;
    for (const auto& p : type.ports) transducer = transducer || p.domain == Domain::Mechanical;
    std::vector<std::string> lines{b.type + " " + last_segment(b.name)};
    for (auto& l : parameter_lines(b, type)) lines.push_back(std::move(l));
    const std::string group = parent_path(b.name);
    body[group].push_back(id("c", b.name) + " [shape=box, style=\"rounded,filled\", fillcolor=" +
                          (transducer ? "\"#fff2cc\"" : "\"#deebf7\"") + ", label=" + dot_label(lines) + "]");
    // Two-port elements lie along the flow (a -> element -> b); the others
    // name each port on its edge.
    const bool in_line = b.nodes.size() == 2 && !transducer;
    for (std::size_t i = 0; i < b.nodes.size(); ++i) {
      std::string target = id("n", b.nodes[i]);
      if (b.nodes[i] == kTankNode) {
        target = id("t", b.name + ":" + type.ports[i].name);
        body[group].push_back(target + " [shape=invtriangle, width=0.3, height=0.2, fixedsize=true, " +
                              "style=filled, fillcolor=\"#bdbdbd\", label=\"\", xlabel=\"tank\"]");
      }
      const bool mech = type.ports[i].domain == Domain::Mechanical;
      // A one-port element needs no port name.
      const bool named = !in_line && (b.nodes.size() > 1 || mech);
      const std::string attrs = !named ? ""
                                       : " [label=" + dot_label({type.ports[i].name}) +
                                             (mech ? ", style=bold, color=\"#7f7f7f\"" : "") + "]";
      edges.push_back(in_line && i == 0 ? target + " -> " + id("c", b.name) + attrs
                                        : id("c", b.name) + " -> " + target + attrs);
    }
  }
  std::string out = "digraph hydronet {\n";
  const std::string title = !extras.title.empty() ? extras.title : netlist ? netlist->file() : "";
  out += "  graph [rankdir=LR, fontname=\"Helvetica\", fontsize=11, labelloc=t, forcelabels=true, label=" +
         dot_label({title}) + "];\n";
  out += "  node [fontname=\"Helvetica\", fontsize=9];\n";
  out += "  edge [dir=none, fontname=\"Helvetica\", fontsize=8];\n";
  // Clusters nest as the instance paths do.
  std::map<std::string, std::vector<std::string>> children;
  for (const auto& kv : instances) children[parent_path(kv.first)].push_back(kv.first);
  std::function<void(const std::string&, const std::string&)> emit = [&](const std::string& path,
                                                                         const std::string& indent) {
    for (const auto& s : body[path]) out += indent + s + ";\n";
    for (const auto& child : children[path]) {
      const Instance& in = instances.at(child);
      std::vector<std::string> lines{last_segment(child) + " (" + in.type + ")"};
      for (auto& l : wrap(in.doc, 48)) lines.push_back(std::move(l));
      out += indent + "subgraph " + dot_string("cluster_i:" + child) + " {\n";
      out +=
          indent + "  graph [style=\"rounded,dashed\", color=\"#4472c4\", label=" + dot_label(lines) + "];\n";
      emit(child, indent + "  ");
      out += indent + "}\n";
    }
  };
  emit("", "  ");
  if (!extras.anchors.empty()) {
    out += "  subgraph \"cluster_a\" {\n";
    out += "    graph [style=rounded, color=\"#548235\", label=" + dot_label({extras.anchors_label}) + "];\n";
    for (const auto& a : extras.anchors)
      out += "    " + id("a", a.name) +
             " [shape=house, style=filled, fillcolor=\"#e2f0d9\", label=" + dot_label(a.lines) + "];\n";
    out += "  }\n";
    for (const auto& a : extras.anchors)
      for (const auto& n : a.nodes)
        out += "  " + id("n", n) + " -> " + id("a", a.name) + " [style=dashed, color=\"#548235\"];\n";
  }
  for (const auto& e : edges) out += "  " + e + ";\n";
  return out + "}\n";
}

}  // namespace hydronet
