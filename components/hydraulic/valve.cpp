// Valve — linear damper valve between ports a and b.
//
//    a o---[ R ]---o b        p_a - p_b = R q,  q from a to b [m^3 s^-1]
//
// R is the loss coefficient [kg s^-1 m^-4] (= Pa s m^-3). The paper's direction
// damper valves (DDV, R_T and R_B at the cylinder ports) and roll damper valve
// (RDV, R_A) are Valves (Ding et al. 2016, sec. 2.2). R = 0 is an ideal
// connection (the paper sweeps R_A from 0). A valve on a cylinder chamber of
// area S acts as a strut damper c = R S^2.
#include <hydronet/components/hydraulic/hydraulic.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>

namespace hydronet {

ComponentType valve_type() {
  ComponentType t;
  t.name = "Valve";
  t.summary = "Linear damper valve: p_a - p_b = R q";
  t.equations =
      "p_a - p_b = R q, q the flow from a to b. Admittance 1/R; R = 0 is an ideal connection "
      "(stamped as a constraint, so it is exact). The paper's DDV and RDV.";
  t.ports = {{"a", Domain::Hydraulic, "inlet side"}, {"b", Domain::Hydraulic, "outlet side"}};
  t.params = {
      ParamSpec::real("loss_coefficient", "kg s^-1 m^-4", "Linear loss coefficient R (0: ideal connection)")
          .at_least(0)};
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double r = ctx.options().lossless ? 0.0 : ctx.params().real("loss_coefficient");
    return std::make_unique<SeriesBranch>("Valve", ctx.name(), r, 0.0);
  };
  return t;
}

}  // namespace hydronet
