// CheckValve — a non-return valve a -> b that cracks open at a pressure drop.
// Model and signs: kEquations below (also docs/components.md, docs/transient.md).
#include <hydronet/components/hydraulic/pressure_valve.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---|>|---o b     q = G_l dp + ramp(dp - p_c) / R_o,   dp = p_a - p_b

Closed (q = G_l dp, a leakage, 0 by default) below the cracking pressure p_c;
opens smoothly over the opening range w, ramp(e) = e^2/(2w) for 0 < e < w,
then flows with the open loss R_o: dq/d(dp) = 1/R_o beyond p_c + w (q and
its slope continuous). Reverse flow is blocked (up to the leakage).
Frequency domain: the conductance dq/d(dp) at operating_pressure_drop dp0
(default 0: closed, the leakage only). Transient (model "nonlinear"): the
law above. Flow q from a to b.
)";

}  // namespace

ComponentType check_valve_type() {
  TypeDecl t("CheckValve", "Non-return valve: opens smoothly above a cracking pressure", kEquations);
  t.port("a", Domain::Hydraulic, "inlet side").port("b", Domain::Hydraulic, "outlet side");
  const Param<double> threshold =
      t.real("cracking_pressure", "Pa", "Cracking pressure drop p_c").at_least(0).typical(1e3, 1e7);
  const Param<double> gradient =
      t.real("open_loss_coefficient", "kg s^-1 m^-4", "Loss R_o when open (d dp / dq)").greater_than(0);
  const OpeningParams d = declare_opening(t, threshold, gradient);
  return t.done([d](ComponentContext& ctx) { return make_pressure_valve("CheckValve", d, ctx); });
}

}  // namespace hydronet
