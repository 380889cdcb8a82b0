#include "core/netlist.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/json_io.hpp"

namespace hydronet {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Component and node names: printable, no whitespace, no '$' (reserved for
// parameter references) and no '/' (reserved for sub-circuit paths).
bool is_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isspace(u) || !std::isprint(u) || c == '$' || c == '/') return false;
  }
  return true;
}

std::string show(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

void check_keys(const json& obj, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& pointer, const std::string& component, const std::string& what,
                Diagnostics& d) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (!ok)
      d.error(file, pointer + "/" + json_pointer_escape(it.key()), component,
              "unknown key '" + it.key() + "' in " + what + did_you_mean(it.key(), allowed) +
                  "; allowed: " + join(allowed));
  }
}

// Identity of a file for include-cycle detection. Never throws: a path the OS
// rejects (too long, ...) falls back to its lexical form and fails on reading.
std::string file_key(const fs::path& p) {
  std::error_code ec;
  fs::path k = fs::weakly_canonical(p, ec);
  if (ec) k = p.lexically_normal();
  return k.string();
}

}  // namespace

Netlist Netlist::load(const std::string& path) {
  const json doc = read_json_file(path);
  Netlist nl;
  nl.file_ = path;
  Diagnostics d;
  std::vector<std::string> stack{file_key(path)};
  nl.read_document(doc, path, fs::path(path).parent_path().string(), true, stack, d);
  d.throw_if_any();
  return nl;
}

Netlist Netlist::parse(const std::string& text, const std::string& file_label,
                       const std::string& base_dir) {
  const json doc = parse_json_text(text, file_label);
  Netlist nl;
  nl.file_ = file_label;
  Diagnostics d;
  std::vector<std::string> stack{file_label};
  nl.read_document(doc, file_label, base_dir, true, stack, d);
  d.throw_if_any();
  return nl;
}

