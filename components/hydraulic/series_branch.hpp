// Shared stamp of a series element between ports a and b with
//   p_a - p_b = (R + s L) q,   q [m^3 s^-1] the flow from a to b (into port a).
// Written in modified-nodal form with q as an unknown, so R = 0 and L = 0 (an
// ideal connection) are exact and regular, and the stamp is G + sC:
//   row a: +q    row b: -q    row q: p_a - p_b - R q - s L q = 0
// Valve, Orifice and Inertance are this element with different parameters.
#pragma once

#include <hydronet/network/component.hpp>

namespace hydronet {

// The series-branch stamp over local unknowns (0, 1, 2) = (a, b, q) of `e`,
// whose stencil holds (a, q), (b, q), (q, a), (q, b), (q, q). Shared by
// SeriesBranch, the accumulator's neck and each lumped pipe segment.
inline void stamp_series_branch(GCStamp& out, const LocalEntries<3>& e, double r, double l) {
  out.g(e(0, 2), 1.0);
  out.g(e(1, 2), -1.0);
  out.g(e(2, 0), 1.0);
  out.g(e(2, 1), -1.0);
  out.g(e(2, 2), -r);
  out.c(e(2, 2), -l);
}

// final: a subclass with a stamp of its own would inherit two_terminal_elements.
class SeriesBranch final : public LumpedComponent {
 public:
  SeriesBranch(std::string type, std::string name, double resistance, double inertance)
      : LumpedComponent(std::move(type), std::move(name)), r_(resistance), l_(inertance) {}
  double resistance() const { return r_; }  // R [kg s^-1 m^-4] = [Pa s m^-3]
  double inertance() const { return l_; }   // L [kg m^-4] = [Pa s^2 m^-3]

  void setup(SetupContext& ctx) override {
    const int q = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {ctx.port(0), ctx.port(1), q}, {{kA, kQ}, {kB, kQ}, {kQ, kA}, {kQ, kB}, {kQ, kQ}});
  }
  bool stamp_gc(GCStamp& out) const override {
    stamp_series_branch(out, e_, r_, l_);
    return true;
  }
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(kA), e_.unknown(kB), true, r_, l_});
    return true;
  }

 private:
  enum : std::size_t { kA, kB, kQ };  // local unknowns: ports a, b, then the flow q
  double r_, l_;
  LocalEntries<3> e_;
};

}  // namespace hydronet
