// Inertance — fluid inertia between ports a and b. Model and signs:
// kEquations below (also docs/components.md).
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---[ L ]---o b        p_a - p_b = s L q,  q from a to b [m^3 s^-1]

L [kg m^-4]: a slug of fluid of length l in area A has L = rho l / A.
)";

}  // namespace

ComponentType inertance_type() {
  TypeDecl t("Inertance", "Fluid inertance: p_a - p_b = s L q", kEquations);
  t.port("a", Domain::Hydraulic, "inlet side").port("b", Domain::Hydraulic, "outlet side");
  const Param<double> inertance = t.real("inertance", "kg m^-4", "Inertance L").greater_than(0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    return std::make_unique<SeriesBranch>("Inertance", ctx.name(), 0.0, ctx.params()[inertance]);
  });
}

}  // namespace hydronet
