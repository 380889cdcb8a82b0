#include <hydronet/components/register.hpp>

#include <hydronet/components/hydraulic/hydraulic.hpp>
#include <hydronet/components/transducers/transducers.hpp>

namespace hydronet {

void register_hydraulic_components(Registry& registry) {
  registry.add(accumulator_type());
  registry.add(flow_source_type());
  registry.add(inertance_type());
  registry.add(orifice_type());
  registry.add(pipe_type());
  registry.add(pressure_source_type());
  registry.add(valve_type());
  registry.add(volume_type());
}

void register_transducer_components(Registry& registry) { registry.add(cylinder_type()); }

const Registry& default_registry() {
  static const Registry registry = [] {
    Registry r;
    register_hydraulic_components(r);
    register_transducer_components(r);
    return r;
  }();
  return registry;
}

}  // namespace hydronet
