// Volume — a trapped fluid volume (hydraulic capacitance) at node a.
//
//    a o---||--- tank       q_a = s (V / beta) p_a
//
// V [m^3]; beta [Pa] is the component's bulk_modulus if given, else the
// fluid's effective bulk modulus (with entrained air).
#include <hydronet/components/hydraulic/hydraulic.hpp>

namespace hydronet {

namespace {
class Volume final : public LumpedComponent {
 public:
  Volume(std::string name, double compliance) : LumpedComponent("Volume", std::move(name)), c_(compliance) {}
  void setup(SetupContext& ctx) override { e_ = ctx.entry(ctx.port(0), ctx.port(0)); }
  bool stamp_gc(GCStamp& out) const override {
    out.c(e_, c_);
    return true;
  }
  Topology topology() const override { return {true, c_ > 0.0}; }

 private:
  double c_;  // V / beta [m^3 Pa^-1]
  int e_ = -1;
};
}  // namespace

ComponentType volume_type() {
  ComponentType t;
  t.name = "Volume";
  t.summary = "Fluid volume: compliance V/beta to tank";
  t.equations =
      "q_a = s (V/beta) p_a; beta = bulk_modulus if given, else the fluid's effective "
      "bulk modulus.";
  t.ports = {{"a", Domain::Hydraulic, "the node whose fluid is compressed"}};
  t.params = {
      ParamSpec::real("volume", "m^3", "Fluid volume V").greater_than(0),
      ParamSpec::real("bulk_modulus", "Pa", "Bulk modulus (default: the fluid's effective value)")
          .optional()
          .greater_than(0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    const double beta =
        p.given("bulk_modulus") ? p.real("bulk_modulus") : ctx.fluid().effective_bulk_modulus();
    const double c = ctx.options().incompressible_limit ? 0.0 : p.real("volume") / beta;
    return std::make_unique<Volume>(ctx.name(), c);
  };
  return t;
}

}  // namespace hydronet
