// Typed parameters, declared once per component type (or for the fluid) and used
// for reading, validation, messages and the generated reference (docs/components.md,
// docs/netlist.schema.json). The idea follows Xyce's addPar(...).setUnit(...).
//
//   ParamSpec::real("diameter", "m", "Inner diameter").greater_than(0)
//   ParamSpec::real("polytropic_index", "1", "Gas polytropic index").with_default(1.4).at_least(1)
//   ParamSpec::choice("model", {"lumped", "distributed"}, "Line model").with_default("distributed")
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

enum class ParamKind { Real, Integer, Choice };

struct Bound {
  bool active = false;
  double value = 0.0;
  bool inclusive = false;
};

class ParamSpec {
 public:
  static ParamSpec real(std::string name, std::string unit, std::string doc);
  static ParamSpec integer(std::string name, std::string doc);
  static ParamSpec choice(std::string name, std::vector<std::string> choices, std::string doc);

  ParamSpec& with_default(double v);
  ParamSpec& with_default(const char* v);
  // Neither required nor defaulted: the component checks given() itself
  // (used for alternatives such as operating_flow | operating_pressure_drop).
  ParamSpec& optional();
  ParamSpec& greater_than(double v);
  ParamSpec& at_least(double v);
  ParamSpec& less_than(double v);
  ParamSpec& at_most(double v);

  // "diameter > 0", "0 <= entrained_air_fraction < 1"; empty when unbounded.
  std::string rule() const;
  bool satisfies(double v) const;
  // "required", "1.4", "\"distributed\"", "optional"
  std::string default_text() const;

  std::string name;
  ParamKind kind = ParamKind::Real;
  std::string unit;  // SI unit, "1" for dimensionless, "" for choices
  std::string doc;
  bool required = true;
  bool has_default = false;
  double default_real = 0.0;
  std::string default_choice;
  Bound lower, upper;
  std::vector<std::string> choices;
};

// A named netlist parameter ("parameters": {"R_T": 1e9}) with where it was set.
struct NamedParameter {
  double value = 0.0;
  std::string doc;
  std::string file;     // defining file, or "" for an override
  std::string pointer;  // JSON Pointer of the definition
  bool overridden = false;
};
using ParameterTable = std::map<std::string, NamedParameter>;

// One resolved parameter of a component instance.
struct ParamValue {
  bool given = false;     // written in the netlist (or via $NAME), not defaulted
  double real = 0.0;      // Real and Integer kinds
  std::string text;       // Choice kind
  std::string pointer;    // where it was written (for cross-parameter messages)
  std::string reference;  // "$NAME" when given through a named parameter
};

class ParamValues {
 public:
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  bool given(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const ParamValue& at(const std::string& name) const;
  // "diameter = -0.012" or "diameter = $D = -0.012": how a message shows a value.
  std::string show(const std::string& name) const;
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }

 private:
  std::map<std::string, ParamValue> values_;
};

// Reads `obj` (a JSON object of name -> number | "$NAME" | choice string) against
// `specs`. Every problem is added to `diags`; missing or bad values fall back to
// defaults so the reader can keep collecting. `where` names the object: file,
// pointer of `obj`, and the "Type 'name'" label for messages.
struct Where {
  std::string file;
  std::string pointer;
  std::string component;
};
ParamValues read_params(const std::vector<ParamSpec>& specs, const nlohmann::json& obj, const Where& where,
                        const ParameterTable& table, Diagnostics& diags);

}  // namespace hydronet
