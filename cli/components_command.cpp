// hydronet components [--markdown | --schema | --vehicle-schema | --system-schema]: the
// component types and the generated references.
#include <cstdio>
#include <iostream>

#include <hydronet/components/register.hpp>
#include <hydronet/network/reference_docs.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct ComponentsOptions {
  bool markdown = false, schema = false, vehicle_schema = false, system_schema = false;
};

int run(const ComponentsOptions& o) {
  const Registry& reg = default_registry();
  if (o.markdown) {
    std::cout << components_markdown(reg);
    return 0;
  }
  if (o.schema) {
    std::cout << netlist_schema(reg).dump(2) << "\n";
    return 0;
  }
  if (o.vehicle_schema) {
    std::cout << vehicle_schema().dump(2) << "\n";
    return 0;
  }
  if (o.system_schema) {
    std::cout << system_schema().dump(2) << "\n";
    return 0;
  }
  for (const auto& kv : reg.types()) std::printf("%-16s %s\n", kv.first.c_str(), kv.second.summary.c_str());
  return 0;
}

}  // namespace

void add_components_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<ComponentsOptions>();
  CLI::App* cmd = app.add_subcommand("components", "List component types, or print the generated reference");
  auto* md = cmd->add_flag("--markdown", o->markdown, "Print docs/components.md");
  auto* sc = cmd->add_flag("--schema", o->schema, "Print docs/netlist.schema.json");
  auto* vs = cmd->add_flag("--vehicle-schema", o->vehicle_schema, "Print docs/vehicle.schema.json");
  auto* ss = cmd->add_flag("--system-schema", o->system_schema, "Print docs/system.schema.json");
  md->excludes(sc)->excludes(vs)->excludes(ss);
  sc->excludes(vs)->excludes(ss);
  vs->excludes(ss);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
