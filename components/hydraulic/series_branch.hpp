// Shared stamp of a series element between ports a and b with
//   p_a - p_b = (R + s L) q,   q [m^3 s^-1] the flow from a to b (into port a).
// Written in modified-nodal form with q as an unknown, so R = 0 and L = 0 (an
// ideal connection) are exact and regular, and the stamp is G + sC:
//   row a: +q    row b: -q    row q: p_a - p_b - R q - s L q = 0
// Valve, Orifice and Inertance are this element with different parameters.
#pragma once

#include <hydronet/network/component.hpp>

namespace hydronet {

class SeriesBranch : public LumpedComponent {
 public:
  SeriesBranch(std::string type, std::string name, double resistance, double inertance)
      : LumpedComponent(std::move(type), std::move(name)), r_(resistance), l_(inertance) {}
  double resistance() const { return r_; }  // R [kg s^-1 m^-4] = [Pa s m^-3]
  double inertance() const { return l_; }   // L [kg m^-4] = [Pa s^2 m^-3]

  void setup(SetupContext& ctx) override {
    const int a = ctx.port(0), b = ctx.port(1);
    q_ = ctx.add_unknown("q", UnknownKind::Flow);
    e_aq_ = ctx.entry(a, q_);
    e_bq_ = ctx.entry(b, q_);
    e_qa_ = ctx.entry(q_, a);
    e_qb_ = ctx.entry(q_, b);
    e_qq_ = ctx.entry(q_, q_);
  }
  bool stamp_gc(GCStamp& out) const override {
    out.g(e_aq_, 1.0);
    out.g(e_bq_, -1.0);
    out.g(e_qa_, 1.0);
    out.g(e_qb_, -1.0);
    out.g(e_qq_, -r_);
    out.c(e_qq_, -l_);
    return true;
  }

 private:
  double r_, l_;
  int q_ = -1, e_aq_ = -1, e_bq_ = -1, e_qa_ = -1, e_qb_ = -1, e_qq_ = -1;
};

}  // namespace hydronet
