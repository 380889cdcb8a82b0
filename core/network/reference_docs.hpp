// Generated reference from the component declarations: docs/components.md and
// docs/netlist.schema.json are written by `hydronet components --markdown` and
// `hydronet components --schema`; a test fails when the committed files differ.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <hydronet/network/registry.hpp>

namespace hydronet {

std::string components_markdown(const Registry& registry);
nlohmann::json netlist_schema(const Registry& registry);

}  // namespace hydronet
