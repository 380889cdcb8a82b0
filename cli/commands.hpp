// TEMPORARY SHIM for `sweep`, `merge` and `select` only (cli/sweep_command.cpp,
// being rewritten in parallel as add_sweep_commands(CLI::App&, CommandSet&,
// const Distribution&)). Every other subcommand lives in its own
// cli/<name>_command.cpp (cli/subcommands.hpp). Delete this file, and the
// shim block in cli/entry.cpp, when the new sweep_command.cpp is merged.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include "cli/command.hpp"
#include "cli/subcommands.hpp"  // main_entry, for cli/mpi/hydronet_mpi.cpp

namespace hydronet::cli {

struct SweepOptions {
  std::vector<std::string> vary, limits, inputs;
  std::string metrics, select_metrics, group_by;
  std::string road = "gravel", coherence = "isotropic";
  double speed_kmh = 0, f_min_hz = 0.5, f_max_hz = 80.0, tolerance = 1e-3;
  int jobs = 0;  // 0: every core
  long budget = -1;
  std::string shard, checkpoint, csv, plot_dir;
  bool resume = false, quiet = false, progress = false, no_progress = false;
};

// The members sweep_command.cpp uses, and nothing else.
class Commands {
 public:
  void add_sweep_commands(CLI::App& app);  // sweep_command.cpp
  int run_sweep();
  int run_merge();
  int run_select();
  int finish_sweep(SweepResult& result, const std::string& label, const std::string& time_note);

  CLI::App* sweep_ = nullptr;
  CLI::App* merge_ = nullptr;
  CLI::App* select_ = nullptr;
  SweepOptions sweep_opts_;
  Distribution distribution_;
  std::string system_;  // SYSTEM of sweep, FILE of select
  std::vector<std::string> sets_;
  std::string json_out_;
};

}  // namespace hydronet::cli
