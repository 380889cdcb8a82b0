// FlowSource — ideal flow source for test rigs.
//
//    a o--->(  Q  )--->o b      delivers the phasor flow Q [m^3 s^-1] out of
//                               port b into node b, drawing it from node a
//
// Excitation only: with sources zeroed (impedance analyses) it is an open circuit.
#include <cmath>

#include <hydronet/components/hydraulic/hydraulic.hpp>

namespace hydronet {

namespace {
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

 private:
  cplx q_;
  int a_ = -1, b_ = -1;
};
}  // namespace

ComponentType flow_source_type() {
  ComponentType t;
  t.name = "FlowSource";
  t.summary = "Ideal flow source (test rigs): flow Q from a through the source into b";
  t.equations =
      "Injects Q = flow e^(j phase) into node b and draws it from node a. Open circuit "
      "when sources are zeroed (port impedance).";
  t.ports = {{"a", Domain::Hydraulic, "node the flow is drawn from (often tank)"},
             {"b", Domain::Hydraulic, "node the flow is delivered to"}};
  t.params = {
      ParamSpec::real("flow", "m^3 s^-1", "Flow amplitude Q"),
      ParamSpec::real("phase_deg", "deg", "Phase of the flow phasor").with_default(0.0),
  };
  t.create = [](ComponentContext& ctx) -> std::unique_ptr<Component> {
    const double ph = ctx.params().real("phase_deg") * M_PI / 180.0;
    return std::make_unique<FlowSource>(ctx.name(), std::polar(ctx.params().real("flow"), ph));
  };
  return t;
}

}  // namespace hydronet