void Netlist::read_document(const json& doc, const std::string& file, const std::string& base_dir,
                            bool is_main, std::vector<std::string>& stack, Diagnostics& d) {
  if (!doc.is_object()) {
    d.error(file, "", "", "a netlist must be a JSON object, got " + show(doc));
    return;
  }
  const std::vector<std::string> main_keys = {"$schema", "description", "include", "fluid",
                                              "parameters", "components"};
  const std::vector<std::string> include_keys = {"$schema", "description", "include", "fluid",
                                                 "parameters"};
  check_keys(doc, is_main ? main_keys : include_keys, file, "", "",
             is_main ? "a netlist" : "an included file (it may hold fluid, parameters, include)",
             d);

  if (doc.contains("description")) {
    if (!doc["description"].is_string())
      d.error(file, "/description", "", "description must be a string");
    else if (is_main)
      description_ = doc["description"].get<std::string>();
  }

  // Includes first, so this file's own parameters override included ones.
  if (doc.contains("include")) {
    const json& inc = doc["include"];
    if (!inc.is_array()) {
      d.error(file, "/include", "", "include must be an array of file paths, got " + show(inc));
    } else {
      for (std::size_t i = 0; i < inc.size(); ++i) {
        const std::string ptr = "/include/" + std::to_string(i);
        if (!inc[i].is_string() || inc[i].get<std::string>().empty()) {
          d.error(file, ptr, "", "include entries must be file paths, got " + show(inc[i]));
          continue;
        }
        const fs::path p = fs::path(base_dir) / inc[i].get<std::string>();
        const std::string key = file_key(p);
        bool cycle = false;
        for (const auto& s : stack) cycle = cycle || s == key;
        if (cycle) {
          d.error(file, ptr, "", "include cycle: '" + p.string() +
                                     "' is already being read (it includes itself, directly or "
                                     "through the files it includes)");
          continue;
        }
        json sub;
        try {
          sub = read_json_file(p.string());
        } catch (const InputError& e) {
          for (const auto& x : e.diagnostics()) {
            Diagnostic y = x;
            if (y.file.empty() && y.pointer.empty()) {
              // "cannot open", syntax errors: the message starts with the
              // included path; locate it at the include entry.
              y.file = file;
              y.pointer = ptr;
            } else {
              y.message += " (included from " + file + ": " + ptr + ")";
            }
            d.add(y);
          }
          continue;
        }
        stack.push_back(key);
        read_document(sub, p.string(), p.parent_path().string(), false, stack, d);
        stack.pop_back();
      }
    }
  }

  if (doc.contains("parameters")) {
    const json& ps = doc["parameters"];
    if (!ps.is_object()) {
      d.error(file, "/parameters", "", "parameters must be an object of NAME: number, got " + show(ps));
    } else {
      for (auto it = ps.begin(); it != ps.end(); ++it) {
        const std::string ptr = "/parameters/" + json_pointer_escape(it.key());
        if (!is_identifier(it.key())) {
          d.error(file, ptr, "", "parameter name '" + it.key() +
                                     "' must be an identifier (letters, digits, _; not starting "
                                     "with a digit)");
          continue;
        }
        NamedParameter np;
        np.file = file;
        np.pointer = ptr;
        const json& v = it.value();
        if (v.is_number()) {
          np.value = v.get<double>();
        } else if (v.is_object() && v.contains("value") && v["value"].is_number()) {
          np.value = v["value"].get<double>();
          check_keys(v, {"value", "doc"}, file, ptr, "", "a parameter definition", d);
          if (v.contains("doc")) {
            if (v["doc"].is_string()) np.doc = v["doc"].get<std::string>();
            else d.error(file, ptr + "/doc", "", "doc must be a string");
          }
        } else {
          d.error(file, ptr, "", "parameter " + it.key() + " = " + show(v) +
                                     " must be a number or {\"value\": number, \"doc\": text}");
          continue;
        }
        if (!std::isfinite(np.value)) {
          d.error(file, ptr, "", "parameter " + it.key() + " must be finite");
          continue;
        }
        auto existing = parameters_.find(it.key());
        if (existing != parameters_.end() && !is_main) {
          d.error(file, ptr, "", "parameter " + it.key() + " is already defined in " +
                                     existing->second.file + ": " + existing->second.pointer +
                                     "; define it once, or override it in the main netlist");
          continue;
        }
        parameters_[it.key()] = np;
      }
    }
  }

  if (doc.contains("fluid")) {
    if (has_fluid_) {
      d.error(file, "/fluid", "", "fluid is already defined in " + fluid_file_ +
                                      "; define it in one file only");
    } else if (!doc["fluid"].is_object()) {
      d.error(file, "/fluid", "", "fluid must be an object, got " + show(doc["fluid"]));
    } else {
      fluid_ = doc["fluid"];
      fluid_file_ = file;
      has_fluid_ = true;
    }
  }

  if (is_main) {
    if (!doc.contains("components")) {
      d.error(file, "", "", "missing key 'components' (an array of {name, type, ports, params})");
    } else if (!doc["components"].is_array()) {
      d.error(file, "/components", "", "components must be an array, got " + show(doc["components"]));
    } else if (doc["components"].empty()) {
      d.error(file, "/components", "", "the netlist has no components");
    } else {
      const json& cs = doc["components"];
      for (std::size_t i = 0; i < cs.size(); ++i)
        components_.push_back({cs[i], file, "/components/" + std::to_string(i)});
    }
    if (!has_fluid_)
      d.error(file, "", "", "missing key 'fluid' (density, kinematic_viscosity, bulk_modulus), "
                            "here or in an included file");
  }
}

void Netlist::set(const std::string& name, double value) {
  auto it = parameters_.find(name);
  if (it == parameters_.end()) {
    std::vector<std::string> names;
    for (const auto& kv : parameters_) names.push_back(kv.first);
    throw InputError(file_ + ": --set " + name + ": the netlist defines no parameter '" + name +
                     "'" + did_you_mean(name, names) +
                     (names.empty() ? "; it defines no parameters" : "; defined: " + join(names)));
  }
  if (!std::isfinite(value))
    throw InputError(file_ + ": --set " + name + ": value must be finite");
  it->second.value = value;
  it->second.overridden = true;
}

void Netlist::set_from_string(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected NAME=VALUE, e.g. --set R_A=1.6e9");
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    throw InputError("--set " + assignment + ": '" + text + "' is not a number");
  set(name, v);
}

Fluid Netlist::fluid() const {
  Diagnostics d;
  Fluid f = Fluid::read(fluid_, {fluid_file_, "/fluid", "fluid"}, parameters_, d);
  d.throw_if_any();
  return f;
}

