// Inertance — fluid inertia between ports a and b.
//
//    a o---[ L ]---o b        p_a - p_b = s L q,  q from a to b [m^3 s^-1]
//
// L [kg m^-4]: a slug of fluid of length l in area A has L = rho l / A.
#include <hydronet/components/hydraulic/hydraulic.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>

namespace hydronet {

ComponentType inertance_type() {
  ComponentType t;
  t.name = "Inertance";
  t.summary = "Fluid inertance: p_a - p_b = s L q";
  t.equations = "p_a - p_b = s L q, q the flow from a to b; a fluid slug has L = rho l / A.";
  t.ports = {{"a", Domain::Hydraulic, "inlet side"}, {"b", Domain::Hydraulic, "outlet side"}};
  t.params = {ParamSpec::real("inertance", "kg m^-4", "Inertance L").greater_than(0)};
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    return std::make_unique<SeriesBranch>("Inertance", ctx.name(), 0.0, ctx.params().real("inertance"));
  };
  return t;
}

}  // namespace hydronet
