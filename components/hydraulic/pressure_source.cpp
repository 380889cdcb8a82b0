// PressureSource — ideal pressure source for test rigs.
//
//    a o---(- P +)---o b        p_b - p_a = P  [Pa]
//
// Modified-nodal form with the source flow q (from a through the source to b)
// as an unknown. With sources zeroed (impedance analyses) it is a short.
#include <cmath>

#include <hydronet/components/hydraulic/hydraulic.hpp>

namespace hydronet {

namespace {
class PressureSource final : public LumpedComponent {
 public:
  PressureSource(std::string name, cplx p) : LumpedComponent("PressureSource", std::move(name)), p_(p) {}
  void setup(SetupContext& ctx) override {
    const int a = ctx.port(0), b = ctx.port(1);
    q_ = ctx.add_unknown("q", UnknownKind::Flow);
    e_aq_ = ctx.entry(a, q_);
    e_bq_ = ctx.entry(b, q_);
    e_qa_ = ctx.entry(q_, a);
    e_qb_ = ctx.entry(q_, b);
  }
  bool stamp_gc(GCStamp& out) const override {
    out.g(e_aq_, 1.0);
    out.g(e_bq_, -1.0);
    out.g(e_qa_, -1.0);
    out.g(e_qb_, 1.0);
    return true;
  }
  void stamp_source(SourceStamp& out) const override { out.add(q_, p_); }
  bool is_source() const override { return true; }
  Topology topology() const override { return {true, false}; }

 private:
  cplx p_;
  int q_ = -1, e_aq_ = -1, e_bq_ = -1, e_qa_ = -1, e_qb_ = -1;
};
}  // namespace

ComponentType pressure_source_type() {
  ComponentType t;
  t.name = "PressureSource";
  t.summary = "Ideal pressure source (test rigs): p_b - p_a = P";
  t.equations = "p_b - p_a = P = pressure e^(j phase). A short when sources are zeroed.";
  t.ports = {{"a", Domain::Hydraulic, "low side (often tank)"}, {"b", Domain::Hydraulic, "high side"}};
  t.params = {
      ParamSpec::real("pressure", "Pa", "Pressure amplitude P"),
      ParamSpec::real("phase_deg", "deg", "Phase of the pressure phasor").with_default(0.0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double ph = ctx.params().real("phase_deg") * M_PI / 180.0;
    return std::make_unique<PressureSource>(ctx.name(), std::polar(ctx.params().real("pressure"), ph));
  };
  return t;
}

}  // namespace hydronet
