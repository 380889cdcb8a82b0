// hydronet stiffness SYSTEM: added mode stiffness and damping of a system's
// network, and the lumped incompressible limit beside the paper's closed forms.
#include <cstdio>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct StiffnessOptions {
  std::string system, freq_list, json_out;
  std::vector<std::string> sets;
  bool quiet = false;
};

const std::vector<std::string> kWheelStationModes{"bounce", "pitch", "roll", "warp"};

void print_matrix(const char* title, const Eigen::MatrixXd& m, const std::vector<std::string>& names) {
  std::printf("  %-22s", title);
  for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %15s", names[j].c_str());
  std::printf("\n");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("  %22s", names[i].c_str());
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %15.6e", m(i, j));
    std::printf("\n");
  }
}

void print_results(const std::string& system, const std::vector<ModeStiffnessResult>& res) {
  std::printf("# added mode stiffness [N/m, N m/rad] and damping [N s/m, N m s/rad] of the network in %s\n",
              system.c_str());
  std::printf("# positive = the circuit stiffens / damps the mode (Ding et al. 2016 print these negative)\n");
  for (const auto& r : res) {
    std::printf("\nf = %g Hz\n", r.frequency_hz);
    print_matrix("body stiffness", r.body_stiffness, body_mode_names());
    print_matrix("body damping", r.body_damping, body_mode_names());
    if (r.has_wheel_stations) {
      print_matrix("wheel-station stiffness", r.wheel_station_stiffness, kWheelStationModes);
      print_matrix("wheel-station damping", r.wheel_station_damping, kWheelStationModes);
    }
  }
}

void print_limit(const IncompressibleLimitCheck& lim) {
  std::printf(
      "\n# lumped incompressible limit (ideal lines, incompressible chambers) vs the paper's closed forms "
      "(eqs. 10-11)\n");
  if (!lim.closed_form) {
    std::printf("# closed forms not available: %s\n", lim.why_no_closed_form.c_str());
    return;
  }
  const PaperClosedForm& cf = *lim.closed_form;
  std::printf("# C = %.6e m^3/Pa, sum S^ = %.6e m^2, sum S~ l = %.6e m^3\n", cf.capacity, cf.sum_s_hat,
              cf.roll_term);
  for (std::size_t k = 0; k < lim.terms.size(); ++k) {
    std::printf("f = %g Hz\n  %-26s %16s %16s %12s\n", lim.numeric[k].frequency_hz, "term", "numeric",
                "closed form", "rel. diff");
    for (const ClosedFormTerm& t : lim.terms[k])
      std::printf("  %-26s %16.8e %16.8e %12.3e%s\n", t.term.c_str(), t.numeric, t.closed_form,
                  t.relative_difference, t.relative_to_largest ? " (relative to the largest term)" : "");
  }
}

int run(const StiffnessOptions& o) {
  const System sys = load_system(o.system, o.sets);
  const std::vector<double> freqs = parse_frequency_list(o.freq_list.empty() ? "1" : o.freq_list);
  const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  if (!sys.netlist()) throw InputError(o.system + ": the system has no netlist: nothing adds stiffness");
  std::vector<ModeStiffnessResult> res;
  solve_all(o.system, [&] { res = added_mode_stiffness(model, freqs); });
  IncompressibleLimitCheck lim;
  solve_all(o.system, [&] { lim = incompressible_limit_check(sys, default_registry(), freqs); });
  if (!o.quiet) {
    print_results(o.system, res);
    print_limit(lim);
  }
  if (!o.json_out.empty()) {
    nlohmann::json out;
    out["system"] = o.system;
    out["frequencies_hz"] = freqs;
    out["order"] = {{"body", body_mode_names()}, {"wheel_station", kWheelStationModes}};
    out["sign"] = "positive when the circuit stiffens or damps the mode";
    out["results"] = to_json(res);
    out["incompressible_limit"] = to_json(lim.numeric);
    if (lim.closed_form) out["paper_closed_form"] = to_json(*lim.closed_form);
    write_outputs({{o.json_out, dump_json(out) + "\n"}});
  }
  return 0;
}

}  // namespace

void add_stiffness_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<StiffnessOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stiffness", "Added mode stiffness and damping of a system's network (body, wheel stations)");
  cmd->add_option("SYSTEM", o->system, "System JSON file with a netlist")->required();
  cmd->add_option("--freq-hz", o->freq_list, "Frequencies F1,F2,... [Hz] (default 1)");
  add_set_option(cmd, o->sets);
  add_json_option(cmd, o->json_out);
  cmd->add_flag("--quiet", o->quiet, "Do not print the tables");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
