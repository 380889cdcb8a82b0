// Orifice — sharp-edged orifice linearised about an operating point.
//
//    a o---|>|<---o b     q = C_d A sqrt(2 dp / rho)   (turbulent law)
//
// Small-signal resistance at the operating flow q0 (or pressure drop dp0):
//   R = d(dp)/dq |q0 = rho |q0| / (C_d^2 A^2) = 2 dp0 / q0,
// with q0 = C_d A sqrt(2 dp0 / rho) when dp0 is given. q0 = 0 gives R = 0:
// the square law has zero slope at rest (standard small-signal result).
#include <cmath>

#include <hydronet/components/hydraulic/hydraulic.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>

namespace hydronet {

ComponentType orifice_type() {
  ComponentType t;
  t.name = "Orifice";
  t.summary = "Turbulent orifice linearised at an operating flow or pressure drop";
  t.equations =
      "q = C_d A sqrt(2 dp/rho) linearised: R = rho |q0| / (C_d^2 A^2); with dp0 given, "
      "q0 = C_d A sqrt(2 dp0/rho) and R = 2 dp0/q0. Give exactly one of operating_flow, "
      "operating_pressure_drop.";
  t.ports = {{"a", Domain::Hydraulic, "inlet side"}, {"b", Domain::Hydraulic, "outlet side"}};
  t.params = {
      ParamSpec::real("discharge_coefficient", "1", "Discharge coefficient C_d")
          .with_default(0.61)
          .greater_than(0)
          .at_most(1),
      ParamSpec::real("area", "m^2", "Orifice area A").greater_than(0),
      ParamSpec::real("operating_flow", "m^3 s^-1", "Operating flow q0 (sign ignored)").optional(),
      ParamSpec::real("operating_pressure_drop", "Pa", "Operating pressure drop dp0").optional().at_least(0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    const bool by_flow = p.given("operating_flow");
    const bool by_dp = p.given("operating_pressure_drop");
    if (by_flow == by_dp) {
      ctx.error("", by_flow ? "give only one of operating_flow, operating_pressure_drop (both given)"
                            : "give one of operating_flow, operating_pressure_drop");
      return nullptr;
    }
    const double cda = p.real("discharge_coefficient") * p.real("area");
    const double rho = ctx.fluid().density;
    const double q0 = by_flow ? std::abs(p.real("operating_flow"))
                              : cda * std::sqrt(2.0 * p.real("operating_pressure_drop") / rho);
    const double r = ctx.options().lossless ? 0.0 : rho * q0 / (cda * cda);
    return std::make_unique<SeriesBranch>("Orifice", ctx.name(), r, 0.0);
  };
  return t;
}

}  // namespace hydronet
