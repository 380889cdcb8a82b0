// ReliefValve — a pressure relief valve a -> b (usually b = tank) that opens
// at its set pressure. Model and signs: kEquations below (also
// docs/components.md, docs/transient.md).
#include <hydronet/components/hydraulic/pressure_valve.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---[/\/ p_s]---o b     q = G_l dp + ramp(dp - p_s) / K,   dp = p_a - p_b

Closed (q = G_l dp) below the set pressure p_s; opens smoothly over the
opening range w, ramp(e) = e^2/(2w) for 0 < e < w, then holds the pressure
with the pressure-flow gradient K = d(dp)/dq [Pa s m^-3] (the override: dp
= p_s + w/2 + K q when fully open, without leakage). Frequency domain: the
conductance dq/d(dp) at operating_pressure_drop dp0 (default 0: closed).
Transient (model "nonlinear"): the law above. Flow q from a to b.
)";

}  // namespace

ComponentType relief_valve_type() {
  TypeDecl t("ReliefValve", "Relief valve: opens smoothly at its set pressure, then a pressure-flow gradient",
             kEquations);
  t.port("a", Domain::Hydraulic, "protected side")
      .port("b", Domain::Hydraulic, "discharge side (often tank)");
  const Param<double> threshold =
      t.real("set_pressure", "Pa", "Set (cracking) pressure drop p_s").greater_than(0).typical(1e5, 5e7);
  const Param<double> gradient =
      t.real("pressure_flow_gradient", "Pa s m^-3", "Override K = d(dp)/dq when open").greater_than(0);
  const OpeningParams d = declare_opening(t, threshold, gradient);
  return t.done([d](ComponentContext& ctx) { return make_pressure_valve("ReliefValve", d, ctx); });
}

}  // namespace hydronet
