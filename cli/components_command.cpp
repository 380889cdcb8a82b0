// hydronet components [--markdown | --schema]: the component types and the
// generated reference.
#include <cstdio>
#include <iostream>

#include <hydronet/components/register.hpp>
#include <hydronet/network/reference_docs.hpp>
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct ComponentsOptions {
  bool markdown = false, schema = false;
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
  for (const auto& kv : reg.types()) std::printf("%-16s %s\n", kv.first.c_str(), kv.second.summary.c_str());
  return 0;
}

}  // namespace

void add_components_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<ComponentsOptions>();
  CLI::App* cmd = app.add_subcommand("components", "List component types, or print the generated reference");
  auto* md = cmd->add_flag("--markdown", o->markdown, "Print docs/components.md");
  auto* sc = cmd->add_flag("--schema", o->schema, "Print docs/netlist.schema.json");
  md->excludes(sc);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