Network Netlist::build(const Registry& registry, const BuildOptions& options) const {
  Diagnostics d;
  const Fluid fluid = Fluid::read(fluid_, {fluid_file_, "/fluid", "fluid"}, parameters_, d);
  NetworkBuilder builder;
  std::map<std::string, std::string> names;  // component name -> pointer of its first use
  const std::vector<std::string> type_names = registry.names();

  for (const auto& entry : components_) {
    const json& c = entry.json;
    const std::string& file = entry.file;
    const std::string& ptr = entry.pointer;
    if (!c.is_object()) {
      d.error(file, ptr, "", "a component must be an object {name, type, ports, params}, got " +
                                 show(c));
      continue;
    }
    const std::size_t errors_before = d.size();
    // Name and type first: every later message is labelled with them.
    std::string name = "#" + ptr.substr(ptr.rfind('/') + 1);
    if (!c.contains("name")) {
      d.error(file, ptr, "", "missing key 'name'");
    } else if (!c["name"].is_string() || !is_name(c["name"].get<std::string>())) {
      d.error(file, ptr + "/name", "", "name = " + show(c["name"]) +
                                           " must be a non-empty string without spaces, '$' or '/'");
    } else {
      name = c["name"].get<std::string>();
      const auto first = names.emplace(name, ptr);
      if (!first.second)
        d.error(file, ptr + "/name", "'" + name + "'",
                "duplicate component name '" + name + "' (already used by " + first.first->second +
                    "); component names must be unique");
    }
    std::string type_name;
    const ComponentType* type = nullptr;
    if (!c.contains("type")) {
      d.error(file, ptr, "'" + name + "'", "missing key 'type'; types: " + join(type_names));
    } else if (!c["type"].is_string()) {
      d.error(file, ptr + "/type", "'" + name + "'", "type = " + show(c["type"]) + " must be a string");
    } else {
      type_name = c["type"].get<std::string>();
      type = registry.find(type_name);
      if (!type)
        d.error(file, ptr + "/type", "'" + name + "'",
                "unknown component type '" + type_name + "'" + did_you_mean(type_name, type_names) +
                    "; types: " + join(type_names));
    }
    const std::string label = type ? type_name + " '" + name + "'" : "'" + name + "'";
    check_keys(c, {"name", "type", "ports", "params", "doc"}, file, ptr, label, "a component", d);
    if (c.contains("doc") && !c["doc"].is_string())
      d.error(file, ptr + "/doc", label, "doc must be a string");
    if (!type) continue;

    // Ports: every declared port exactly once, each to a node name.
    std::vector<std::string> nodes(type->ports.size());
    std::vector<Domain> domains;
    std::vector<std::string> port_names;
    for (const auto& p : type->ports) {
      port_names.push_back(p.name);
      domains.push_back(p.domain);
    }
    if (!c.contains("ports")) {
      d.error(file, ptr, label, "missing key 'ports'; " + type_name + " has ports " + join(port_names));
    } else if (!c["ports"].is_object()) {
      d.error(file, ptr + "/ports", label, "ports must be an object {PORT: NODE}, got " + show(c["ports"]));
    } else {
      const json& ports = c["ports"];
      for (auto it = ports.begin(); it != ports.end(); ++it) {
        bool known = false;
        for (const auto& p : port_names) known = known || p == it.key();
        if (!known)
          d.error(file, ptr + "/ports/" + json_pointer_escape(it.key()), label,
                  "unknown port '" + it.key() + "'" + did_you_mean(it.key(), port_names) + "; " +
                      type_name + " has ports " + join(port_names));
      }
      for (std::size_t i = 0; i < type->ports.size(); ++i) {
        const std::string& pn = type->ports[i].name;
        if (!ports.contains(pn)) {
          d.error(file, ptr + "/ports", label, "missing port '" + pn + "' (" + type->ports[i].doc + ")");
        } else if (!ports[pn].is_string() || !is_name(ports[pn].get<std::string>())) {
          d.error(file, ptr + "/ports/" + pn, label,
                  "port " + pn + " = " + show(ports[pn]) +
                      " must name a node: a non-empty string without spaces, '$' or '/'");
        } else {
          nodes[i] = ports[pn].get<std::string>();
        }
      }
    }

    const json params = c.contains("params") ? c["params"] : json::object();
    const Where where{file, ptr + "/params", label};
    const ParamValues values = read_params(type->params, params, where, parameters_, d);
    if (d.size() != errors_before) continue;  // do not build on bad values

    ComponentContext ctx(name, values, fluid, options, where, d);
    std::unique_ptr<Component> comp;
    try {
      comp = type->create(ctx);
    } catch (const InputError& e) {
      for (const auto& x : e.diagnostics()) d.error(file, ptr, label, x.message);
      continue;
    }
    if (!comp || ctx.failed()) continue;
    builder.add(std::move(comp), nodes, domains);
  }
  d.throw_if_any();
  return builder.finish(file_);
}

}  // namespace hydronet
