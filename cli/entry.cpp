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

namespace {

// The long options a (sub)command accepts, as typed ("--ports").
std::vector<std::string> long_options(const CLI::App* cmd) {
  std::vector<std::string> out;
  for (const CLI::Option* opt : cmd->get_options())
    for (const std::string& n : opt->get_lnames()) out.push_back("--" + n);
  return out;
}

// The first misspelt subcommand or unknown long option on the command line
// as a message ("" when there is none). Walks the arguments as CLI11 will:
// a word that names a subcommand of the current one enters it.
std::string unknown_argument(CLI::App& app, int argc, char** argv) {
  CLI::App* cur = &app;
  bool expects_subcommand = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;  // everything after it is positional
    if (arg.rfind("--", 0) == 0) {
      const std::string name = arg.substr(0, arg.find('='));
      if (cur->get_option_no_throw(name) != nullptr) continue;
      const std::vector<std::string> names = long_options(cur);
      const std::string where = cur == &app ? "hydronet" : "'" + cur->get_name() + "'";
      return "unknown option '" + name + "' of " + where + did_you_mean(name, names) +
             "; options: " + join(names);
    }
    if (arg.empty() || arg[0] == '-') continue;  // a short option or a negative number
    const std::vector<CLI::App*> subs = cur->get_subcommands({});
    if (subs.empty()) continue;
    CLI::App* next = nullptr;
    for (CLI::App* sub : subs)
      if (sub->check_name(arg)) next = sub;
    if (next != nullptr) {
      cur = next;
      expects_subcommand = !next->get_subcommands({}).empty();
      continue;
    }
    if (expects_subcommand && cur->get_require_subcommand_min() > 0) {
      std::vector<std::string> names;
      for (const CLI::App* sub : subs) names.push_back(sub->get_name());
      const std::string where = cur == &app ? "" : " of '" + cur->get_name() + "'";
      return "unknown subcommand '" + arg + "'" + where + did_you_mean(arg, names) +
             "; subcommands: " + join(names);
    }
    expects_subcommand = false;  // a positional argument: no subcommand follows
  }
  return "";
}

}  // namespace

int main_entry(int argc, char** argv, Distribution distribution) {
  // SIGINT/SIGTERM/SIGHUP during a write remove its temporary (sweep sets its own while it evaluates).
  install_temporary_cleanup();
  CLI::App app{"hydronet: lumped-parameter hydraulic networks in the frequency domain", "hydronet"};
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
  add_equilibrium_command(app, commands);
  add_design_command(app, commands);
  add_response_command(app, commands);
  add_regress_command(app, commands);
  add_transient_command(app, commands);
  add_handling_command(app, commands);
  add_sweep_commands(app, commands, distribution);  // `distribution` outlives `commands`
  // CLI11 reports a misspelt subcommand as "A subcommand is required" and a
  // misspelt option as a missing required one: name them first.
  if (const std::string typo = unknown_argument(app, argc, argv); !typo.empty()) {
    std::cerr << "hydronet: error: " << escape_text(typo) << "\n";
    return 2;
  }
  // CLI11's own messages get the same prefix as every other (--help and
  // --version are not failures and print as they are).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "hydronet: error: " + escape_text(e.what()) + "\nRun with --help for more information.\n";
  });
  try {
    // --help says "hydronet", not the path the program was started by.
    std::vector<const char*> args(argv, argv + argc);
    args[0] = "hydronet";
    app.parse(argc, args.data());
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
                          {"lumped_segments", "--segments"},
                          {"input", "--input"},
                          {"t_end", "--t-end"},
                          {"dt_output", "--dt"},
                          {"rtol", "--rtol"},
                          {"max_order", "--max-order"},
                          {"model", "--model"},
                          {"initial", "--initial"},
                          {"max_steps", "--max-steps"},
                          {"compare", "--compare"},
                          {"table_points", "--points"},
                          {"ay_max", "--ay-max"},
                          {"tyre_lift_off", "--lift-off"},
                          {"jobs", "--jobs"}});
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
