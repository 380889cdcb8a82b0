// hydronet check NETLIST: validate a netlist and summarise it
// (the library's check_netlist, printed).
#include <cstdio>

#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist_check.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct CheckOptions {
  std::string netlist;
  std::vector<std::string> sets;
};

int run(const CheckOptions& o) {
  const Netlist nl = load_with_overrides(o.netlist, o.sets);
  const NetlistCheck c = check_netlist(nl, default_registry());
  // User text (file name, description, docs) without control characters.
  std::printf("%s: OK\n", escape_text(o.netlist).c_str());
  if (!c.description.empty()) std::printf("  %s\n", escape_text(c.description).c_str());
  std::printf("  components: %zu (", c.num_components);
  bool first = true;
  for (const auto& kv : c.components_by_type) {
    std::printf("%s%d %s", first ? "" : ", ", kv.second, kv.first.c_str());
    first = false;
  }
  std::printf(")\n  nodes: %zu plus tank; unknowns: %d; matrix non-zeros: %d\n", c.num_nodes, c.unknowns,
              c.nonzeros);
  std::printf("  fluid: rho = %g kg/m^3, nu = %g m^2/s, beta_e = %g Pa\n", c.density, c.kinematic_viscosity,
              c.bulk_modulus);
  if (!nl.parameters().empty()) {
    std::printf("  parameters:\n");
    for (const auto& kv : nl.parameters())
      std::printf("    %-16s = %-14s%s%s\n", kv.first.c_str(), format_number(kv.second.value).c_str(),
                  kv.second.overridden ? " (--set)" : "",
                  kv.second.doc.empty() ? "" : ("  " + escape_text(kv.second.doc)).c_str());
  }
  for (const auto& note : c.notes) std::printf("  note: %s\n", escape_text(note).c_str());
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a netlist and summarise it");
  cmd->add_option("NETLIST", o->netlist, "Netlist JSON file")->required();
  add_set_option(cmd, o->sets);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
