#include <hydronet/network/netlist.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/base/parameter_table.hpp>

namespace hydronet {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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

// Generated names inside sub-circuit instances: segments joined by '/'.
bool is_path_name(const std::string& s) {
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = s.find('/', start);
    if (!is_name(s.substr(start, slash == std::string::npos ? std::string::npos : slash - start)))
      return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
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

// The files read so far while loading one netlist: each file is read once, so
// the work is bounded by the files' total size whatever the include graph.
struct IncludeState {
  std::vector<std::string> stack;             // keys of the files being read, main file first
  std::map<std::string, std::string> origin;  // key -> "FILE: /include/K" that included it
  int files = 0;                              // included files read
  bool over_limit = false;                    // kMaxIncludeFiles reached: stop reading includes
};

Netlist Netlist::load(const std::string& path) {
  json doc = read_json_file(path);
  Netlist nl;
  nl.file_ = path;
  nl.files_.push_back(path);
  Diagnostics d;
  IncludeState inc;
  inc.stack.push_back(file_key(path));
  inc.origin[inc.stack.back()] = path + " (the main netlist)";
  nl.read_document(doc, path, fs::path(path).parent_path().string(), true, inc, d);
  d.throw_if_any();
  return nl;
}

Netlist Netlist::parse(const std::string& text, const std::string& file_label, const std::string& base_dir) {
  json doc = parse_json_text(text, file_label);
  Netlist nl;
  nl.file_ = file_label;
  Diagnostics d;
  IncludeState inc;
  inc.stack.push_back(file_label);
  nl.read_document(doc, file_label, base_dir, true, inc, d);
  d.throw_if_any();
  return nl;
}

void Netlist::read_document(json& document, const std::string& file, const std::string& base_dir,
                            bool is_main, IncludeState& includes, Diagnostics& d) {
  const json& doc = document;  // read only; the components are moved out of `document` last
  if (!doc.is_object()) {
    d.error(file, "", "", "a netlist must be a JSON object, got " + show_json(doc));
    return;
  }
  const std::vector<std::string> main_keys = {"$schema",    "description", "include",   "fluid",
                                              "parameters", "subcircuits", "components"};
  const std::vector<std::string> include_keys = {"$schema", "description", "include",
                                                 "fluid",   "parameters",  "subcircuits"};
  check_keys(
      doc, is_main ? main_keys : include_keys, file, "", "", d,
      is_main ? "a netlist" : "an included file (it may hold fluid, parameters, subcircuits, include)");

  if (doc.contains("description")) {
    if (!doc["description"].is_string())
      d.error(file, "/description", "", "description must be a string");
    else if (is_main)
      description_ = doc["description"].get<std::string>();
  }

  // Includes first, so this file's own parameters override included ones.
  if (doc.contains("include")) read_includes(doc["include"], file, base_dir, includes, d);
  if (doc.contains("parameters")) read_parameter_table(doc["parameters"], file, is_main, parameters_, d);
  if (doc.contains("subcircuits")) read_subcircuits(doc["subcircuits"], file, d);
  if (doc.contains("fluid")) read_fluid(doc["fluid"], file, d);
  if (is_main) read_components(document, file, d);
}

void Netlist::read_includes(const json& inc, const std::string& file, const std::string& base_dir,
                            IncludeState& state, Diagnostics& d) {
  if (!inc.is_array()) {
    d.error(file, "/include", "", "include must be an array of file paths, got " + show_json(inc));
    return;
  }
  for (std::size_t i = 0; i < inc.size(); ++i) {
    const std::string ptr = "/include/" + std::to_string(i);
    if (!inc[i].is_string() || inc[i].get<std::string>().empty()) {
      d.error(file, ptr, "", "include entries must be file paths, got " + show_json(inc[i]));
      continue;
    }
    try {
      check_path_text(inc[i].get<std::string>());  // a NUL would cut the path short
    } catch (const InputError& e) {
      d.error(file, ptr, "", e.what());
      continue;
    }
    if (state.over_limit) return;
    const fs::path p = fs::path(base_dir) / inc[i].get<std::string>();
    const std::string key = file_key(p);
    std::vector<std::string>& stack = state.stack;
    bool cycle = false;
    for (const auto& s : stack) cycle = cycle || s == key;
    if (cycle) {
      d.error(file, ptr, "",
              "include cycle: '" + p.string() +
                  "' is already being read (it includes itself, directly or "
                  "through the files it includes)");
      continue;
    }
    const auto first = state.origin.find(key);
    if (first != state.origin.end()) {
      d.error(file, ptr, "",
              "'" + p.string() + "' is already included by " + first->second +
                  "; include each file once (its definitions would be read twice)");
      continue;
    }
    if (stack.size() > static_cast<std::size_t>(kMaxIncludeDepth)) {
      d.error(file, ptr, "",
              "includes nested deeper than " + std::to_string(kMaxIncludeDepth) +
                  " files (the limit on include chains); include the shared files from fewer levels");
      continue;
    }
    if (state.files >= kMaxIncludeFiles) {
      d.error(file, ptr, "",
              "more than " + std::to_string(kMaxIncludeFiles) +
                  " included files (the limit on a netlist's includes); merge the shared files");
      state.over_limit = true;
      return;
    }
    ++state.files;
    state.origin[key] = file + ": " + ptr;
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
    files_.push_back(p.string());
    read_document(sub, p.string(), p.parent_path().string(), false, state, d);
    stack.pop_back();
  }
}

void Netlist::read_subcircuits(const json& subs, const std::string& file, Diagnostics& d) {
  if (!subs.is_object()) {
    d.error(file, "/subcircuits", "",
            "subcircuits must be an object {NAME: {ports, parameters, components}}");
    return;
  }
  for (auto it = subs.begin(); it != subs.end(); ++it) {
    const std::string ptr = "/subcircuits/" + json_pointer_escape(it.key());
    if (!is_identifier(it.key())) {
      d.error(file, ptr, "", "sub-circuit name '" + it.key() + "' must be an identifier");
      continue;
    }
    if (subcircuits_.count(it.key())) {
      d.error(file, ptr, "",
              "sub-circuit '" + it.key() + "' is already defined in " + subcircuits_[it.key()].file + ": " +
                  subcircuits_[it.key()].pointer);
      continue;
    }
    read_subcircuit(it.key(), it.value(), file, ptr, d);
  }
}

void Netlist::read_fluid(const json& fluid, const std::string& file, Diagnostics& d) {
  if (has_fluid_) {
    d.error(file, "/fluid", "",
            "fluid is already defined in " + fluid_file_ + "; define it in one file only");
  } else if (!fluid.is_object()) {
    d.error(file, "/fluid", "", "fluid must be an object, got " + show_json(fluid));
  } else {
    fluid_ = fluid;
    fluid_file_ = file;
    has_fluid_ = true;
  }
}

// The main file's components (and the check that some file gave the fluid),
// moved out of the document: it is dropped after reading, and a copy would
// double the peak memory of a large netlist.
void Netlist::read_components(json& document, const std::string& file, Diagnostics& d) {
  const json& doc = document;
  if (!doc.contains("components")) {
    d.error(file, "", "", "missing key 'components' (an array of {name, type, ports, params})");
  } else if (!doc["components"].is_array()) {
    d.error(file, "/components", "", "components must be an array, got " + show_json(doc["components"]));
  } else if (doc["components"].empty()) {
    d.error(file, "/components", "", "the netlist has no components");
  } else {
    json& cs = document["components"];
    components_.reserve(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i)
      components_.push_back({std::move(cs[i]), file, "/components/" + std::to_string(i)});
  }
  if (!has_fluid_)
    d.error(file, "", "",
            "missing key 'fluid' (density, kinematic_viscosity, bulk_modulus), "
            "here or in an included file");
}

void Netlist::read_subcircuit(const std::string& name, const json& def, const std::string& file,
                              const std::string& ptr, Diagnostics& d) {
  if (!def.is_object()) {
    d.error(file, ptr, "", "a sub-circuit must be an object {ports, parameters, components, doc}");
    return;
  }
  check_keys(def, {"doc", "ports", "parameters", "components"}, file, ptr, "sub-circuit '" + name + "'", d,
             "a sub-circuit");
  SubcircuitDef sc;
  sc.name = name;
  sc.file = file;
  sc.pointer = ptr;
  if (def.contains("doc") && def["doc"].is_string()) sc.doc = def["doc"].get<std::string>();
  if (!def.contains("ports") || !def["ports"].is_array() || def["ports"].empty()) {
    d.error(file, ptr, "sub-circuit '" + name + "'",
            "needs \"ports\": [NODE, ...], the nodes it shares with the outside");
  } else {
    for (std::size_t i = 0; i < def["ports"].size(); ++i) {
      const json& p = def["ports"][i];
      if (!p.is_string() || !is_name(p.get<std::string>()) || p.get<std::string>() == kTankNode)
        d.error(file, ptr + "/ports/" + std::to_string(i), "sub-circuit '" + name + "'",
                "a port must name an inner node (not 'tank'), got " + show_json(p));
      else
        sc.ports.push_back(p.get<std::string>());
    }
  }
  if (def.contains("parameters"))
    read_parameter_table(def["parameters"], file, true, sc.parameters, d, ptr + "/parameters");
  if (!def.contains("components") || !def["components"].is_array() || def["components"].empty()) {
    d.error(file, ptr, "sub-circuit '" + name + "'", "needs a non-empty \"components\" array");
  } else {
    for (std::size_t i = 0; i < def["components"].size(); ++i)
      sc.components.push_back({def["components"][i], file, ptr + "/components/" + std::to_string(i)});
  }
  subcircuits_[name] = std::move(sc);
}

struct Expanded {
  const ComponentEntry* source;  // the entry as written: its file and pointer
  json renamed;                  // inside an instance: the entry with generated name and nodes
  const ParameterTable* table;   // scope for "$NAME"
  bool generated;                // inside a sub-circuit instance
  // The component: the entry itself at the top level (not copied: a large
  // netlist is held once), its renamed copy inside an instance.
  const json& c() const { return generated ? renamed : source->json; }
  const std::string& file() const { return source->file; }
  const std::string& pointer() const { return source->pointer; }
};

// The state of one expansion (Netlist::build): the instances being expanded,
// their parameter scopes, the flattened components, and what they cost
// against this machine's memory (limits.hpp, kBytesPerNetlistComponent).
struct Expansion {
  struct Footprint {
    long components = 0, bytes = 0;  // saturating just past kMaxNetlistComponents, kMaxExpansionBytes
  };
  std::vector<std::string> stack;     // sub-circuits being expanded, outermost first
  std::deque<ParameterTable> tables;  // instance scopes (stable addresses)
  std::vector<Expanded> out;
  long bytes = 0;                                     // generated JSON text and scopes, estimated
  std::map<const ComponentEntry*, long> entry_bytes;  // text size of each sub-circuit entry, once
  std::map<std::string, Footprint> footprints;        // what one instance of a sub-circuit expands to
  std::set<std::string> in_progress;                  // footprints being computed (recursion)
  bool stopped = false;                               // a limit was reached: expand no further
  // --set INSTANCE.PARAM: the overrides (indices into Netlist::overrides_) that
  // set a sub-circuit parameter of an instance, and each instance's sub-circuit
  // (flattened name "I", "I/J" -> its SubcircuitDef) for resolve_overrides' messages.
  std::set<std::size_t> instance_overrides;
  std::map<std::string, const SubcircuitDef*> instances;
};

namespace {

// An instance's parameter scope copies the enclosing names: its cost per name
// in the expansion size.
constexpr long kScopeEntryBytes = 128;
// Where the estimated bytes of generated JSON saturate: past any memory, and
// far from overflowing a long when added.
constexpr long kMaxExpansionBytes = 1L << 60;

// The memory [bytes] an expansion to `components` components with `bytes` of
// generated JSON text needs (a lower bound: the text's DOM costs more).
double expansion_need(long components, long bytes) {
  return static_cast<double>(components) * static_cast<double>(kBytesPerNetlistComponent) +
         static_cast<double>(bytes);
}

// "would need about 200 GB (...); this machine has 23.6 GB"
std::string memory_message(double need) {
  auto gb = [](double bytes) { return format_number(std::round(bytes / 1e8) / 10.0); };  // 0.1 GB
  return "would need about " + gb(need) + " GB (about " + std::to_string(kBytesPerNetlistComponent) +
         " bytes per component, and the JSON text the instances generate); this machine has " +
         gb(usable_memory_bytes()) + " GB";
}

// a + b for a, b in [0, cap + 1], saturating at cap + 1 (no overflow).
long capped_add(long a, long b, long cap) { return a > cap - b ? cap + 1 : a + b; }

long entry_text_bytes(Expansion& x, const ComponentEntry& e) {
  auto [it, fresh] = x.entry_bytes.emplace(&e, 0L);
  if (fresh) it->second = static_cast<long>(e.json.dump().size());
  return it->second;
}

std::string entry_type_name(const json& c) {
  return c.is_object() && c.contains("type") && c["type"].is_string() ? c["type"].get<std::string>() : "";
}

// What one instance of sub-circuit `name` expands to, computed once per
// sub-circuit before anything is expanded, so that an instance nesting 10^16
// components is refused at once. A lower bound: recursion (reported by
// expand) and the enclosing scopes count nothing.
Expansion::Footprint footprint(const std::string& name, const std::map<std::string, SubcircuitDef>& subs,
                               const Registry& registry, Expansion& x, int depth) {
  if (const auto it = x.footprints.find(name); it != x.footprints.end()) return it->second;
  if (depth > kMaxSubcircuitDepth || !x.in_progress.insert(name).second) return {};
  const SubcircuitDef& sc = subs.at(name);
  Expansion::Footprint f;
  f.bytes = std::min(static_cast<long>(sc.parameters.size()) * kScopeEntryBytes, kMaxExpansionBytes + 1);
  for (const auto& e : sc.components) {
    const std::string type = entry_type_name(e.json);
    Expansion::Footprint g{1, entry_text_bytes(x, e)};
    if (subs.count(type) && !registry.find(type)) g = footprint(type, subs, registry, x, depth + 1);
    f.components =
        capped_add(f.components, std::min(g.components, kMaxNetlistComponents + 1), kMaxNetlistComponents);
    f.bytes = capped_add(f.bytes, std::min(g.bytes, kMaxExpansionBytes + 1), kMaxExpansionBytes);
  }
  x.in_progress.erase(name);
  x.footprints[name] = f;
  return f;
}

// An instance's ports {PORT: NODE} mapped to outer nodes (renamed by the
// enclosing level); false after an error.
bool instance_ports(const ComponentEntry& e, const SubcircuitDef& sc, const std::string& type,
                    const std::string& label, const std::function<std::string(const std::string&)>& rename,
                    std::map<std::string, std::string>& inner_ports, Diagnostics& d) {
  const json& c = e.json;
  const json ports = c.contains("ports") && c["ports"].is_object() ? c["ports"] : json::object();
  if (!c.contains("ports") || !c["ports"].is_object())
    d.error(e.file, e.pointer, label, "missing \"ports\": {PORT: NODE} for ports " + join(sc.ports));
  for (auto it = ports.begin(); it != ports.end(); ++it)
    if (std::find(sc.ports.begin(), sc.ports.end(), it.key()) == sc.ports.end())
      d.error(e.file, e.pointer + "/ports/" + json_pointer_escape(it.key()), label,
              "unknown port '" + it.key() + "'" + did_you_mean(it.key(), sc.ports) + "; " + type +
                  " has ports " + join(sc.ports));
  bool ok = true;
  for (const auto& p : sc.ports) {
    if (!ports.contains(p)) {
      if (c.contains("ports")) d.error(e.file, e.pointer + "/ports", label, "missing port '" + p + "'");
      ok = false;
    } else if (!ports[p].is_string() || !is_name(ports[p].get<std::string>())) {
      d.error(e.file, e.pointer + "/ports/" + json_pointer_escape(p), label,
              "port " + p + " must name a node");
      ok = false;
    } else {
      inner_ports[p] = rename(ports[p].get<std::string>());
    }
  }
  return ok;
}

// An instance's parameter scope: `scope` holds the enclosing names; the
// sub-circuit's defaults, then the instance's "params" (read in the enclosing
// scope `outer`), override them. false after an error.
bool instance_scope(const ComponentEntry& e, const SubcircuitDef& sc, const std::string& type,
                    const std::string& label, const ParameterTable& outer, ParameterTable& scope,
                    Diagnostics& d) {
  for (const auto& kv : sc.parameters) scope[kv.first] = kv.second;
  const json& c = e.json;
  if (!c.contains("params")) return true;
  if (!c["params"].is_object()) {
    d.error(e.file, e.pointer + "/params", label, "params must be an object {NAME: value}");
    return false;
  }
  bool ok = true;
  std::vector<std::string> declared;
  for (const auto& kv : sc.parameters) declared.push_back(kv.first);
  for (auto it = c["params"].begin(); it != c["params"].end(); ++it) {
    const std::string pp = e.pointer + "/params/" + json_pointer_escape(it.key());
    if (!sc.parameters.count(it.key())) {
      d.error(e.file, pp, label,
              "unknown parameter '" + it.key() + "'" + did_you_mean(it.key(), declared) +
                  (declared.empty() ? "; " + type + " declares none"
                                    : "; " + type + " declares " + join(declared)));
      ok = false;
      continue;
    }
    const std::vector<ParamSpec> spec{ParamSpec::real(it.key(), "", "sub-circuit parameter")};
    json one = json::object();
    one[it.key()] = *it;
    const std::size_t before = d.size();
    const ParamValues v = read_params(spec, one, {e.file, e.pointer + "/params", label}, outer, d);
    if (d.size() != before) {
      ok = false;
      continue;
    }
    NamedParameter np = sc.parameters.at(it.key());
    np.value = v.real(it.key());
    np.unit = v.at(it.key()).si_unit;  // "" for a bare number or an expression
    np.file = e.file;
    np.pointer = pp;
    scope[it.key()] = np;
  }
  return ok;
}

}  // namespace

// Flattens sub-circuit instances: an instance "I" of sub-circuit S gives
// components "I/<name>"; S's port nodes become the instance's port nodes and
// its other nodes "I/<node>" ("tank" stays the reference). Its parameters
// default to S's values, which the instance's "params" override; "$NAME"
// inside S looks there first, then in the enclosing scope.
void Netlist::expand(const std::vector<ComponentEntry>& entries, const std::string& prefix,
                     const std::map<std::string, std::string>& port_map, const ParameterTable* table,
                     Expansion& x, Diagnostics& d, const Registry& registry) const {
  std::vector<std::string>& stack = x.stack;
  auto rename = [&](const std::string& node) {
    if (prefix.empty() || node == kTankNode) return node;
    auto it = port_map.find(node);
    return it != port_map.end() ? it->second : prefix + node;
  };
  // Names at this level (components and instances): an instance sharing its
  // name with a sibling would merge their generated nodes silently.
  // name -> pointer of its first use (the entry's own string: entries outlive the expansion)
  std::map<std::string, const std::string*> level_names, instance_names;
  auto duplicate = [&](const ComponentEntry& e, const std::string& label, const std::string& name,
                       const std::string& first_use) {
    d.error(e.file, e.pointer + "/name", label,
            "duplicate component name '" + prefix + name + "' (already used by " + first_use +
                "); component and instance names must be unique");
  };
  // Limits: a few nested instances multiply, so count before copying.
  const std::string too_many_components =
      "more than " + std::to_string(kMaxNetlistComponents) +
      " components (the bound on a netlist's components, sub-circuit instances expanded: indices are 32-bit)";
  const double have = usable_memory_bytes();
  auto over = [&](const std::string& file, const std::string& ptr, const std::string& label,
                  const std::string& what) {
    d.error(file, ptr, label, what + "; nothing is built");
    x.stopped = true;
  };
  for (const auto& e : entries) {
    if (x.stopped) return;
    const json& c = e.json;
    const std::string type = entry_type_name(c);
    auto sc_it = subcircuits_.find(type);
    if (sc_it == subcircuits_.end() || registry.find(type)) {
      if (c.is_object() && c.contains("name") && c["name"].is_string()) {
        const std::string n = c["name"].get<std::string>();
        level_names.emplace(n, &e.pointer);  // duplicates among plain components: build()
        if (const auto inst = instance_names.find(n); inst != instance_names.end()) {
          duplicate(e, "'" + prefix + n + "'", n, *inst->second);
          continue;
        }
      }
      if (static_cast<long>(x.out.size()) >= kMaxNetlistComponents) {
        over(e.file, e.pointer, "", "the netlist has " + too_many_components);
        return;
      }
      if (!prefix.empty()) {
        const long ports = c.is_object() && c.contains("ports") ? static_cast<long>(c["ports"].size()) : 0;
        x.bytes = capped_add(x.bytes, entry_text_bytes(x, e) + static_cast<long>(prefix.size()) * (1 + ports),
                             kMaxExpansionBytes);
        const double need = expansion_need(static_cast<long>(x.out.size()) + 1, x.bytes);
        if (need > have) {
          over(e.file, e.pointer, "",
               "the sub-circuit instances expand to " + std::to_string(x.out.size() + 1) +
                   " components and " + std::to_string(x.bytes) + " bytes of JSON, which " +
                   memory_message(need));
          return;
        }
      }
      Expanded flat{&e, prefix.empty() ? json() : c, table, !prefix.empty()};
      if (!prefix.empty() && c.is_object()) {
        if (c.contains("name") && c["name"].is_string()) {
          const std::string n = c["name"].get<std::string>();
          if (is_name(n)) flat.renamed["name"] = prefix + n;
        }
        if (c.contains("ports") && c["ports"].is_object())
          for (auto it = flat.renamed["ports"].begin(); it != flat.renamed["ports"].end(); ++it)
            if (it->is_string() && is_name(it->get<std::string>())) *it = rename(it->get<std::string>());
      }
      x.out.push_back(std::move(flat));
      continue;
    }
    // A sub-circuit instance.
    const SubcircuitDef& sc = sc_it->second;
    const std::string name = c.contains("name") && c["name"].is_string() ? c["name"].get<std::string>() : "";
    const std::string label = "sub-circuit " + type + " '" + prefix + name + "'";
    check_keys(c, {"name", "type", "ports", "params", "doc"}, e.file, e.pointer, label, d,
               "a sub-circuit instance");
    if (!is_name(name)) {
      d.error(e.file, e.pointer + "/name", label, "an instance needs a name without spaces, '$' or '/'");
      continue;
    }
    const auto first = level_names.emplace(name, &e.pointer);
    if (!first.second) {
      duplicate(e, label, name, *first.first->second);
      continue;
    }
    instance_names.emplace(name, &e.pointer);
    if (std::find(stack.begin(), stack.end(), type) != stack.end()) {
      d.error(e.file, e.pointer + "/type", label,
              "sub-circuit '" + type + "' instantiates itself (" + join(stack, " -> ") + " -> " + type + ")");
      continue;
    }
    if (stack.size() >= static_cast<std::size_t>(kMaxSubcircuitDepth)) {
      d.error(e.file, e.pointer + "/type", label,
              "sub-circuit instances nested deeper than " + std::to_string(kMaxSubcircuitDepth) +
                  " levels (the limit on sub-circuit nesting): " + join(stack, " -> ") + " -> " + type);
      continue;
    }
    // What the instance expands to, before expanding it.
    const Expansion::Footprint f =
        footprint(type, subcircuits_, registry, x, static_cast<int>(stack.size()) + 1);
    const long components = capped_add(static_cast<long>(x.out.size()), f.components, kMaxNetlistComponents);
    if (components > kMaxNetlistComponents) {
      over(e.file, e.pointer + "/type", label, "the instance expands the netlist to " + too_many_components);
      return;
    }
    // The scope copies the enclosing names: they count against the expansion size.
    x.bytes = capped_add(x.bytes, static_cast<long>(table->size()) * kScopeEntryBytes, kMaxExpansionBytes);
    const long bytes = capped_add(x.bytes, f.bytes, kMaxExpansionBytes);
    if (const double need = expansion_need(components, bytes); need > have) {
      over(e.file, e.pointer + "/type", label,
           "the instance expands the netlist to " + std::to_string(components) + " components, which " +
               memory_message(need));
      return;
    }
    x.bytes += static_cast<long>(sc.parameters.size()) * kScopeEntryBytes;
    std::map<std::string, std::string> inner_ports;
    bool ok = instance_ports(e, sc, type, label, rename, inner_ports, d);
    // --set INSTANCE.PARAM=VALUE for a parameter the sub-circuit declares: as
    // if the instance's "params" gave it (read, checked and reported the same way).
    x.instances[prefix + name] = &sc;
    ComponentEntry patched = e;
    for (std::size_t k = 0; k < overrides_.size(); ++k) {
      std::string target = overrides_[k].component;
      std::replace(target.begin(), target.end(), '.', '/');
      if (target != prefix + name || !sc.parameters.count(overrides_[k].param)) continue;
      if (!patched.json.contains("params")) patched.json["params"] = json::object();
      if (patched.json["params"].is_object())
        patched.json["params"][overrides_[k].param] = overrides_[k].value;
      x.instance_overrides.insert(k);
    }
    // Parameter scope: enclosing names, then the sub-circuit's (instance values win).
    x.tables.emplace_back(*table);
    ParameterTable& scope = x.tables.back();
    ok = instance_scope(patched, sc, type, label, *table, scope, d) && ok;
    if (!ok) continue;
    stack.push_back(type);
    expand(sc.components, prefix + name + "/", inner_ports, &scope, x, d, registry);
    stack.pop_back();
  }
}

void Netlist::set(const std::string& name, double value) {
  set_parameter(parameters_, file_, name, value, "the netlist");
}

void Netlist::set_from_string(const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  const auto dot = name.rfind('.');
  if (eq != std::string::npos && dot != std::string::npos && dot > 0 && dot + 1 < name.size()) {
    const std::string text = assignment.substr(eq + 1);
    const std::optional<double> number = parse_number(text);
    if (text.empty())
      throw InputError::for_field(
          "set", assignment + ": expected COMPONENT.PARAM=VALUE, e.g. cyl.bore_diameter=0.05");
    set_component(name.substr(0, dot), name.substr(dot + 1), number ? json(*number) : json(text));
    return;
  }
  try {
    set_parameter_from_string(parameters_, file_, assignment, "the netlist");
  } catch (const InputError& e) {
    // A parameter of a sub-circuit is set per instance, not at the top level.
    std::vector<std::string> owners, instances;
    for (const auto& [sc_name, sc] : subcircuits_)
      if (sc.parameters.count(name)) owners.push_back(sc_name);
    if (owners.empty()) throw;
    for (const auto& c : components_)  // the top-level instances of those sub-circuits
      if (c.json.is_object() && c.json.contains("name") && c.json["name"].is_string() &&
          std::find(owners.begin(), owners.end(), entry_type_name(c.json)) != owners.end())
        instances.push_back(c.json["name"].get<std::string>());
    const std::string per_instance =
        instances.empty() ? ""
                          : "; --set " + instances.front() + "." + name +
                                "=VALUE sets it for one instance (instances: " + join(instances) + ")";
    throw InputError::for_field("set", std::string(e.what()) + "; '" + name +
                                           "' is a parameter of sub-circuit " + join(owners) +
                                           ": each instance gives it in its \"params\" (or the " +
                                           "sub-circuit's default applies)" + per_instance);
  }
}

void Netlist::set_component(const std::string& component, const std::string& param, const json& value) {
  overrides_.push_back({component, param, value});
}

Fluid Netlist::fluid() const {
  Diagnostics d;
  Fluid f = Fluid::read(fluid_, {fluid_file_, "/fluid", "fluid"}, parameters_, d);
  d.throw_if_any();
  return f;
}

namespace {

// Stages of Netlist::build for one flattened component entry.

// The component overrides by flattened component name, checked against the
// expanded components: an unknown component or parameter is an InputError
// with the field "set" (every problem, one per line).
std::map<std::string, std::map<std::string, json>> resolve_overrides(
    const std::vector<ComponentOverride>& overrides, const Expansion& x, const Registry& registry,
    const std::string& file, const ParameterTable& top) {
  const std::vector<Expanded>& entries = x.out;
  std::map<std::string, std::map<std::string, json>> out;
  if (overrides.empty()) return out;
  std::map<std::string, const ComponentType*> types;  // flattened name -> its type (null: unknown type)
  std::vector<std::string> names;
  for (const auto& e : entries)
    if (e.c().is_object() && e.c().contains("name") && e.c()["name"].is_string()) {
      const std::string n = e.c()["name"].get<std::string>();
      types[n] = registry.find(entry_type_name(e.c()));
      names.push_back(n);
    }
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < overrides.size(); ++k) {
    if (x.instance_overrides.count(k)) continue;  // an instance's sub-circuit parameter (expand)
    const ComponentOverride& o = overrides[k];
    std::string comp = o.component;
    if (!types.count(comp)) {  // "inst.cyl" for "inst/cyl"
      std::string slashed = comp;
      std::replace(slashed.begin(), slashed.end(), '.', '/');
      if (types.count(slashed)) comp = slashed;
    }
    const std::string what = o.component + "." + o.param + ": ";
    const auto it = types.find(comp);
    if (it == types.end()) {
      std::vector<std::string> inside;  // the components of an instance of that name
      for (const auto& n : names)
        if (n.rfind(comp + "/", 0) == 0) inside.push_back(n);
      std::string slashed = o.component;
      std::replace(slashed.begin(), slashed.end(), '.', '/');
      const auto inst = x.instances.find(slashed);
      std::string declared;  // what the instance's sub-circuit lets --set INSTANCE.PARAM set
      if (inst != x.instances.end()) {
        std::vector<std::string> params;
        for (const auto& kv : inst->second->parameters) params.push_back(kv.first);
        declared = params.empty() ? "; sub-circuit " + inst->second->name + " declares no parameters"
                                  : "; sub-circuit " + inst->second->name + " declares " + join(params) +
                                        did_you_mean(o.param, params) + " (" + o.component + "." +
                                        params.front() + "=VALUE sets one for this instance)";
        if (top.count(o.param))  // "$R_T" inside the sub-circuit reads the netlist's R_T
          declared += "; " + o.param +
                      " is a named parameter of the netlist, shared by every instance: --set " + o.param +
                      "=VALUE";
      }
      problems.push_back(what +
                         (inside.empty() && inst == x.instances.end()
                              ? file + " has no component '" + o.component + "'" +
                                    did_you_mean(o.component, names) + "; components: " + join(names)
                              : "'" + o.component + "' is a sub-circuit instance with no parameter '" +
                                    o.param + "'" + declared + "; to change one component of it, name " +
                                    "the component as INSTANCE/COMPONENT.PARAM (" + join(inside) + ")"));
      continue;
    }
    if (it->second == nullptr) continue;  // the unknown type is reported by build
    std::vector<std::string> params;
    for (const auto& spec : it->second->params) params.push_back(spec.name);
    if (std::find(params.begin(), params.end(), o.param) == params.end()) {
      problems.push_back(what + it->second->name + " '" + comp + "' has no parameter '" + o.param + "'" +
                         did_you_mean(o.param, params) + "; parameters: " + join(params));
      continue;
    }
    out[comp][o.param] = o.value;
  }
  if (!problems.empty()) throw InputError::for_field("set", join(problems, "\n"));
  return out;
}

bool valid_name(const Expanded& entry, const std::string& n) {
  return entry.generated ? is_path_name(n) : is_name(n);
}

// Its name ("#<index>" when missing or bad, so later messages still say which);
// duplicates are reported against the first use.
std::string entry_name(const Expanded& entry, std::map<std::string, const std::string*>& names,
                       Diagnostics& d) {
  const json& c = entry.c();
  const std::string& file = entry.file();
  const std::string& ptr = entry.pointer();
  std::string name = "#" + ptr.substr(ptr.rfind('/') + 1);
  if (!c.contains("name")) {
    d.error(file, ptr, "", "missing key 'name'");
  } else if (!c["name"].is_string() || !valid_name(entry, c["name"].get<std::string>())) {
    d.error(file, ptr + "/name", "",
            "name = " + show_json(c["name"]) + " must be a non-empty string without spaces, '$' or '/'");
  } else {
    name = c["name"].get<std::string>();
    const auto first = names.emplace(name, &ptr);
    if (!first.second)
      d.error(file, ptr + "/name", "'" + name + "'",
              "duplicate component name '" + name + "' (already used by " + *first.first->second +
                  "); component names must be unique");
  }
  return name;
}

// Its registered type; nullptr after reporting.
const ComponentType* entry_type(const Expanded& entry, const std::string& name, const Registry& registry,
                                const std::vector<std::string>& type_names, Diagnostics& d) {
  const json& c = entry.c();
  const std::string& file = entry.file();
  const std::string& ptr = entry.pointer();
  if (!c.contains("type")) {
    d.error(file, ptr, "'" + name + "'", "missing key 'type'; types: " + join(type_names));
    return nullptr;
  }
  if (!c["type"].is_string()) {
    d.error(file, ptr + "/type", "'" + name + "'", "type = " + show_json(c["type"]) + " must be a string");
    return nullptr;
  }
  const std::string type_name = c["type"].get<std::string>();
  const ComponentType* type = registry.find(type_name);
  if (!type)
    d.error(file, ptr + "/type", "'" + name + "'",
            "unknown component type '" + type_name + "'" + did_you_mean(type_name, type_names) +
                "; types: " + join(type_names));
  return type;
}

// Its port nodes in the type's port order: every declared port exactly once,
// each to a node name ("" for one that is missing or bad, after reporting).
std::vector<std::string> entry_nodes(const Expanded& entry, const ComponentType& type,
                                     const std::string& label, Diagnostics& d) {
  const json& c = entry.c();
  const std::string& file = entry.file();
  const std::string& ptr = entry.pointer();
  std::vector<std::string> nodes(type.ports.size());
  std::vector<std::string> port_names;
  for (const auto& p : type.ports) port_names.push_back(p.name);
  if (!c.contains("ports")) {
    d.error(file, ptr, label, "missing key 'ports'; " + type.name + " has ports " + join(port_names));
    return nodes;
  }
  if (!c["ports"].is_object()) {
    d.error(file, ptr + "/ports", label,
            "ports must be an object {PORT: NODE}, got " + show_json(c["ports"]));
    return nodes;
  }
  const json& ports = c["ports"];
  for (auto it = ports.begin(); it != ports.end(); ++it) {
    bool known = false;
    for (const auto& p : port_names) known = known || p == it.key();
    if (!known)
      d.error(file, ptr + "/ports/" + json_pointer_escape(it.key()), label,
              "unknown port '" + it.key() + "'" + did_you_mean(it.key(), port_names) + "; " + type.name +
                  " has ports " + join(port_names));
  }
  for (std::size_t i = 0; i < type.ports.size(); ++i) {
    const std::string& pn = type.ports[i].name;
    if (!ports.contains(pn)) {
      d.error(file, ptr + "/ports", label, "missing port '" + pn + "' (" + type.ports[i].doc + ")");
    } else if (!ports[pn].is_string() || !valid_name(entry, ports[pn].get<std::string>())) {
      d.error(file, ptr + "/ports/" + pn, label,
              "port " + pn + " = " + show_json(ports[pn]) +
                  " must name a node: a non-empty string without spaces, '$' or '/'");
    } else {
      nodes[i] = ports[pn].get<std::string>();
    }
  }
  return nodes;
}

}  // namespace

Network Netlist::build(const Registry& registry, const BuildOptions& options) const {
  return build_network(registry, options, nullptr);
}

Network Netlist::build(const Registry& registry, const BuildOptions& options,
                       std::vector<BuiltComponent>& built) const {
  return build_network(registry, options, &built);
}

Network Netlist::build_network(const Registry& registry, const BuildOptions& options,
                               std::vector<BuiltComponent>* built) const {
  Diagnostics d;
  const Fluid fluid = Fluid::read(fluid_, {fluid_file_, "/fluid", "fluid"}, parameters_, d);
  NetworkBuilder builder;
  std::map<std::string, const std::string*> names;  // component name -> pointer of its first use
  const std::vector<std::string> type_names = registry.names();

  for (const auto& kv : subcircuits_)
    if (registry.find(kv.first))
      d.error(kv.second.file, kv.second.pointer, "sub-circuit '" + kv.first + "'",
              "the name is a component type; rename the sub-circuit");
  Expansion expansion;
  expansion.out.reserve(components_.size());  // more only with sub-circuit instances
  expand(components_, "", {}, &parameters_, expansion, d, registry);
  if (expansion.stopped) d.throw_if_any();  // the components are incomplete: build nothing
  const std::map<std::string, std::map<std::string, json>> overrides =
      resolve_overrides(overrides_, expansion, registry, file_, parameters_);

  builder.reserve(expansion.out.size());
  for (const auto& entry : expansion.out) {
    const json& c = entry.c();
    const std::string& file = entry.file();
    const std::string& ptr = entry.pointer();
    if (!c.is_object()) {
      d.error(file, ptr, "",
              "a component must be an object {name, type, ports, params}, got " + show_json(c));
      continue;
    }
    const std::size_t errors_before = d.size();
    // Name and type first: every later message is labelled with them.
    const std::string name = entry_name(entry, names, d);
    const ComponentType* type = entry_type(entry, name, registry, type_names, d);
    const std::string label = type ? type->name + " '" + name + "'" : "'" + name + "'";
    check_keys(c, {"name", "type", "ports", "params", "doc"}, file, ptr, label, d, "a component");
    if (c.contains("doc") && !c["doc"].is_string())
      d.error(file, ptr + "/doc", label, "doc must be a string");
    if (!type) continue;
    std::vector<std::string> nodes = entry_nodes(entry, *type, label, d);
    std::vector<Domain> domains;
    for (const auto& p : type->ports) domains.push_back(p.domain);

    // The entry's params as written (not copied), or with the overrides applied.
    // A non-object "params" is reported by read_params as it is.
    static const json kNoParams = json::object();
    const json* params = c.contains("params") ? &c["params"] : &kNoParams;
    json overridden;
    if (const auto ov = overrides.find(name); ov != overrides.end() && params->is_object()) {
      overridden = *params;
      for (const auto& [param, value] : ov->second) overridden[param] = value;
      params = &overridden;
    }
    const Where where{file, ptr + "/params", label};
    const ParamValues values = read_params(type->params, *params, where, *entry.table, d);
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
    if (built) built->push_back({name, type->name, nodes, values});
    builder.add(std::move(comp), std::move(nodes), std::move(domains));
  }
  d.throw_if_any();
  return builder.finish(file_);
}

}  // namespace hydronet
