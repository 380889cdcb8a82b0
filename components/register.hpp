// The explicit registration list of every shipped component type (a static
// library would drop self-registering objects).
#pragma once

#include <hydronet/network/registry.hpp>

namespace hydronet {

void register_hydraulic_components(Registry& registry);
void register_transducer_components(Registry& registry);  // Cylinder
// All shipped types; built once, immutable, thread-safe to read.
const Registry& default_registry();

}  // namespace hydronet
