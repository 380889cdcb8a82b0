// Orifice — sharp-edged orifice linearised about an operating point. Model and
// signs: kEquations below (also docs/components.md).
#include <cmath>

#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---|>|<---o b     q = C_d A sqrt(2 dp / rho)   (turbulent law)

Small-signal resistance at the operating flow q0 (or pressure drop dp0):
  R = d(dp)/dq |q0 = rho |q0| / (C_d^2 A^2) = 2 dp0 / q0,
with q0 = C_d A sqrt(2 dp0 / rho) when dp0 is given. Give exactly one of
operating_flow, operating_pressure_drop. q0 = 0 gives R = 0: the square law
has zero slope at rest (standard small-signal result).
)";

}  // namespace

ComponentType orifice_type() {
  TypeDecl t("Orifice", "Turbulent orifice linearised at an operating flow or pressure drop", kEquations);
  t.port("a", Domain::Hydraulic, "inlet side").port("b", Domain::Hydraulic, "outlet side");
  const Param<double> cd = t.real("discharge_coefficient", "1", "Discharge coefficient C_d")
                               .with_default(0.61)
                               .greater_than(0)
                               .at_most(1);
  const Param<double> area = t.real("area", "m^2", "Orifice area A").greater_than(0).typical(1e-8, 1e-2);
  const Param<double> flow =
      t.real("operating_flow", "m^3 s^-1", "Operating flow q0 (sign ignored)").optional();
  const Param<double> drop =
      t.real("operating_pressure_drop", "Pa", "Operating pressure drop dp0").optional().at_least(0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    const bool by_flow = p.given(flow);
    const bool by_dp = p.given(drop);
    if (by_flow == by_dp) {
      ctx.error("", "give " + std::string(by_flow ? "only one" : "one") + " of " + flow.name() + ", " +
                        drop.name() + (by_flow ? " (both given)" : ""));
      return nullptr;
    }
    const double cda = p[cd] * p[area];
    const double rho = ctx.fluid().density;
    const double q0 = by_flow ? std::abs(p[flow]) : cda * std::sqrt(2.0 * p[drop] / rho);
    const double r = ctx.options().lossless ? 0.0 : rho * q0 / (cda * cda);
    const std::vector<std::string> from{area.name(), cd.name(), by_flow ? flow.name() : drop.name()};
    if (!ctx.check_derived("C_d A", cda, from) || !ctx.check_derived("operating flow q0", q0, from, false) ||
        !ctx.check_derived("resistance rho |q0|/(C_d A)^2", r, from, false))
      return nullptr;
    return std::make_unique<SeriesBranch>("Orifice", ctx.name(), r, 0.0);
  });
}

}  // namespace hydronet
