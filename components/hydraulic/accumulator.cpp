// Accumulator — gas-charged (diaphragm/bladder) accumulator at node a. Model
// and signs: kEquations below (also docs/components.md); the capacity is
// accumulator_capacity (core/network/fluid.hpp), shared with the analyses.
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o--[R_n, L_n]--+--( gas )-- tank     Z(s) = R_n + s L_n + 1/(s C)

Capacity (Ding et al. 2016, sec. 5.2, physical sign; the paper prints -C):
  C = P_P V_P / (gamma P_W^2)        [m^3 Pa^-1]   gas_law "paper"
i.e. the isothermal mean gas volume V_W = P_P V_P / P_W with the polytropic
derivative dV/dp = V_W/(gamma P_W). The exact polytropic alternative
  V_W = V_P (P_P/P_W)^(1/gamma),   C = V_W / (gamma P_W)   gas_law "polytropic".
Checks: P_P = 1 MPa, V_P = 3 L, gamma = 1.4 gives C = 2.1429e-9 m^3/Pa at
P_W = 1 MPa and 5.357e-10 m^3/Pa at P_W = 2 MPa (the paper's Fig. 7).
Pressures are the gas pressures the paper uses. P_W < P_P is an error: the
diaphragm sits on its stop and the gas is not in the circuit.
Optional neck: loss R_n [kg s^-1 m^-4] and inertance L_n [kg m^-4] in series.
)";

class Accumulator final : public LumpedComponent {
 public:
  Accumulator(std::string name, double capacity, double neck_r, double neck_l, const GasCharge& charge)
      : LumpedComponent("Accumulator", std::move(name)),
        c_(capacity),
        r_(neck_r),
        l_(neck_l),
        charge_(charge) {}
  bool has_neck() const { return r_ > 0.0 || l_ > 0.0; }
  void setup(SetupContext& ctx) override {
    const int a = ctx.port(0);
    if (!has_neck()) {
      e_.reserve(ctx, {a, kGround, kGround}, {{kA, kA}});
      gas_ = kA;
      return;
    }
    // Gas node g behind the neck branch q (a -> g).
    const int g = ctx.add_unknown("gas", UnknownKind::Pressure);
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {a, g, q}, {{kG, kG}, {kA, kQ}, {kG, kQ}, {kQ, kA}, {kQ, kG}, {kQ, kQ}});
    gas_ = kG;
  }
  bool stamp_gc(GCStamp& out) const override {
    out.c(e_(gas_, gas_), c_);
    if (has_neck()) {
      stamp_series_branch(out, e_, r_, l_);  // the neck: a -> gas node, flow q
    }
    return true;
  }
  Topology topology() const override { return {true, true}; }
  std::optional<GasCharge> gas_charge() const override { return charge_; }

 private:
  enum : std::size_t { kA, kG, kQ };  // local unknowns: port a, gas node, neck flow
  double c_, r_, l_;
  GasCharge charge_;
  std::size_t gas_ = kA;  // the node the gas compliance sits on (a without a neck)
  LocalEntries<3> e_;
};

}  // namespace

ComponentType accumulator_type() {
  TypeDecl t("Accumulator", "Gas accumulator: Z = R_n + s L_n + 1/(sC), C = P_P V_P/(gamma P_W^2)",
             kEquations);
  t.port("a", Domain::Hydraulic, "fluid port");
  const Param<double> pp = t.real("precharge_pressure", "Pa", "Gas precharge pressure P_P (absolute)")
                               .greater_than(0)
                               .typical(1e5, 5e7);
  const Param<double> vp =
      t.real("precharge_volume", "m^3", "Gas volume at precharge V_P").greater_than(0).typical(1e-5, 0.1);
  const Param<double> pw = t.real("working_pressure", "Pa", "Working (mean) pressure P_W (absolute)")
                               .greater_than(0)
                               .typical(1e5, 5e7);
  const Param<double> gamma =
      t.real("polytropic_index", "1", "Gas polytropic index gamma").with_default(1.4).at_least(1).at_most(2);
  const Param<std::string> gas_law =
      t.choice("gas_law", {"paper", "polytropic"}, "Mean gas volume: isothermal (the paper) or polytropic")
          .with_default("paper");
  const Param<double> neck_r =
      t.real("neck_loss_coefficient", "kg s^-1 m^-4", "Neck loss R_n").with_default(0.0).at_least(0);
  const Param<double> neck_l =
      t.real("neck_inertance", "kg m^-4", "Neck inertance L_n").with_default(0.0).at_least(0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    if (p[pw] < p[pp]) {
      ctx.error(pw, p.show(pw) + " violates " + pw.name() + " >= " + pp.name() + " (" + p.show(pp) +
                        "): below its precharge the diaphragm sits on its stop and the gas is cut off");
      return nullptr;
    }
    const double c = accumulator_capacity(p[pp], p[vp], p[pw], p[gamma], p[gas_law] == "polytropic");
    if (!ctx.check_derived("capacity C", c, {vp.name(), pp.name(), pw.name(), gamma.name()})) return nullptr;
    const GasCharge charge{0, p[pp], p[vp], p[pw], p[gamma], p[gas_law] == "polytropic"};
    return std::make_unique<Accumulator>(ctx.name(), c, ctx.options().lossless ? 0.0 : p[neck_r], p[neck_l],
                                         charge);
  });
}

}  // namespace hydronet
