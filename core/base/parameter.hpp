// Typed parameters, declared once per component type (or for the fluid) and used
// for reading, validation, messages and the generated reference (docs/components.md,
// docs/netlist.schema.json). The idea follows Xyce's addPar(...).setUnit(...).
//
//   ParamSpec::real("diameter", "m", "Inner diameter").greater_than(0)
//   ParamSpec::real("polytropic_index", "1", "Gas polytropic index").with_default(1.4).at_least(1)
//   ParamSpec::choice("model", {"lumped", "distributed"}, "Line model").with_default("distributed")
//
// A declaration through ParamList returns a typed handle (Param<double>,
// Param<long>, Param<std::string>) that reads the resolved value, so each name
// is written once:
//   ParamList list;
//   const Param<double> volume = list.real("volume", "m^3", "Fluid volume V").greater_than(0);
//   ... values[volume] ...
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

enum class ParamKind { Real, Integer, Choice };

// The rule every real parameter obeys, whatever its declaration: finite, and
// 0 or normal (|v| >= DBL_MIN). A subnormal number (1e-320) passes "> 0" but
// has lost its digits, and its products underflow to 0 or overflow on division.
bool usable_real(double v);
// "length is finite and 0 or of magnitude >= 2.2250738585072014e-308 (...)".
std::string usable_real_rule(const std::string& name);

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
  // The range a value usually lies in (in `unit`). A bare number 10 times or
  // more outside it gets a note (a unit slip: 12 for a diameter meant in mm).
  ParamSpec& typical(double low, double high);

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
  bool has_typical = false;
  double typical_low = 0.0, typical_high = 0.0;
  std::vector<std::string> choices;
};

// Typed handle to one declared parameter (see ParamList). T is double for
// real, long for integer and std::string for choice parameters.
template <class T>
class Param {
 public:
  Param() = default;
  const std::string& name() const { return name_; }

 private:
  friend class ParamList;
  explicit Param(std::string name) : name_(std::move(name)) {}
  std::string name_;
};

// Declares parameters in order. Each declaration returns a Builder that sets
// the rules and converts to the parameter's typed handle.
class ParamList {
 public:
  template <class T>
  class Builder {
   public:
    Builder& with_default(double v) {
      return apply([v](ParamSpec& s) { s.with_default(v); });
    }
    Builder& with_default(const char* v) {
      return apply([v](ParamSpec& s) { s.with_default(v); });
    }
    Builder& optional() {
      return apply([](ParamSpec& s) { s.optional(); });
    }
    Builder& greater_than(double v) {
      return apply([v](ParamSpec& s) { s.greater_than(v); });
    }
    Builder& at_least(double v) {
      return apply([v](ParamSpec& s) { s.at_least(v); });
    }
    Builder& less_than(double v) {
      return apply([v](ParamSpec& s) { s.less_than(v); });
    }
    Builder& at_most(double v) {
      return apply([v](ParamSpec& s) { s.at_most(v); });
    }
    Builder& typical(double low, double high) {
      return apply([low, high](ParamSpec& s) { s.typical(low, high); });
    }
    operator Param<T>() const { return Param<T>(list_.specs_[index_].name); }  // NOLINT: the point

   private:
    friend class ParamList;
    Builder(ParamList& list, std::size_t index) : list_(list), index_(index) {}
    template <class F>
    Builder& apply(F f) {
      f(list_.specs_[index_]);
      return *this;
    }
    ParamList& list_;
    std::size_t index_;
  };

  Builder<double> real(std::string name, std::string unit, std::string doc);
  Builder<long> integer(std::string name, std::string doc);
  Builder<std::string> choice(std::string name, std::vector<std::string> choices, std::string doc);
  const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  Builder<double> add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

// A named netlist parameter ("parameters": {"R_T": 1e9} or {"R_T": "1e9 Pa s/m^3"})
// with where it was set.
struct NamedParameter {
  double value = 0.0;  // SI
  // The SI unit ("m^-4 kg s^-1") when the value was written with a unit, else
  // "": "$NAME" alone in a parameter with a declared unit is then checked
  // against it.
  std::string unit;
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
  std::string reference;  // "$NAME" (a named parameter) or "\"50 mm\"" (a quantity) as written
  std::string si_unit;    // the SI unit of a value written with a unit, for specs that declare none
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
  // Reading through typed handles (the declaration's name, written once).
  double operator[](const Param<double>& p) const { return real(p.name()); }
  long operator[](const Param<long>& p) const { return integer(p.name()); }
  const std::string& operator[](const Param<std::string>& p) const { return choice(p.name()); }
  template <class T>
  bool given(const Param<T>& p) const {
    return given(p.name());
  }
  template <class T>
  std::string show(const Param<T>& p) const {
    return show(p.name());
  }
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }

 private:
  std::map<std::string, ParamValue> values_;
};

// Reads `obj` (a JSON object of name -> number | "NUMBER UNIT" | "$NAME" | choice
// string; units.hpp) against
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

// JSON Schema (draft 7) fragments for generated schemas (docs/*.schema.json).
// A parameter's value: a number within its rule, a quantity "50 mm"
// (#/definitions/quantity) or a "$NAME" expression
// (#/definitions/parameter_reference); the schema must define both.
nlohmann::json param_json_schema(const ParamSpec& spec);
// An object of the declared parameters (required ones required, no others).
nlohmann::json params_json_schema(const std::vector<ParamSpec>& specs);
// The "$NAME" expression string (#/definitions/parameter_reference).
nlohmann::json parameter_reference_schema();
// A number with a unit, "35 bar" (#/definitions/quantity).
nlohmann::json quantity_schema();
// One entry of a file's "parameters": a number, a quantity or {"value": ..., "doc": text}.
nlohmann::json parameter_definition_schema();

}  // namespace hydronet
