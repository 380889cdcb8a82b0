// Valve — linear damper valve between ports a and b. Model and signs:
// kEquations below (also docs/components.md).
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---[ R ]---o b        p_a - p_b = R q,  q from a to b [m^3 s^-1]

R is the loss coefficient [kg s^-1 m^-4] (= Pa s m^-3); admittance 1/R. R = 0
is an ideal connection (stamped as a constraint, so it is exact; the paper
sweeps R_A from 0). The paper's direction damper valves (DDV, R_T and R_B at
the cylinder ports) and roll damper valve (RDV, R_A) are Valves (Ding et al.
2016, sec. 2.2). A valve on a cylinder chamber of area S acts as a strut
damper c = R S^2.
)";

}  // namespace

ComponentType valve_type() {
  TypeDecl t("Valve", "Linear damper valve: p_a - p_b = R q", kEquations);
  t.port("a", Domain::Hydraulic, "inlet side").port("b", Domain::Hydraulic, "outlet side");
  const Param<double> loss =
      t.real("loss_coefficient", "kg s^-1 m^-4", "Linear loss coefficient R (0: ideal connection)")
          .at_least(0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double r = ctx.options().lossless ? 0.0 : ctx.params()[loss];
    return std::make_unique<SeriesBranch>("Valve", ctx.name(), r, 0.0);
  });
}

}  // namespace hydronet
