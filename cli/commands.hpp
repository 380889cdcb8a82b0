// Sub-commands of the hydronet tool; each parses into its own options struct
// and runs on the library API.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace hydronet::cli {

struct FrequencyOptions {
  std::string list;   // --freq-hz
  std::string sweep;  // --sweep-hz
};

class Commands {
 public:
  explicit Commands(CLI::App& app);
  int run();

 private:
  int run_impedance();
  int run_transfer();
  int run_check();
  int run_components();
  void add_system_commands(CLI::App& app);  // system_commands.cpp
  int run_modes();
  int run_frf();

  CLI::App* impedance_ = nullptr;
  CLI::App* transfer_ = nullptr;
  CLI::App* check_ = nullptr;
  CLI::App* components_ = nullptr;
  CLI::App* modes_ = nullptr;
  CLI::App* frf_ = nullptr;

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
