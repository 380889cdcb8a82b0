// The subcommands of the hydronet tool, in the order `--help` lists them;
// each is defined in cli/<name>_command.cpp (see cli/command.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include "cli/command.hpp"

namespace hydronet::cli {

void add_impedance_command(CLI::App& app, CommandSet& commands);
void add_transfer_command(CLI::App& app, CommandSet& commands);
void add_check_command(CLI::App& app, CommandSet& commands);
void add_components_command(CLI::App& app, CommandSet& commands);
void add_draw_command(CLI::App& app, CommandSet& commands);
void add_modes_command(CLI::App& app, CommandSet& commands);
void add_frf_command(CLI::App& app, CommandSet& commands);
void add_stiffness_command(CLI::App& app, CommandSet& commands);
void add_equilibrium_command(CLI::App& app, CommandSet& commands);
void add_design_command(CLI::App& app, CommandSet& commands);
void add_response_command(CLI::App& app, CommandSet& commands);
void add_regress_command(CLI::App& app, CommandSet& commands);
void add_transient_command(CLI::App& app, CommandSet& commands);
void add_handling_command(CLI::App& app, CommandSet& commands);
// sweep, merge and select (sweep_command.cpp); `distribution` must outlive `commands`.
void add_sweep_commands(CLI::App& app, CommandSet& commands, const Distribution& distribution);

// The whole command line; `distribution` splits `sweep` over MPI ranks.
int main_entry(int argc, char** argv, Distribution distribution);

}  // namespace hydronet::cli
