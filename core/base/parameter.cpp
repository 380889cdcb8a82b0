#include <hydronet/base/parameter.hpp>

#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <hydronet/base/expression.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/units.hpp>

namespace hydronet {

bool usable_real(double v) { return v == 0.0 || std::isnormal(v); }

std::string usable_real_rule(const std::string& name) {
  return name + " is finite and 0 or of magnitude >= " + format_number(std::numeric_limits<double>::min()) +
         " (a subnormal number has lost its digits)";
}

ParamSpec ParamSpec::real(std::string name, std::string unit, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Real;
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  return p;
}

ParamSpec ParamSpec::integer(std::string name, std::string doc) {
  ParamSpec p = real(std::move(name), "1", std::move(doc));
  p.kind = ParamKind::Integer;
  return p;
}

ParamSpec ParamSpec::choice(std::string name, std::vector<std::string> choices, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Choice;
  p.doc = std::move(doc);
  p.choices = std::move(choices);
  return p;
}

ParamSpec& ParamSpec::with_default(double v) {
  required = false;
  has_default = true;
  default_real = v;
  return *this;
}
ParamSpec& ParamSpec::with_default(const char* v) {
  required = false;
  has_default = true;
  default_choice = v;
  return *this;
}
ParamSpec& ParamSpec::optional() {
  required = false;
  has_default = false;
  return *this;
}
ParamSpec& ParamSpec::greater_than(double v) {
  lower = {true, v, false};
  return *this;
}
ParamSpec& ParamSpec::at_least(double v) {
  lower = {true, v, true};
  return *this;
}
ParamSpec& ParamSpec::less_than(double v) {
  upper = {true, v, false};
  return *this;
}
ParamSpec& ParamSpec::at_most(double v) {
  upper = {true, v, true};
  return *this;
}
ParamSpec& ParamSpec::typical(double low, double high) {
  has_typical = true;
  typical_low = low;
  typical_high = high;
  return *this;
}

std::string ParamSpec::rule() const {
  if (kind == ParamKind::Choice) return name + " in {" + join(choices) + "}";
  std::string r;
  if (lower.active && upper.active) {
    r = format_number(lower.value) + (lower.inclusive ? " <= " : " < ") + name +
        (upper.inclusive ? " <= " : " < ") + format_number(upper.value);
  } else if (lower.active) {
    r = name + (lower.inclusive ? " >= " : " > ") + format_number(lower.value);
  } else if (upper.active) {
    r = name + (upper.inclusive ? " <= " : " < ") + format_number(upper.value);
  }
  if (kind == ParamKind::Integer) r = r.empty() ? name + " is an integer" : r + ", integer";
  return r;
}

bool ParamSpec::satisfies(double v) const {
  if (!usable_real(v)) return false;
  if (lower.active && (lower.inclusive ? v < lower.value : v <= lower.value)) return false;
  if (upper.active && (upper.inclusive ? v > upper.value : v >= upper.value)) return false;
  if (kind == ParamKind::Integer && std::floor(v) != v) return false;
  return true;
}

std::string ParamSpec::default_text() const {
  if (required) return "required";
  if (!has_default) return "optional";
  if (kind == ParamKind::Choice) return "\"" + default_choice + "\"";
  return format_number(default_real);
}

ParamList::Builder<double> ParamList::add(ParamSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw std::logic_error("hydronet: parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return Builder<double>(*this, specs_.size() - 1);
}
ParamList::Builder<double> ParamList::real(std::string name, std::string unit, std::string doc) {
  return add(ParamSpec::real(std::move(name), std::move(unit), std::move(doc)));
}
ParamList::Builder<long> ParamList::integer(std::string name, std::string doc) {
  add(ParamSpec::integer(std::move(name), std::move(doc)));
  return Builder<long>(*this, specs_.size() - 1);
}
ParamList::Builder<std::string> ParamList::choice(std::string name, std::vector<std::string> choices,
                                                  std::string doc) {
  add(ParamSpec::choice(std::move(name), std::move(choices), std::move(doc)));
  return Builder<std::string>(*this, specs_.size() - 1);
}

double ParamValues::real(const std::string& name) const { return at(name).real; }
long ParamValues::integer(const std::string& name) const {
  return static_cast<long>(std::lround(at(name).real));
}
const std::string& ParamValues::choice(const std::string& name) const { return at(name).text; }
bool ParamValues::given(const std::string& name) const {
  auto it = values_.find(name);
  return it != values_.end() && it->second.given;
}
const ParamValue& ParamValues::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error("hydronet: parameter '" + name + "' is not declared by this component");
  return it->second;
}
std::string ParamValues::show(const std::string& name) const {
  const ParamValue& v = at(name);
  std::string out = name + " = ";
  if (!v.reference.empty()) out += v.reference + " = ";
  if (!v.text.empty()) return out + "\"" + v.text + "\"";
  return out + format_number(v.real);
}

namespace {

std::string describe_json(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// "50 mm" for a length, "35 bar" for a pressure: how a message shows the syntax.
std::string example_quantity(const std::string& unit) {
  for (const char* e : {"50 mm", "35 bar", "3 L", "0.5 mm^2", "850 kg/m^3", "1.6e9 Pa s/m^3", "20 deg"})
    if (parse_quantity(e, unit).ok) return e;
  return "1 " + unit;
}
}  // namespace

namespace {

// Stage 1: the object itself and its keys (each must be declared).
void check_param_keys(const std::vector<ParamSpec>& specs, const nlohmann::json& obj, const Where& where,
                      Diagnostics& diags) {
  if (!obj.is_object() && !obj.is_null()) {
    diags.error(where.file, where.pointer, where.component,
                "expected an object of parameters, got " + describe_json(obj));
  }
  if (!obj.is_object()) return;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const auto& s : specs) known = known || s.name == it.key();
    if (!known) {
      diags.error(
          where.file, where.pointer + "/" + json_pointer_escape(it.key()), where.component,
          "unknown parameter '" + it.key() + "'" + did_you_mean(it.key(), names) + "; known: " + join(names));
    }
  }
}

// The value a parameter takes when it is absent or bad (so reading goes on).
void fall_back(const ParamSpec& spec, ParamValue& v) {
  v.given = false;
  v.real = spec.has_default ? spec.default_real : 0.0;
  v.text = spec.kind == ParamKind::Choice ? (spec.has_default ? spec.default_choice : "") : "";
  if (spec.kind == ParamKind::Choice && v.text.empty() && !spec.choices.empty())
    v.text = spec.choices.front();
}

// A choice: one of the declared strings.
void read_choice(const ParamSpec& spec, const nlohmann::json& j, const Where& where, ParamValue& v,
                 Diagnostics& diags) {
  if (!j.is_string()) {
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = " + describe_json(j) + " must be one of: " + join(spec.choices));
    fall_back(spec, v);
    return;
  }
  const std::string s = j.get<std::string>();
  bool ok = false;
  for (const auto& c : spec.choices) ok = ok || c == s;
  if (!ok) {
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = \"" + s + "\" violates " + spec.rule() + did_you_mean(s, spec.choices) +
                    (!s.empty() && s[0] == '$' ? "; a \"$NAME\" reference is not allowed here: named "
                                                 "parameters are numbers, write the choice itself"
                                               : ""));
    fall_back(spec, v);
    return;
  }
  v.given = true;
  v.text = s;
}

