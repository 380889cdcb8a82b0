// hydronet command line (shared by the hydronet and hydronet_mpi programs).
// Exit codes: 0 success, 2 bad input or arguments (message on stderr), 1
// internal error; `regress` and `sweep` add their own (docs/cli.md).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/version.hpp>
#include "cli/subcommands.hpp"

namespace hydronet::cli {

int main_entry(int argc, char** argv, Distribution distribution) {
  // SIGINT/SIGTERM/SIGHUP during a write remove its temporary (sweep sets its own while it evaluates).
  install_temporary_cleanup();
  CLI::App app{"hydronet: lumped-parameter hydraulic networks in the frequency domain"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hydronet " HYDRONET_VERSION_STRING);
  CommandSet commands;
  add_impedance_command(app, commands);
  add_transfer_command(app, commands);
  add_check_command(app, commands);
  add_components_command(app, commands);
  add_draw_command(app, commands);
  add_modes_command(app, commands);
  add_frf_command(app, commands);
  add_stiffness_command(app, commands);
  add_design_command(app, commands);
  add_response_command(app, commands);
  add_regress_command(app, commands);
  add_sweep_commands(app, commands, distribution);  // `distribution` outlives `commands`
  // CLI11 reports a misspelt subcommand as "A subcommand is required"; name it.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    bool known = false;
    for (const auto& n : names) known = known || n == argv[1];
    if (!known) {
      std::cerr << "hydronet: error: unknown subcommand '" << argv[1] << "'"
                << hydronet::did_you_mean(argv[1], names) << "; subcommands: " << hydronet::join(names)
                << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return commands.run_parsed();
  } catch (const hydronet::InputError& e) {
    // The library names a bad call argument by its field; show the flag.
    print_input_error(e, {{"set", "--set"},
                          {"freq_hz", "--freq-hz"},
                          {"sweep_hz", "--sweep-hz"},
                          {"ports", "--ports"},
                          {"from", "--from"},
                          {"to", "--to"},
                          {"outputs", "--outputs"},
                          {"road", "--road"},
                          {"coherence", "--coherence"},
                          {"speed_kmh", "--speed-kmh"},
                          {"band_hz", "--band-hz / --band-max-hz"},
                          {"tolerance", "--tolerance"},
                          {"range", "--range"},
                          {"precharge_pressure", "--precharge-pressure"},
                          {"precharge_volume", "--precharge-volume"},
                          {"working_pressure", "--working-pressure"},
                          {"gamma", "--gamma"},
                          {"lumped_segments", "--segments"}});
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hydronet: internal error: " << escape_text(e.what(), /*keep_newlines=*/true) << "\n";
    return 1;
  }
}

void print_input_error(const InputError& e, std::initializer_list<FieldFlag> flags) {
  std::string prefix;
  for (const FieldFlag& f : flags)
    if (!e.field().empty() && e.field() == f.field) prefix = std::string(f.flag) + ": ";
  // One problem per line, each naming the flag.
  std::string text;
  for (const std::string& line : split(e.what(), '\n')) text += (text.empty() ? "" : "\n") + prefix + line;
  std::cerr << "hydronet: error: " << text << "\n";
}

}  // namespace hydronet::cli
