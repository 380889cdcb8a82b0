// Orifice — sharp-edged orifice: the turbulent square law with a laminar
// region near zero flow, linearised about its operating point for the
// frequency domain and followed exactly by a nonlinear transient. Model and
// signs: kEquations below (also docs/components.md and docs/transient.md).
#include <cmath>
#include <string>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---|>|<---o b     q = C_d A sqrt(2 |dp| / rho) sgn(dp)   (turbulent law)

Written as the branch law dp = p_a - p_b = h(q), q from a to b, k = rho/(2 (C_d A)^2):
  h(q) = k q |q|                           for |q| >= q_t
  h(q) = k (q_t q / 2 + q^3 / (2 q_t))     for |q| <  q_t   (laminar region)
with q_t = C_d A sqrt(2 dp_t / rho) from the transition pressure drop dp_t:
h and h' are continuous at q_t, and near zero the law is laminar (linear)
with R_lam = h'(0) = k q_t / 2. dp_t = 0 (default) is the pure square law,
still regular since q is an unknown of the branch (Merritt 1967, sec. 3.3).
Small-signal resistance at the operating flow q0 (or pressure drop dp0):
  R = h'(q0) = rho |q0| / (C_d^2 A^2) = 2 dp0 / q0   when |q0| >= q_t,
with q0 from h(q0) = dp0 when dp0 is given. Give exactly one of
operating_flow, operating_pressure_drop. q0 = 0 with dp_t = 0 gives R = 0:
the square law has zero slope at rest (standard small-signal result).
The operating flow runs from a to b (the sign of operating_flow is ignored).
)";

// The branch law h(q) [Pa] and its slope h'(q) [Pa s m^-3].
struct SquareLaw {
  double k;    // rho / (2 (C_d A)^2) [kg m^-7]
  double q_t;  // laminar-turbulent transition flow [m^3 s^-1], 0: none
  double dp(double q, double* slope) const {
    const double aq = std::fabs(q);
    if (aq >= q_t) {
      *slope = 2.0 * k * aq;
      return k * q * aq;
    }
    *slope = k * (0.5 * q_t + 1.5 * q * q / q_t);
    return k * (0.5 * q_t * q + 0.5 * q * q * q / q_t);
  }
  // The flow q >= 0 with h(q) = dp >= 0.
  double flow(double dp) const {
    if (dp >= k * q_t * q_t) return std::sqrt(dp / k);
    double q = q_t, slope = 0;  // Newton from the right of the root: h is convex on [0, q_t]
    for (int i = 0; i < 60; ++i) {
      const double step = (this->dp(q, &slope) - dp) / slope;
      q -= step;
      if (std::fabs(step) <= 1e-15 * q_t) break;
    }
    return q;
  }
};

class Orifice final : public LumpedComponent {
 public:
  Orifice(std::string name, SquareLaw law, double q0)
      : LumpedComponent("Orifice", std::move(name)), law_(law), q0_(q0) {
    double slope = 0;
    dp0_ = law_.dp(q0_, &slope);
    r_ = slope;
  }
  void setup(SetupContext& ctx) override {
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {ctx.port(0), ctx.port(1), q}, {{kA, kQ}, {kB, kQ}, {kQ, kA}, {kQ, kB}, {kQ, kQ}});
  }
  bool stamp_gc(GCStamp& out) const override {
    stamp_series_branch(out, e_, r_, 0.0);
    return true;
  }
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(kA), e_.unknown(kB), true, r_, 0.0});
    return true;
  }
  bool has_law() const override { return true; }
  // Rows a, b: +q, -q; row q: p_a - p_b - (h(q0 + q) - h(q0)) (deviations).
  bool law_residual(const LawState& s, LawResidual& out, std::string* failure) const override {
    (void)failure;
    const double q = s.u(e_.unknown(kQ));
    double slope = 0;
    out.add(e_.unknown(kA), q);
    out.add(e_.unknown(kB), -q);
    out.add(e_.unknown(kQ), s.u(e_.unknown(kA)) - s.u(e_.unknown(kB)) - (law_.dp(q0_ + q, &slope) - dp0_));
    return true;
  }
  void law_jacobian(const LawState& s, GCStamp& out) const override {
    double slope = 0;
    law_.dp(q0_ + s.u(e_.unknown(kQ)), &slope);
    stamp_series_branch(out, e_, slope, 0.0);
  }

 private:
  enum : std::size_t { kA, kB, kQ };  // local unknowns: ports a, b, then the flow q
  SquareLaw law_;
  double q0_, dp0_ = 0, r_ = 0;  // operating flow [m^3 s^-1], h(q0) [Pa], h'(q0)
  LocalEntries<3> e_;
};

}  // namespace

ComponentType orifice_type() {
  TypeDecl t("Orifice", "Turbulent orifice (laminar near zero flow), linearised at an operating flow or drop",
             kEquations);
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
  const Param<double> transition =
      t.real("transition_pressure_drop", "Pa", "Laminar-turbulent transition drop dp_t (0: pure square law)")
          .with_default(0.0)
          .at_least(0);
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
    const SquareLaw law{rho / (2.0 * cda * cda), cda * std::sqrt(2.0 * p[transition] / rho)};
    const std::vector<std::string> from{area.name(), cd.name(), by_flow ? flow.name() : drop.name()};
    if (!ctx.check_derived("C_d A", cda, from) || !ctx.check_derived("k = rho/(2 (C_d A)^2)", law.k, from))
      return nullptr;
    const double q0 = by_flow ? std::abs(p[flow]) : law.flow(p[drop]);
    double r = 0;
    law.dp(q0, &r);
    if (!ctx.check_derived("operating flow q0", q0, from, false) ||
        !ctx.check_derived("resistance h'(q0)", r, from, false))
      return nullptr;
    if (ctx.options().lossless) return std::make_unique<SeriesBranch>("Orifice", ctx.name(), 0.0, 0.0);
    return std::make_unique<Orifice>(ctx.name(), law, q0);
  });
}

}  // namespace hydronet