// How far outside its typical range a bare number must lie for a note.
constexpr double kImplausibleFactor = 10;

// Units a slip is usually made in; of those that bring the number into the
// typical range, the one nearest its middle is suggested.
const char* const kSuggestedUnits[] = {"mm",    "cm",  "um",     "mm^2", "cm^2", "L",     "cm^3",
                                       "mL",    "bar", "kPa",    "MPa",  "GPa",  "g",     "t",
                                       "mPa s", "cSt", "g/cm^3", "kN",   "kN/m", "kN/mm", "L/min"};

// A note when a bare number (SI) is far outside its parameter's typical range,
// with the unit it was probably meant in.
void check_plausible(const ParamSpec& spec, const ParamValue& v, const Where& where, Diagnostics& diags) {
  if (!spec.has_typical || v.real == 0.0) return;
  const double a = std::fabs(v.real);
  const bool above = a >= kImplausibleFactor * spec.typical_high;
  if (!above && !(a * kImplausibleFactor <= spec.typical_low)) return;
  ParamValues tmp;
  tmp.set(spec.name, v);
  // The unit that brings the number into the range, nearest its middle (1500
  // for a bulk modulus: MPa rather than bar).
  std::string hint;
  const double middle =
      spec.typical_low > 0 ? std::sqrt(spec.typical_low * spec.typical_high) : spec.typical_high / 10;
  double best = 0;
  for (const char* unit : kSuggestedUnits) {
    const std::string text = format_number(v.real) + " " + unit;
    const Quantity q = parse_quantity(text, spec.unit);
    const double x = std::fabs(q.value);
    if (!q.ok || x < spec.typical_low || x > spec.typical_high) continue;
    const double distance = std::fabs(std::log10(x / middle));
    if (hint.empty() || distance < best) {
      hint = ": did you mean \"" + text + "\"?";
      best = distance;
    }
  }
  diags.note(where.file, v.pointer, where.component,
             tmp.show(spec.name) + " is far " + (above ? "above" : "below") + " the typical " +
                 format_number(spec.typical_low) + ".." + format_number(spec.typical_high) + " " + spec.unit +
                 " for this parameter; bare numbers are SI (" + spec.unit + ")" + hint);
}

