// Accumulator — gas-charged (diaphragm/bladder) accumulator at node a.
//
//    a o--[R_n, L_n]--+--( gas )-- tank     Z(s) = R_n + s L_n + 1/(s C)
//
// Capacity (Ding et al. 2016, sec. 5.2, physical sign; the paper prints -C):
//   C = P_P V_P / (gamma P_W^2)        [m^3 Pa^-1]   gas_law "paper"
// i.e. the isothermal mean gas volume V_W = P_P V_P / P_W with the polytropic
// derivative dV/dp = V_W/(gamma P_W). The exact polytropic alternative
//   V_W = V_P (P_P/P_W)^(1/gamma),   C = V_W / (gamma P_W)   gas_law "polytropic".
// Checks: P_P = 1 MPa, V_P = 3 L, gamma = 1.4 gives C = 2.1429e-9 m^3/Pa at
// P_W = 1 MPa and 5.357e-10 m^3/Pa at P_W = 2 MPa (the paper's Fig. 7).
// Pressures are the gas pressures the paper uses. P_W < P_P is refused: the
// diaphragm sits on its stop and the gas is not in the circuit.
// Optional neck: loss R_n [kg s^-1 m^-4] and inertance L_n [kg m^-4] in series.
#include <cmath>

#include <hydronet/components/hydraulic/hydraulic.hpp>

namespace hydronet {

namespace {
class Accumulator final : public LumpedComponent {
 public:
  Accumulator(std::string name, double capacity, double neck_r, double neck_l)
      : LumpedComponent("Accumulator", std::move(name)), c_(capacity), r_(neck_r), l_(neck_l) {}
  bool has_neck() const { return r_ > 0.0 || l_ > 0.0; }
  void setup(SetupContext& ctx) override {
    const int a = ctx.port(0);
    if (!has_neck()) {
      e_gas_ = ctx.entry(a, a);
      return;
    }
    // Gas node g behind the neck branch q (a -> g).
    const int g = ctx.add_unknown("gas", UnknownKind::Pressure);
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_gas_ = ctx.entry(g, g);
    e_aq_ = ctx.entry(a, q);
    e_gq_ = ctx.entry(g, q);
    e_qa_ = ctx.entry(q, a);
    e_qg_ = ctx.entry(q, g);
    e_qq_ = ctx.entry(q, q);
  }
  bool stamp_gc(GCStamp& out) const override {
    out.c(e_gas_, c_);
    if (has_neck()) {
      out.g(e_aq_, 1.0);
      out.g(e_gq_, -1.0);
      out.g(e_qa_, 1.0);
      out.g(e_qg_, -1.0);
      out.g(e_qq_, -r_);
      out.c(e_qq_, -l_);
    }
    return true;
  }
  Topology topology() const override { return {true, true}; }

 private:
  double c_, r_, l_;
  int e_gas_ = -1, e_aq_ = -1, e_gq_ = -1, e_qa_ = -1, e_qg_ = -1, e_qq_ = -1;
};
}  // namespace

double accumulator_capacity(double precharge_pressure, double precharge_volume, double working_pressure,
                            double polytropic_index, bool polytropic_law) {
  if (polytropic_law) {
    const double vw =
        precharge_volume * std::pow(precharge_pressure / working_pressure, 1.0 / polytropic_index);
    return vw / (polytropic_index * working_pressure);
  }
  return precharge_pressure * precharge_volume / (polytropic_index * working_pressure * working_pressure);
}

ComponentType accumulator_type() {
  ComponentType t;
  t.name = "Accumulator";
  t.summary = "Gas accumulator: Z = R_n + s L_n + 1/(sC), C = P_P V_P/(gamma P_W^2)";
  t.equations =
      "C = P_P V_P / (gamma P_W^2) (gas_law \"paper\", Ding et al. 2016 sec. 5.2, physical sign) "
      "or C = V_P (P_P/P_W)^(1/gamma) / (gamma P_W) (gas_law \"polytropic\"); impedance "
      "1/(sC) behind an optional neck R_n + s L_n. working_pressure < precharge_pressure is an "
      "error.";
  t.ports = {{"a", Domain::Hydraulic, "fluid port"}};
  t.params = {
      ParamSpec::real("precharge_pressure", "Pa", "Gas precharge pressure P_P").greater_than(0),
      ParamSpec::real("precharge_volume", "m^3", "Gas volume at precharge V_P").greater_than(0),
      ParamSpec::real("working_pressure", "Pa", "Working (mean) pressure P_W").greater_than(0),
      ParamSpec::real("polytropic_index", "1", "Gas polytropic index gamma")
          .with_default(1.4)
          .at_least(1)
          .at_most(2),
      ParamSpec::choice("gas_law", {"paper", "polytropic"},
                        "Mean gas volume: isothermal (the paper) or polytropic")
          .with_default("paper"),
      ParamSpec::real("neck_loss_coefficient", "kg s^-1 m^-4", "Neck loss R_n").with_default(0.0).at_least(0),
      ParamSpec::real("neck_inertance", "kg m^-4", "Neck inertance L_n").with_default(0.0).at_least(0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    if (p.real("working_pressure") < p.real("precharge_pressure")) {
      ctx.error("working_pressure",
                p.show("working_pressure") + " violates working_pressure >= precharge_pressure (" +
                    p.show("precharge_pressure") +
                    "): below its precharge the diaphragm sits on its stop and the gas is cut off");
      return nullptr;
    }
    const double c = accumulator_capacity(p.real("precharge_pressure"), p.real("precharge_volume"),
                                          p.real("working_pressure"), p.real("polytropic_index"),
                                          p.choice("gas_law") == "polytropic");
    return std::make_unique<Accumulator>(ctx.name(), c,
                                         ctx.options().lossless ? 0.0 : p.real("neck_loss_coefficient"),
                                         p.real("neck_inertance"));
  };
  return t;
}

}  // namespace hydronet
