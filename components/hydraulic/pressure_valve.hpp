// Shared law of the pressure-operated valves (CheckValve, ReliefValve): a
// branch a -> b whose flow opens smoothly beyond a threshold pressure drop,
//   q = Q(dp) = G_l dp + G_o ramp(dp - p_c),   dp = p_a - p_b [Pa],
//   ramp(e) = 0 (e <= 0), e^2 / (2 w) (0 < e < w), e - w/2 (e >= w),
// p_c the cracking (set) pressure, w the opening range [Pa] over which the
// slope grows from G_l to G_l + G_o (so Q and Q' are continuous), G_o the
// fully open pressure-flow gradient [m^3 s^-1 Pa^-1] and G_l a leakage.
// Written with the flow q as the branch's unknown:
//   row a: +q    row b: -q    row q: Q(dp) - q = 0,
// and linearised at a declared operating pressure drop dp0: G = Q'(dp0).
#pragma once

#include <memory>
#include <string>

#include <hydronet/network/component.hpp>
#include <hydronet/network/registry.hpp>

namespace hydronet {

struct OpeningLaw {
  double cracking;  // p_c [Pa]
  double range;     // w [Pa], > 0
  double open;      // G_o [m^3 s^-1 Pa^-1]
  double leak;      // G_l [m^3 s^-1 Pa^-1]
  double flow(double dp, double* slope) const {
    const double e = dp - cracking;
    double ramp = 0, dramp = 0;
    if (e >= range) {
      ramp = e - 0.5 * range;
      dramp = 1.0;
    } else if (e > 0) {
      ramp = 0.5 * e * e / range;
      dramp = e / range;
    }
    *slope = leak + open * dramp;
    return leak * dp + open * ramp;
  }
};

class PressureValve final : public LumpedComponent {
 public:
  PressureValve(std::string type, std::string name, OpeningLaw law, double dp0)
      : LumpedComponent(std::move(type), std::move(name)), law_(law), dp0_(dp0) {
    q0_ = law_.flow(dp0_, &g0_);
  }
  void setup(SetupContext& ctx) override {
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {ctx.port(0), ctx.port(1), q}, {{kA, kQ}, {kB, kQ}, {kQ, kA}, {kQ, kB}, {kQ, kQ}});
  }
  bool stamp_gc(GCStamp& out) const override {
    stamp_rows(out, g0_);
    return true;
  }
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(kA), e_.unknown(kB), false, g0_, 0.0});
    return true;
  }
  bool has_law() const override { return true; }
  bool law_residual(const LawState& s, LawResidual& out, std::string* failure) const override {
    (void)failure;
    const double q = s.u(e_.unknown(kQ));
    double slope = 0;
    const double dp = s.u(e_.unknown(kA)) - s.u(e_.unknown(kB));
    out.add(e_.unknown(kA), q);
    out.add(e_.unknown(kB), -q);
    out.add(e_.unknown(kQ), law_.flow(dp0_ + dp, &slope) - q0_ - q);
    return true;
  }
  void law_jacobian(const LawState& s, GCStamp& out) const override {
    double slope = 0;
    law_.flow(dp0_ + s.u(e_.unknown(kA)) - s.u(e_.unknown(kB)), &slope);
    stamp_rows(out, slope);
  }

 private:
  enum : std::size_t { kA, kB, kQ };  // local unknowns: ports a, b, then the flow q
  void stamp_rows(GCStamp& out, double g) const {
    out.g(e_(kA, kQ), 1.0);
    out.g(e_(kB, kQ), -1.0);
    out.g(e_(kQ, kA), g);
    out.g(e_(kQ, kB), -g);
    out.g(e_(kQ, kQ), -1.0);
  }
  OpeningLaw law_;
  double dp0_, q0_ = 0, g0_ = 0;  // operating drop [Pa], Q(dp0), Q'(dp0)
  LocalEntries<3> e_;
};

// The declarations both valves share, after each valve's own threshold p_c
// [Pa] and open gradient d(dp)/dq [Pa s m^-3] (declared first, in that
// order): the opening range, the leakage and the operating drop; and the
// factory.
struct OpeningParams {
  Param<double> threshold, gradient, range, leak, drop;
};

inline OpeningParams declare_opening(TypeDecl& t, Param<double> threshold, Param<double> gradient) {
  OpeningParams d{std::move(threshold), std::move(gradient), {}, {}, {}};
  d.range = t.real("opening_range", "Pa", "Pressure range w over which it opens")
                .with_default(1e4)
                .greater_than(0)
                .typical(1e2, 1e7);
  d.leak = t.real("leakage_conductance", "m^3 s^-1 Pa^-1", "Leakage G_l when closed")
               .with_default(0.0)
               .at_least(0);
  d.drop = t.real("operating_pressure_drop", "Pa", "Operating drop dp0 (linearisation)").with_default(0.0);
  return d;
}

inline std::unique_ptr<Component> make_pressure_valve(const std::string& type, const OpeningParams& d,
                                                      ComponentContext& ctx) {
  const ParamValues& p = ctx.params();
  if (!ctx.check_derived("open conductance dq/d(dp)", 1.0 / p[d.gradient], {d.gradient.name()}))
    return nullptr;
  const OpeningLaw law{p[d.threshold], p[d.range], 1.0 / p[d.gradient], p[d.leak]};
  return std::make_unique<PressureValve>(type, ctx.name(), law, p[d.drop]);
}

}  // namespace hydronet