// "$NAME" alone: the named parameter's unit, when it has one, must have the
// declared dimension; its value is then expressed in the declared unit.
// (Expressions of several names are not checked: the units of a product or a
// sum are not followed.) False after an error.
bool check_reference_unit(const ParamSpec& spec, const std::string& text, const Where& where,
                          const ParameterTable& table, ParamValue& v, Diagnostics& diags, bool& bare) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  if (b - a < 2 || text[a] != '$' || !is_identifier(text.substr(a + 1, b - a - 1))) return true;
  const auto it = table.find(text.substr(a + 1, b - a - 1));
  if (it == table.end()) return true;
  if (it->second.unit.empty()) {
    bare = true;
    return true;
  }
  if (spec.unit.empty()) {
    v.si_unit = it->second.unit;
    return true;
  }
  const std::optional<double> x = convert_value(v.real, it->second.unit, spec.unit);
  if (!x) {
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = " + text + " = " + format_number(v.real) + " " + it->second.unit +
                    " has the dimension of " + dimension_name(it->second.unit) + ", expected " +
                    dimension_name(spec.unit));
    return false;
  }
  v.real = *x;
  return true;
}

// "$NAME" or an expression of named parameters ("-$l_tf", "$x_pivot + $b_wm";
// expression.hpp); true with v.real set when it evaluates.
bool read_expression(const ParamSpec& spec, const std::string& text, const Where& where,
                     const ParameterTable& table, ParamValue& v, Diagnostics& diags, bool& bare) {
  v.reference = text;
  const ExpressionValue e = evaluate_expression(text, table);
  std::vector<std::string> defined;
  for (const auto& kv : table) defined.push_back(kv.first);
  for (const auto& ref : e.undefined)
    diags.error(
        where.file, v.pointer, where.component,
        spec.name + " = \"" + text + "\" refers to undefined parameter '" + ref + "'" +
            did_you_mean(ref, defined) +
            (defined.empty() ? "; the netlist defines no parameters" : "; defined: " + join(defined)));
  if (!e.error.empty())
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = \"" + text + "\" is not a valid expression: " + e.error +
                    " (numbers, $NAME, + - * / and parentheses)");
  if (!e.ok) return false;
  v.real = e.value;
  return check_reference_unit(spec, text, where, table, v, diags, bare);
}

// "35 bar", "50 mm" or a bare "0.05" as text: converted to the declared unit.
bool read_quantity(const ParamSpec& spec, const std::string& text, const Where& where, ParamValue& v,
                   Diagnostics& diags) {
  const Quantity q = parse_quantity(text, spec.unit);
  if (!q.ok) {
    diags.error(where.file, v.pointer, where.component, spec.name + " = \"" + text + "\" " + q.error);
    return false;
  }
  if (!q.has_unit) {  // a type slip (a spreadsheet's quoted number): strings carry units
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = \"" + text + "\" is a number in a string: write it as a JSON number" +
                    (spec.unit.empty() || spec.unit == "1" ? "" : " (in " + spec.unit + ") or with a unit"));
    return false;
  }
  v.real = q.value;
  v.reference = "\"" + text + "\"";  // messages show "50 mm" = 0.05
  if (spec.unit.empty() && q.has_unit) v.si_unit = q.si_unit;
  return true;
}

