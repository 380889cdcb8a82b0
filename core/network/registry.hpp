// Component types: each declares its ports and typed parameters once, with a
// factory. The same declaration drives reading, validation, error messages and
// the generated reference docs (docs/components.md, docs/netlist.schema.json).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <hydronet/base/parameter.hpp>
#include <hydronet/network/component.hpp>
#include <hydronet/network/fluid.hpp>

namespace hydronet {

struct PortSpec {
  std::string name;
  Domain domain = Domain::Hydraulic;
  std::string doc;
};

// Options that change how components realise themselves when a network is built.
struct BuildOptions {
  // 0: distributed lines stay distributed (exact, frequency domain only).
  // N > 0: every distributed line is realised as N lumped Pi segments (modal analysis).
  int distributed_as_lumped_segments = 0;
  // Remove every resistance (valves, orifices, line friction, leakage, seal
  // friction) for undamped modal analysis.
  bool lossless = false;
  // Rigid fluid: lines become ideal connections (no friction, inertia or
  // compliance) and every fluid compliance (volumes, cylinder dead volumes) is
  // zero; valves and accumulators stay. (The lumped incompressible limit of
  // Ding et al. 2016, eqs. 10-11.)
  bool rigid_fluid = false;
  // The network serves only frequency-domain analyses of its named nodes
  // (port impedance, transfer ratios): a lumped Pipe of N sections then
  // stamps their exact condensed two-port (3 unknowns, a cost per frequency
  // independent of N) instead of the 2N unknowns of its sections. Modal and
  // time-domain analyses need the sections' G and C and leave this off.
  bool condense_lumped_lines = false;

  // For port impedances and transfer ratios only (condensed lumped lines): what
  // the CLI's impedance and transfer and the Python functions build, so they
  // give the same numbers.
  static BuildOptions port_analyses() {
    BuildOptions o;
    o.condense_lumped_lines = true;
    return o;
  }
};

// What a factory gets: the resolved parameters, the fluid, and a way to report
// cross-parameter problems against the right JSON pointer.
class ComponentContext {
 public:
  ComponentContext(std::string name, const ParamValues& params, const Fluid& fluid,
                   const BuildOptions& options, Where where, Diagnostics& diags)
      : name_(std::move(name)),
        params_(params),
        fluid_(fluid),
        options_(options),
        where_(std::move(where)),
        diags_(diags) {}
  const std::string& name() const { return name_; }
  const ParamValues& params() const { return params_; }
  const Fluid& fluid() const { return fluid_; }
  const BuildOptions& options() const { return options_; }
  // Reports a problem with parameter `param` (its pointer), or with the
  // component's params object when param is empty.
  void error(const std::string& param, const std::string& message);
  template <class T>
  void error(const Param<T>& param, const std::string& message) {
    error(param.name(), message);
  }
  // A quantity the factory computes from its parameters (an area, a
  // compliance, an inertance) must be finite and, when `nonzero`, of
  // magnitude >= DBL_MIN, or the solve gets inf, NaN or a lost term. Else
  // reports "<quantity> = <value> from <each parameter shown>: ..." against
  // the first of `from` and returns false.
  bool check_derived(const std::string& quantity, double value, const std::vector<std::string>& from,
                     bool nonzero = true);
  bool failed() const { return failed_; }

 private:
  std::string name_;
  const ParamValues& params_;
  const Fluid& fluid_;
  const BuildOptions& options_;
  Where where_;
  Diagnostics& diags_;
  bool failed_ = false;
};

using ComponentFactory = std::function<std::unique_ptr<Component>(ComponentContext&)>;

struct ComponentType {
  std::string name;       // "Pipe"
  std::string summary;    // one line
  std::string equations;  // model, sign convention, reference (Markdown)
  std::vector<PortSpec> ports;
  std::vector<ParamSpec> params;
  ComponentFactory create;  // returns nullptr after reporting through ctx.error
};

// Declares a component type once: its ports and typed parameters (each
// declaration returns the handle the factory reads it with), the equations
// text (the file's raw-string constant, shown in docs/components.md) and the
// factory:
//   TypeDecl t("Volume", "Fluid volume: compliance V/beta to tank", kEquations);
//   t.port("a", Domain::Hydraulic, "the node whose fluid is compressed");
//   const Param<double> volume = t.real("volume", "m^3", "Fluid volume V").greater_than(0);
//   return t.done([=](ComponentContext& ctx) { ... ctx.params()[volume] ... });
class TypeDecl {
 public:
  TypeDecl(std::string name, std::string summary, std::string equations);
  TypeDecl& port(std::string name, Domain domain, std::string doc);
  ParamList::Builder<double> real(std::string name, std::string unit, std::string doc) {
    return params_.real(std::move(name), std::move(unit), std::move(doc));
  }
  ParamList::Builder<long> integer(std::string name, std::string doc) {
    return params_.integer(std::move(name), std::move(doc));
  }
  ParamList::Builder<std::string> choice(std::string name, std::vector<std::string> choices,
                                         std::string doc) {
    return params_.choice(std::move(name), std::move(choices), std::move(doc));
  }
  ComponentType done(ComponentFactory create);

 private:
  ComponentType type_;
  ParamList params_;
};

class Registry {
 public:
  // Throws std::logic_error on a duplicate type name (a developer error).
  void add(ComponentType type);
  const ComponentType* find(const std::string& name) const;
  std::vector<std::string> names() const;  // sorted
  const std::map<std::string, ComponentType>& types() const { return types_; }

 private:
  std::map<std::string, ComponentType> types_;
};

}  // namespace hydronet
