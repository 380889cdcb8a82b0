// Accumulator — gas-charged (diaphragm/bladder) accumulator at node a. Model
// and signs: kEquations below (also docs/components.md); the capacity is
// accumulator_capacity (core/network/fluid.hpp), shared with the analyses.
#include <algorithm>
#include <cmath>
#include <string>

#include <hydronet/base/diagnostics.hpp>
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
Time domain (transient, model "nonlinear"): the polytropic law over the
whole stroke, p V^gamma = P_W V_W^gamma (p the absolute gas pressure, V_W
the mean gas volume of gas_law), so the flow in is C(p) p' with
C(p) = V(p)/(gamma p), exactly C at P_W. Fluid side empty: below P_P the
diaphragm rests on its stop; C(p) is tapered to 0 by a smoothstep over
[P_P (1 - 0.01), P_P] (no compliance left, no jump). Gas fully compressed:
a gas volume below V_P/20 (a 20:1 compression, beyond any diaphragm or
bladder accumulator) or an absolute pressure <= 0 is refused: the run ends
with a message naming the accumulator, the time and the gas volume.
)";

// The polytropic gas of one accumulator on the absolute gas pressure p [Pa].
struct GasLaw {
  double p_w, v_w, gamma, p_p, v_p;                // [Pa], [m^3], [1], [Pa], [m^3]
  static constexpr double kStopWidth = 0.01;       // taper below P_P, relative
  static constexpr double kMaxCompression = 20.0;  // refused below V_P / 20
  double volume(double p) const { return v_w * std::pow(p_w / p, 1.0 / gamma); }
  // C(p) = -dV/dp on the stop's taper [m^3 Pa^-1]; dC/dp in *slope.
  double compliance(double p, double* slope) const {
    const double low = p_p * (1.0 - kStopWidth);
    if (p <= low) {
      *slope = 0.0;
      return 0.0;
    }
    const double v = volume(p);
    const double c = v / (gamma * p);
    const double dc = -v * (1.0 + gamma) / (gamma * gamma * p * p);
    if (p >= p_p) {
      *slope = dc;
      return c;
    }
    const double x = (p - low) / (p_p - low);  // smoothstep 3x^2 - 2x^3
    const double w = x * x * (3.0 - 2.0 * x), dw = 6.0 * x * (1.0 - x) / (p_p - low);
    *slope = dc * w + c * dw;
    return c * w;
  }
};

class Accumulator final : public LumpedComponent {
 public:
  Accumulator(std::string name, double capacity, double neck_r, double neck_l, GasLaw gas,
              const GasCharge& charge)
      : LumpedComponent("Accumulator", std::move(name)),
        c_(capacity),
        r_(neck_r),
        l_(neck_l),
        gas_law_(gas),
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
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(gas_), kGround, false, 0.0, c_});
    if (has_neck()) out.push_back({e_.unknown(kA), e_.unknown(kG), true, r_, l_});
    return true;
  }
  std::optional<GasCharge> gas_charge() const override { return charge_; }
  bool has_law() const override { return true; }
  // Row gas: C(P_W + u_gas) u_gas'; the neck as in the linear stamp.
  bool law_residual(const LawState& s, LawResidual& out, std::string* failure) const override {
    const int gas = e_.unknown(gas_);
    const double p = gas_law_.p_w + s.u(gas);
    if (!(p > 0.0) || (p > gas_law_.p_p && gas_law_.volume(p) < gas_law_.v_p / GasLaw::kMaxCompression)) {
      if (failure)
        *failure = label() + " at t = " + format_number(s.time()) + " s: gas pressure " + format_number(p) +
                   " Pa (absolute), gas volume " +
                   (p > 0.0 ? format_number(gas_law_.volume(p)) : "undefined") + " m^3: " +
                   (p > 0.0 ? "the gas is fully compressed (below V_P/20 = " +
                                  format_number(gas_law_.v_p / GasLaw::kMaxCompression) + " m^3)"
                            : "below absolute zero");
      return false;
    }
    double slope = 0;
    out.add(gas, gas_law_.compliance(p, &slope) * s.du(gas));
    if (has_neck()) {
      const int a = e_.unknown(kA), q = e_.unknown(kQ);
      out.add(a, s.u(q));
      out.add(gas, -s.u(q));
      out.add(q, s.u(a) - s.u(gas) - r_ * s.u(q) - l_ * s.du(q));
    }
    return true;
  }
  void law_jacobian(const LawState& s, GCStamp& out) const override {
    const int gas = e_.unknown(gas_);
    double slope = 0;
    const double c = gas_law_.compliance(gas_law_.p_w + s.u(gas), &slope);
    out.c(e_(gas_, gas_), c);
    out.g(e_(gas_, gas_), slope * s.du(gas));
    if (has_neck()) stamp_series_branch(out, e_, r_, l_);
  }

 private:
  enum : std::size_t { kA, kG, kQ };  // local unknowns: port a, gas node, neck flow
  double c_, r_, l_;
  GasLaw gas_law_;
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
    const double vw = c * p[gamma] * p[pw];  // the mean gas volume of gas_law: C = V_W / (gamma P_W)
    const GasCharge charge{0, p[pp], p[vp], p[pw], p[gamma], p[gas_law] == "polytropic"};
    return std::make_unique<Accumulator>(ctx.name(), c, ctx.options().lossless ? 0.0 : p[neck_r], p[neck_l],
                                         GasLaw{p[pw], vw, p[gamma], p[pp], p[vp]}, charge);
  });
}

}  // namespace hydronet