// Real / Integer: a JSON number, a quantity or an expression, within the declared rule.
void read_number(const ParamSpec& spec, const nlohmann::json& j, const Where& where,
                 const ParameterTable& table, ParamValue& v, Diagnostics& diags) {
  bool have = false, bare = false;
  const bool is_expression = j.is_string() && j.get<std::string>().find('$') != std::string::npos;
  if (j.is_number()) {
    v.real = j.get<double>();
    have = bare = true;
  } else if (is_expression) {
    have = read_expression(spec, j.get<std::string>(), where, table, v, diags, bare);
  } else if (j.is_string() && looks_like_quantity(j.get<std::string>())) {
    have = read_quantity(spec, j.get<std::string>(), where, v, diags);
  } else {
    const bool dimensionless = spec.unit.empty() || spec.unit == "1";
    diags.error(where.file, v.pointer, where.component,
                spec.name + " = " + describe_json(j) + " must be a number or \"$NAME\" of a named parameter" +
                    (dimensionless ? ""
                                   : " (in " + spec.unit + "), or a quantity such as \"" +
                                         example_quantity(spec.unit) + "\""));
  }
  if (have && !spec.satisfies(v.real)) {
    ParamValues tmp;
    tmp.set(spec.name, v);
    // A subnormal value passes "> 0" as written but breaks every product.
    diags.error(where.file, v.pointer, where.component,
                tmp.show(spec.name) + " violates " +
                    (usable_real(v.real) ? spec.rule() : usable_real_rule(spec.name)));
    have = false;
  }
  if (!have) {
    fall_back(spec, v);
  } else {
    v.given = true;
    if (bare) check_plausible(spec, v, where, diags);
  }
}

}  // namespace

ParamValues read_params(const std::vector<ParamSpec>& specs, const nlohmann::json& obj, const Where& where,
                        const ParameterTable& table, Diagnostics& diags) {
  check_param_keys(specs, obj, where, diags);
  ParamValues out;
  for (const auto& spec : specs) {
    ParamValue v;
    v.pointer = where.pointer + "/" + json_pointer_escape(spec.name);
    if (!(obj.is_object() && obj.contains(spec.name))) {
      fall_back(spec, v);
      if (spec.required) {
        diags.error(where.file, where.pointer, where.component,
                    "missing required parameter '" + spec.name + "'" +
                        (spec.unit.empty() || spec.unit == "1" ? "" : " [" + spec.unit + "]") + ": " +
                        spec.doc);
      }
    } else if (spec.kind == ParamKind::Choice) {
      read_choice(spec, obj.at(spec.name), where, v, diags);
    } else {
      read_number(spec, obj.at(spec.name), where, table, v, diags);
    }
    out.set(spec.name, v);
  }
  return out;
}

using nlohmann::json;

nlohmann::json param_json_schema(const ParamSpec& p) {
  json s;
  s["description"] = p.doc + (p.unit.empty() || p.unit == "1" ? "" : " [" + p.unit + "]");
  if (p.kind == ParamKind::Choice) {
    s["enum"] = p.choices;
    if (p.has_default) s["default"] = p.default_choice;
    return s;
  }
  json num;
  num["type"] = p.kind == ParamKind::Integer ? "integer" : "number";
  if (p.lower.active) num[p.lower.inclusive ? "minimum" : "exclusiveMinimum"] = p.lower.value;
  if (p.upper.active) num[p.upper.inclusive ? "maximum" : "exclusiveMaximum"] = p.upper.value;
  s["anyOf"] = json::array(
      {num, {{"$ref", "#/definitions/quantity"}}, {{"$ref", "#/definitions/parameter_reference"}}});
  if (p.has_default) s["default"] = p.default_real;
  return s;
}

nlohmann::json params_json_schema(const std::vector<ParamSpec>& params) {
  json props = json::object();
  json required = json::array();
  for (const auto& p : params) {
    props[p.name] = param_json_schema(p);
    if (p.required) required.push_back(p.name);
  }
  json s = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

json parameter_reference_schema() {
  return {{"type", "string"},
          {"pattern", "^[-+*/(). 0-9eE]*\\$[A-Za-z_][A-Za-z0-9_]*[-+*/(). 0-9eE$A-Za-z_]*$"},
          {"description",
           "\"$NAME\": the value of the named parameter, or an expression of named parameters with "
           "numbers, + - * / and parentheses, e.g. \"-$l_tf\" or \"$x_pivot + $b_wm\""}};
}

json quantity_schema() {
  return {
      {"type", "string"},
      {"pattern", "^\\s*[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?\\s*[^-+.0-9\\s$][^$]*$"},
      {"description",
       "A number with a unit, converted to the parameter's SI unit by UDUNITS-2: \"35 bar\", "
       "\"50 mm\", \"3 L\", \"1.6e9 Pa s/m^3\" (the dimension must match; docs/netlist-format.md, Units)"}};
}

json parameter_definition_schema() {
  const json number_or_quantity = json::array({{{"type", "number"}}, quantity_schema()});
  return {{"anyOf",
           json::array({{{"type", "number"}},
                        quantity_schema(),
                        {{"type", "object"},
                         {"required", {"value"}},
                         {"additionalProperties", false},
                         {"properties",
                          {{"value", {{"anyOf", number_or_quantity}}}, {"doc", {{"type", "string"}}}}}}})}};
}

}  // namespace hydronet
