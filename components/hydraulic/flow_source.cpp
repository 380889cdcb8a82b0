// FlowSource — ideal flow source for test rigs. Model and signs: kEquations
// below (also docs/components.md).
#include <cmath>

#include <hydronet/network/registry.hpp>

namespace hydronet {

namespace {

constexpr const char* kEquations = R"(
   a o--->(  Q  )--->o b      Q = flow e^(j phase) [m^3 s^-1]

Injects the phasor flow Q into node b and draws it from node a. Excitation
only: with sources zeroed (port impedance) it is an open circuit.
)";

class FlowSource final : public LumpedComponent {
 public:
  FlowSource(std::string name, cplx flow) : LumpedComponent("FlowSource", std::move(name)), q_(flow) {}
  void setup(SetupContext& ctx) override {
    a_ = ctx.port(0);
    b_ = ctx.port(1);
  }
  bool stamp_gc(GCStamp&) const override { return true; }
  void stamp_source(SourceStamp& out) const override {
    out.add(b_, q_);
    out.add(a_, -q_);
  }
  bool is_source() const override { return true; }
  Topology topology() const override { return {false, false}; }
  // Zeroed: an open circuit, no element.
  bool two_terminal_elements(std::vector<TwoTerminalElement>&) const override { return true; }

 private:
  cplx q_;
  int a_ = -1, b_ = -1;  // right-hand-side rows of the ports (no matrix entries)
};

}  // namespace

ComponentType flow_source_type() {
  TypeDecl t("FlowSource", "Ideal flow source (test rigs): flow Q from a through the source into b",
             kEquations);
  t.port("a", Domain::Hydraulic, "node the flow is drawn from (often tank)")
      .port("b", Domain::Hydraulic, "node the flow is delivered to");
  const Param<double> flow = t.real("flow", "m^3 s^-1", "Flow amplitude Q");
  const Param<double> phase = t.real("phase_deg", "deg", "Phase of the flow phasor").with_default(0.0);
  return t.done([=](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double ph = ctx.params()[phase] * M_PI / 180.0;
    return std::make_unique<FlowSource>(ctx.name(), std::polar(ctx.params()[flow], ph));
  });
}

}  // namespace hydronet
