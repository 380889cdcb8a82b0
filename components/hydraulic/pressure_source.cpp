// PressureSource — ideal pressure source for test rigs. Model and signs:
// kEquations below (also docs/components.md).
#include <cmath>

#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o---(- P +)---o b        p_b - p_a = P = pressure e^(j phase)  [Pa]

Modified-nodal form with the source flow q (from a through the source to b)
as an unknown:  row a: +q   row b: -q   row q: p_b - p_a = P.
A short when sources are zeroed (port impedance).
)";

class PressureSource final : public LumpedComponent {
 public:
  PressureSource(std::string name, cplx p) : LumpedComponent("PressureSource", std::move(name)), p_(p) {}
  void setup(SetupContext& ctx) override {
    q_ = ctx.add_unknown("q", UnknownKind::Flow);
    e_.reserve(ctx, {ctx.port(0), ctx.port(1), q_}, {{kA, kQ}, {kB, kQ}, {kQ, kA}, {kQ, kB}});
  }
  bool stamp_gc(GCStamp& out) const override {
    out.g(e_(kA, kQ), 1.0);
    out.g(e_(kB, kQ), -1.0);
    out.g(e_(kQ, kA), -1.0);
    out.g(e_(kQ, kB), 1.0);
    return true;
  }
  void stamp_source(SourceStamp& out) const override { out.add(q_, p_); }
  bool is_source() const override { return true; }
  Topology topology() const override { return {true, false}; }
  bool two_terminal_elements(std::vector<TwoTerminalElement>& out) const override {
    out.push_back({e_.unknown(kA), e_.unknown(kB), true, 0.0, 0.0});  // zeroed: a short
    return true;
  }

 private:
  enum : std::size_t { kA, kB, kQ };  // local unknowns: ports a, b, then the flow q
  cplx p_;
  int q_ = -1;
  LocalEntries<3> e_;
};

}  // namespace

ComponentType pressure_source_type() {
  TypeDecl t("PressureSource", "Ideal pressure source (test rigs): p_b - p_a = P", kEquations);
  t.port("a", Domain::Hydraulic, "low side (often tank)").port("b", Domain::Hydraulic, "high side");
  const Param<double> pressure = t.real("pressure", "Pa", "Pressure amplitude P");
  const Param<double> phase = t.real("phase_deg", "deg", "Phase of the pressure phasor").with_default(0.0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double ph = ctx.params()[phase] * M_PI / 180.0;
    return std::make_unique<PressureSource>(ctx.name(), std::polar(ctx.params()[pressure], ph));
  });
}

}  // namespace hydronet
