// Volume — a trapped fluid volume (hydraulic capacitance) at node a. Model and
// signs: kEquations below (also docs/components.md).
#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---||--- tank       q_a = s (V / beta) p_a

V [m^3]; beta [Pa] is the component's bulk_modulus if given, else the
fluid's effective bulk modulus (with entrained air). rigid_fluid: no compliance.
)";

class Volume final : public LumpedComponent {
 public:
  Volume(std::string name, double compliance) : LumpedComponent("Volume", std::move(name)), c_(compliance) {}
  void setup(SetupContext& ctx) override { e_.reserve(ctx, {ctx.port(0)}, {{0, 0}}); }
  bool stamp_gc(GCStamp& out) const override {
    out.c(e_(0, 0), c_);
    return true;
  }
  Topology topology() const override { return {true, c_ > 0.0}; }
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(0), kGround, false, 0.0, c_});
    return true;
  }

 private:
  double c_;  // V / beta [m^3 Pa^-1]
  LocalEntries<1> e_;
};

}  // namespace

ComponentType volume_type() {
  TypeDecl t("Volume", "Fluid volume: compliance V/beta to tank", kEquations);
  t.port("a", Domain::Hydraulic, "the node whose fluid is compressed");
  const Param<double> volume = t.real("volume", "m^3", "Fluid volume V").greater_than(0).typical(1e-7, 1);
  const Param<double> bulk_modulus =
      t.real("bulk_modulus", "Pa", "Bulk modulus (default: the fluid's effective value)")
          .optional()
          .greater_than(0)
          .typical(1e8, 1e10);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const ParamValues& p = ctx.params();
    const double beta = p.given(bulk_modulus) ? p[bulk_modulus] : ctx.fluid().effective_bulk_modulus();
    if (!ctx.check_derived("compliance V/beta", p[volume] / beta,
                           p.given(bulk_modulus)
                               ? std::vector<std::string>{volume.name(), bulk_modulus.name()}
                               : std::vector<std::string>{volume.name()}))
      return nullptr;
    const double c = ctx.options().rigid_fluid ? 0.0 : p[volume] / beta;
    return std::make_unique<Volume>(ctx.name(), c);
  });
}

}  // namespace hydronet
