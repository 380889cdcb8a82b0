#include <hydronet/base/parameter_table.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include <hydronet/base/json_io.hpp>

namespace hydronet {

using nlohmann::json;

namespace {}  // namespace

void read_parameter_table(const json& ps, const std::string& file, bool override_existing,
                          ParameterTable& table, Diagnostics& d, const std::string& pointer) {
  if (!ps.is_object()) {
    d.error(file, pointer, "", "parameters must be an object of NAME: number, got " + show_json(ps));
    return;
  }
  for (auto it = ps.begin(); it != ps.end(); ++it) {
    const std::string ptr = pointer + "/" + json_pointer_escape(it.key());
    if (!is_identifier(it.key())) {
      d.error(file, ptr, "",
              "parameter name '" + it.key() +
                  "' must be an identifier (letters, digits, _; not starting with a digit)");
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
      for (auto k = v.begin(); k != v.end(); ++k)
        if (k.key() != "value" && k.key() != "doc")
          d.error(file, ptr + "/" + json_pointer_escape(k.key()), "",
                  "unknown key '" + k.key() + "' in a parameter definition; allowed: value, doc");
      if (v.contains("doc")) {
        if (v["doc"].is_string())
          np.doc = v["doc"].get<std::string>();
        else
          d.error(file, ptr + "/doc", "", "doc must be a string");
      }
    } else {
      d.error(file, ptr, "",
              "parameter " + it.key() + " = " + show_json(v) +
                  " must be a number or {\"value\": number, \"doc\": text}");
      continue;
    }
    if (!std::isfinite(np.value)) {
      d.error(file, ptr, "", "parameter " + it.key() + " must be finite");
      continue;
    }
    auto existing = table.find(it.key());
    if (existing != table.end() && !override_existing) {
      d.error(file, ptr, "",
              "parameter " + it.key() + " is already defined in " + existing->second.file + ": " +
                  existing->second.pointer + "; define it once, or override it in the main file");
      continue;
    }
    table[it.key()] = np;
  }
}

void set_parameter(ParameterTable& table, const std::string& file, const std::string& name, double value,
                   const std::string& owner) {
  auto it = table.find(name);
  if (it == table.end()) {
    std::vector<std::string> names;
    for (const auto& kv : table) names.push_back(kv.first);
    throw InputError::for_field(
        "set", file + ": " + name + ": " + owner + " defines no parameter '" + name + "'" +
                   did_you_mean(name, names) +
                   (names.empty() ? "; it defines no parameters" : "; defined: " + join(names)));
  }
  if (!std::isfinite(value))
    throw InputError::for_field("set", file + ": " + name + ": value must be finite");
  it->second.value = value;
  it->second.overridden = true;
}

void set_parameter_from_string(ParameterTable& table, const std::string& file, const std::string& assignment,
                               const std::string& owner) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError::for_field("set", assignment + ": expected NAME=VALUE, e.g. R_A=1.6e9");
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    throw InputError::for_field("set", assignment + ": '" + text + "' is not a number");
  set_parameter(table, file, name, v, owner);
}

}  // namespace hydronet
