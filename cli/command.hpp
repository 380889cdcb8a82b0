// How the subcommands of the hydronet tool are put together.
//
// Each subcommand lives in its own file cli/<name>_command.cpp with its own
// options struct, and registers itself with
//     void add_<name>_command(CLI::App& app, CommandSet& commands);
// which adds the CLI::App subcommand, binds the options and records the
// function that runs it. cli/entry.cpp calls every add_*_command and runs the
// one the user chose.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/diagnostics.hpp>

namespace hydronet::cli {

class CommandSet {
 public:
  using Run = std::function<int()>;
  void add(CLI::App* subcommand, Run run) { commands_.emplace_back(subcommand, std::move(run)); }
  // Runs the parsed subcommand (the one CLI11 marks as given); 2 when none is.
  int run_parsed() const {
    for (const auto& [app, run] : commands_)
      if (app->parsed()) return run();
    return 2;
  }

 private:
  std::vector<std::pair<CLI::App*, Run>> commands_;
};

// How `sweep` is split over processes: the library's interface (rank, size,
// gather, any; core/analysis/sweep/runner.hpp), set by the MPI driver.
using Distribution = SweepDistribution;

// The library names a value given as a call argument by its field
// ("speed_kmh", "ports"); the CLI shows the flag the user typed.
struct FieldFlag {
  const char* field;
  const char* flag;
};

// "hydronet: error: " + the message, prefixed by the flag that maps to the
// error's field ("--speed-kmh: ..."), on stderr.
void print_input_error(const InputError& e, std::initializer_list<FieldFlag> flags = {});

}  // namespace hydronet::cli
