// Sub-commands of the hydronet tool; each parses into its own options struct
// and runs on the library API.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include "cli/command.hpp"

namespace hydronet::cli {

struct FrequencyOptions {
  std::string list;   // --freq-hz
  std::string sweep;  // --sweep-hz
};

struct ResponseOptions {
  double speed_kmh = 0;
  std::string road = "gravel";
  std::string coherence = "isotropic";
  std::string compare;
  std::string csv_psd;
  std::string plot_dir;
  double f_min_hz = 0.5, f_max_hz = 80.0;
};

// The whole command line; `distribution` splits `sweep` over MPI ranks.
int main_entry(int argc, char** argv, Distribution distribution);

// sweep, merge and select (sweep_command.cpp); `distribution` must outlive `commands`.
void add_sweep_commands(CLI::App& app, CommandSet& commands, const Distribution& distribution);

class Commands {
 public:
  explicit Commands(CLI::App& app);
  int run();
  void set_distribution(Distribution d) { distribution_ = std::move(d); }

 private:
  int run_impedance();
  int run_transfer();
  int run_check();
  int run_components();
  void add_system_commands(CLI::App& app);  // system_commands.cpp
  int run_modes();
  int run_frf();
  int run_stiffness();
  void add_design_commands(CLI::App& app);  // design_commands.cpp
  int run_design();
  void add_response_command(CLI::App& app);  // response_command.cpp
  int run_response();
  void add_regress_command(CLI::App& app);  // regress_command.cpp
  int run_regress();

  CLI::App* impedance_ = nullptr;
  CLI::App* transfer_ = nullptr;
  CLI::App* check_ = nullptr;
  CLI::App* components_ = nullptr;
  CLI::App* modes_ = nullptr;
  CLI::App* frf_ = nullptr;
  CLI::App* stiffness_ = nullptr;
  CLI::App* design_ = nullptr;
  CLI::App* response_ = nullptr;
  CLI::App* regress_ = nullptr;
  Distribution distribution_;
  CommandSet sweep_commands_;  // sweep, merge, select
  std::vector<std::string> golden_files_;
  bool update_ = false;
  ResponseOptions response_opts_;
  CLI::App* design_acc_ = nullptr;
  CLI::App* design_areas_ = nullptr;
  CLI::App* design_roll_ = nullptr;
  struct DesignOptions {
    double precharge_pressure = 0, precharge_volume = 0, working_pressure = 0, gamma = 0;
    double roll_angle_deg = 2.0;
    double lambda = 0, mu = 0;
    double a_f = 0, b_m = 0, b_r = 0, l_f = 0, l_m = 0, l_r = 0;
    double target_hz = 2.735;
    std::string vary = "V_P";
    std::string range;
    bool table = false;
  } design_opts_;

  std::string netlist_;
  std::vector<std::string> sets_;
  std::string ports_;
  std::string from_, to_;
  FrequencyOptions freq_;
  std::string json_out_;
  std::string csv_out_;
  bool quiet_ = false;
  bool markdown_ = false;
  bool schema_ = false;
  std::string system_;
  bool undamped_ = false;
  int segments_ = 0;
  std::string outputs_;
  std::string road_;
};

}  // namespace hydronet::cli
