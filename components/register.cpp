#include <hydronet/components/register.hpp>

#include <cstring>

namespace hydronet {

// Each listed file defines its type's declaration.
#define HYDRONET_COMPONENT(group, stem) ComponentType stem##_type();
#include <component_list.inc>
#undef HYDRONET_COMPONENT

namespace {

// Adds the listed types of one group (the source folder: "hydraulic", ...).
void register_group(Registry& registry, const char* wanted) {
#define HYDRONET_COMPONENT(group, stem) \
  if (std::strcmp(#group, wanted) == 0) registry.add(stem##_type());
#include <component_list.inc>
#undef HYDRONET_COMPONENT
}

// Every listed type, whatever its folder.
void register_all(Registry& registry) {
#define HYDRONET_COMPONENT(group, stem) registry.add(stem##_type());
#include <component_list.inc>
#undef HYDRONET_COMPONENT
}

}  // namespace

void register_hydraulic_components(Registry& registry) { register_group(registry, "hydraulic"); }

void register_transducer_components(Registry& registry) { register_group(registry, "transducers"); }

const Registry& default_registry() {
  static const Registry registry = [] {
    Registry r;
    register_all(r);
    return r;
  }();
  return registry;
}

}  // namespace hydronet
