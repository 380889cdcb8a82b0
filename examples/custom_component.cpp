// A user-defined component without touching hydronet's sources: a laminar
// "capillary" restrictor, R = 128 mu l / (pi d^4), declared once with typed
// parameters and registered in the user's own registry next to the shipped
// types. The netlist below then uses it like any other component.
//
//   build/examples/example_custom_component
#include <cmath>
#include <cstdio>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>

namespace {

using hydronet::cplx;

// p_a - p_b = R q as a conductance stamp (R > 0 is enforced by the declaration).
class Capillary final : public hydronet::LumpedComponent {
 public:
  Capillary(std::string name, double resistance)
      : LumpedComponent("Capillary", std::move(name)), g_(1.0 / resistance) {}
  void setup(hydronet::SetupContext& ctx) override {
    const int a = ctx.port(0), b = ctx.port(1);
    aa_ = ctx.entry(a, a);
    bb_ = ctx.entry(b, b);
    ab_ = ctx.entry(a, b);
    ba_ = ctx.entry(b, a);
  }
  bool stamp_gc(hydronet::GCStamp& out) const override {
    out.g(aa_, g_);
    out.g(bb_, g_);
    out.g(ab_, -g_);
    out.g(ba_, -g_);
    return true;
  }

 private:
  double g_;  // 1/R [m^3 s^-1 Pa^-1]
  int aa_ = -1, bb_ = -1, ab_ = -1, ba_ = -1;
};

hydronet::ComponentType capillary_type() {
  hydronet::ComponentType t;
  t.name = "Capillary";
  t.summary = "Laminar capillary restrictor R = 128 mu l/(pi d^4)";
  t.equations = "p_a - p_b = R q, R = 128 mu l / (pi d^4) (Hagen-Poiseuille).";
  t.ports = {{"a", hydronet::Domain::Hydraulic, "inlet"}, {"b", hydronet::Domain::Hydraulic, "outlet"}};
  t.params = {hydronet::ParamSpec::real("length", "m", "Capillary length").greater_than(0),
              hydronet::ParamSpec::real("diameter", "m", "Bore").greater_than(0)};
  t.create = [](hydronet::ComponentContext& ctx) -> std::unique_ptr<hydronet::Component> {
    const double mu = ctx.fluid().dynamic_viscosity();
    const double r =
        128.0 * mu * ctx.params().real("length") / (M_PI * std::pow(ctx.params().real("diameter"), 4));
    if (!(r > 0.0)) {
      ctx.error("", "the fluid's viscosity must be > 0 for a laminar restrictor");
      return nullptr;
    }
    return std::make_unique<Capillary>(ctx.name(), r);
  };
  return t;
}

}  // namespace

int main() {
  hydronet::Registry registry;
  hydronet::register_hydraulic_components(registry);
  registry.add(capillary_type());

  const char* text = R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "cap", "type": "Capillary", "ports": {"a": "in", "b": "tank"},
       "params": {"length": 0.05, "diameter": 0.001}}
    ]})";
  try {
    const hydronet::Network net = hydronet::Netlist::parse(text, "inline.json").build(registry);
    hydronet::PortImpedance port(net, {"in"});
    Eigen::MatrixXcd z;
    port.compute({0.0, 2.0 * M_PI}, z);
    const double expected = 128.0 * 870 * 3.2e-5 * 0.05 / (M_PI * 1e-12);
    std::printf("Z(in) = %.6e Pa s m^-3 (Hagen-Poiseuille: %.6e)\n", z(0, 0).real(), expected);
    return std::abs(z(0, 0).real() / expected - 1.0) < 1e-12 ? 0 : 1;
  } catch (const hydronet::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
