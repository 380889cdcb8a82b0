#include <hydronet/base/parameter_table.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include <hydronet/base/json_io.hpp>
#include <hydronet/base/units.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

// A definition's value: a number (SI, no unit) or a quantity "35 bar" (to SI,
// remembering the SI unit). False after an error.
bool read_definition_value(const json& v, const std::string& name, const std::string& file,
                           const std::string& ptr, NamedParameter& np, Diagnostics& d) {
  if (v.is_number()) {
    np.value = v.get<double>();
    return true;
  }
  const std::string text = v.get<std::string>();
  const Quantity q = parse_quantity(text, "");
  if (!q.ok) {
    d.error(file, ptr, "", "parameter " + name + " = \"" + text + "\" " + q.error);
    return false;
  }
  if (!q.has_unit) {
    d.error(file, ptr, "",
            "parameter " + name + " = \"" + text +
                "\" is a number in a string: write it as a JSON number or with a unit");
    return false;
  }
  np.value = q.value;
  np.unit = q.si_unit;
  return true;
}

bool number_or_quantity(const json& v) {
  return v.is_number() || (v.is_string() && looks_like_quantity(v.get<std::string>()));
}

}  // namespace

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
    if (number_or_quantity(v)) {
      if (!read_definition_value(v, it.key(), file, ptr, np, d)) continue;
    } else if (v.is_object() && v.contains("value") && number_or_quantity(v["value"])) {
      if (!read_definition_value(v["value"], it.key(), file, ptr + "/value", np, d)) continue;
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
                  " must be a number, a quantity such as \"35 bar\" or {\"value\": number or quantity, "
                  "\"doc\": text}");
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
    throw InputError::for_field("set", assignment + ": expected NAME=VALUE, e.g. R_A=1.6e9 or P_P=35bar");
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const auto it = table.find(name);
  if (it == table.end()) set_parameter(table, file, name, 0.0, owner);  // throws: names the defined ones
  // A parameter defined with a unit takes a value of that dimension; one
  // defined as a bare number takes the unit given here.
  const std::string unit = it->second.unit;
  const Quantity q = parse_quantity(text, unit);
  if (!q.ok) {
    if (!looks_like_quantity(text))
      throw InputError::for_field(
          "set", assignment + ": '" + text +
                     "' is not a number or a quantity such as \"35 bar\" (a finite number, optionally "
                     "with a unit)");
    throw InputError::for_field("set", assignment + ": " + name + " = \"" + text + "\" " + q.error);
  }
  set_parameter(table, file, name, q.value, owner);
  if (q.has_unit && unit.empty()) it->second.unit = q.si_unit;
}

}  // namespace hydronet
