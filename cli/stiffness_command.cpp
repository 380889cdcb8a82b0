// hydronet stiffness SYSTEM: added mode stiffness and damping of a system's
// network, and the lumped incompressible limit beside the paper's closed forms.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/frequency_plot.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct StiffnessOptions {
  std::string system, json_out, csv_out;
  std::vector<std::string> sets;
  std::string operating_point = "given";
  FrequencyOptions freq;
  PlotOptions plot;
  bool quiet = false;
};

const std::vector<std::string> kWheelStationModes{"bounce", "pitch", "roll", "warp"};

// Units of a mode's added stiffness and damping (diagonal terms).
struct ModeUnits {
  const char* stiffness;
  const char* damping;
};
ModeUnits mode_units(const std::string& mode) {
  if (mode == "bounce") return {"N m^-1", "N s m^-1"};
  if (mode == "warp") return {"N m^3", "N m^3 s"};  // F_TCM's warp row: N m^2 per m^-1
  return {"N m rad^-1", "N m s rad^-1"};
}

// Entries below 1e-12 of the matrix's largest entry are zero by symmetry
// (what is left is rounding): the table prints them as 0 (the JSON keeps them).
constexpr double kZeroRelative = 1e-12;

void print_matrix(const char* title, const Eigen::MatrixXd& m, const std::vector<std::string>& names) {
  const double scale = m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
  std::printf("  %-22s", title);
  for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %15s", names[j].c_str());
  std::printf("\n");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("  %22s", names[i].c_str());
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (std::abs(m(i, j)) <= kZeroRelative * scale)
        std::printf(" %15s", "0");
      else
        std::printf(" %15.6e", m(i, j));
    }
    std::printf("\n");
  }
}

// The body modes the vehicle lacks (no DOF heave / pitch / roll).
std::vector<std::string> absent_body_modes(const std::vector<std::string>& present) {
  std::vector<std::string> out;
  for (const auto& m : body_mode_names())
    if (std::find(present.begin(), present.end(), m) == present.end()) out.push_back(m);
  return out;
}

void print_results(const std::string& system, const std::vector<ModeStiffnessResult>& res) {
  std::printf(
      "# added mode stiffness [N m^-1, N m rad^-1] and damping [N s m^-1, N m s rad^-1] of the network in "
      "%s\n",
      system.c_str());
  std::printf("# positive = the circuit stiffens / damps the mode (Ding et al. 2016 print these negative)\n");
  std::printf("# entries below %g of their matrix's largest are zero by symmetry: printed as 0\n",
              kZeroRelative);
  if (!res.empty()) {
    const std::vector<std::string> absent = absent_body_modes(res.front().body_modes);
    if (!absent.empty())
      std::printf("# body modes absent (the vehicle has no DOF for them): %s\n", join(absent).c_str());
    if (res.front().has_wheel_stations)
      std::printf("# wheel-station warp: stiffness in N m^3 (N m^2 per m^-1), damping in N m^3 s\n");
    else
      std::printf("# no wheel-station modes (the vehicle declares no wheel_stations)\n");
  }
  for (const auto& r : res) {
    std::printf("\nf = %g Hz\n", r.frequency_hz);
    if (!r.body_modes.empty()) {
      print_matrix("body stiffness", r.body_stiffness, r.body_modes);
      print_matrix("body damping", r.body_damping, r.body_modes);
    }
    if (r.has_wheel_stations) {
      print_matrix("wheel-station stiffness", r.wheel_station_stiffness, kWheelStationModes);
      print_matrix("wheel-station damping", r.wheel_station_damping, kWheelStationModes);
    }
  }
}

// frequency_hz,modes,mode_i,mode_j,stiffness,damping: every matrix entry (17 digits).
std::string stiffness_csv(const std::vector<ModeStiffnessResult>& res) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "frequency_hz,modes,mode_i,mode_j,stiffness,damping\n";
  auto rows = [&](double f, const char* group, const Eigen::MatrixXd& k, const Eigen::MatrixXd& c,
                  const std::vector<std::string>& names) {
    for (Eigen::Index i = 0; i < k.rows(); ++i)
      for (Eigen::Index j = 0; j < k.cols(); ++j)
        csv << f << ',' << group << ',' << names[static_cast<std::size_t>(i)] << ','
            << names[static_cast<std::size_t>(j)] << ',' << k(i, j) << ',' << c(i, j) << '\n';
  };
  for (const auto& r : res) {
    rows(r.frequency_hz, "body", r.body_stiffness, r.body_damping, r.body_modes);
    if (r.has_wheel_stations)
      rows(r.frequency_hz, "wheel_station", r.wheel_station_stiffness, r.wheel_station_damping,
           kWheelStationModes);
  }
  return csv.str();
}

// K(f) over C(f) per mode (diagonal terms), the network beside its lumped
// incompressible limit (dashed).
FrequencyPlot stiffness_plot(const std::string& system, const std::vector<double>& freqs,
                             const std::vector<ModeStiffnessResult>& res,
                             const std::vector<ModeStiffnessResult>& limit) {
  FrequencyPlot plot(freqs);
  const std::string file = std::filesystem::path(system).filename().string();
  auto add = [&](const std::string& group, const std::string& group_title, const std::string& mode,
                 auto matrix_k, auto matrix_c) {
    RealSeries k{"network", {}, false}, c{"network", {}, false};
    RealSeries kl{"lumped incompressible limit", {}, true}, cl{"lumped incompressible limit", {}, true};
    for (std::size_t n = 0; n < res.size(); ++n) {
      k.values.push_back(matrix_k(res[n]));
      c.values.push_back(matrix_c(res[n]));
      kl.values.push_back(matrix_k(limit[n]));
      cl.values.push_back(matrix_c(limit[n]));
    }
    const ModeUnits u = mode_units(mode);
    plot.add_real(
        "stiffness_" + group + "_" + mode,
        "Added " + group_title + " " + mode + " stiffness and damping of the network, " + file,
        {{"K", u.stiffness, "stiffness K = Re K(j\u03c9) (positive: the circuit stiffens the mode)", {k, kl}},
         {"C", u.damping, "damping C = Im K(j\u03c9) / \u03c9", {c, cl}}});
  };
  const ModeStiffnessResult& first = res.front();
  for (std::size_t m = 0; m < first.body_modes.size(); ++m) {
    const auto i = static_cast<Eigen::Index>(m);
    add(
        "body", "body", first.body_modes[m],
        [i](const ModeStiffnessResult& r) { return r.body_stiffness(i, i); },
        [i](const ModeStiffnessResult& r) { return r.body_damping(i, i); });
  }
  if (first.has_wheel_stations)
    for (std::size_t m = 0; m < kWheelStationModes.size(); ++m) {
      const auto i = static_cast<Eigen::Index>(m);
      add(
          "wheel_station", "wheel-station", kWheelStationModes[m],
          [i](const ModeStiffnessResult& r) { return r.wheel_station_stiffness(i, i); },
          [i](const ModeStiffnessResult& r) { return r.wheel_station_damping(i, i); });
    }
  return plot;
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
  std::printf("# C = %.6e m^3 Pa^-1, sum S^ = %.6e m^2, sum S~ l = %.6e m^3\n", cf.capacity, cf.sum_s_hat,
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
  const bool table =
      prepare_outputs({{"--json", o.json_out},
                       {"--csv", o.csv_out},
                       {"--plot", o.plot.dir.empty() ? "" : FrequencyPlot::data_path(o.plot.dir)}},
                      o.quiet);
  const System sys = at_operating_point(load_system(o.system, o.sets), o.operating_point);
  const std::vector<double> freqs =
      o.freq.list.empty() && o.freq.sweep.empty() ? std::vector<double>{1.0} : frequencies(o.freq);
  const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  if (!sys.netlist()) throw InputError(o.system + ": the system has no netlist: nothing adds stiffness");
  std::vector<ModeStiffnessResult> res;
  solve_all(o.system, [&] { res = added_mode_stiffness(model, freqs); });
  IncompressibleLimitCheck lim;
  solve_all(o.system, [&] { lim = incompressible_limit_check(sys, default_registry(), freqs); });
  if (table) {
    print_results(o.system, res);
    print_limit(lim);
  }
  std::string json_text, csv_text;
  if (!o.json_out.empty()) {
    nlohmann::json out;
    out["system"] = o.system;
    out["frequencies_hz"] = freqs;
    out["order"] = {{"body", res.front().body_modes}, {"wheel_station", kWheelStationModes}};
    out["absent_body_modes"] = absent_body_modes(res.front().body_modes);
    out["sign"] = "positive when the circuit stiffens or damps the mode";
    out["units"] = {
        {"frequencies_hz", "Hz"},
        {"stiffness",
         {{"bounce", "N m^-1"}, {"pitch", "N m rad^-1"}, {"roll", "N m rad^-1"}, {"warp", "N m^3"}}},
        {"damping",
         {{"bounce", "N s m^-1"}, {"pitch", "N m s rad^-1"}, {"roll", "N m s rad^-1"}, {"warp", "N m^3 s"}}},
        {"off_diagonal", "the product of the two modes' units"}};
    out["results"] = to_json(res);
    out["incompressible_limit"] = to_json(lim.numeric);
    if (lim.closed_form) out["paper_closed_form"] = to_json(*lim.closed_form);
    json_text = dump_json(out) + "\n";
  }
  if (!o.csv_out.empty()) csv_text = stiffness_csv(res);
  const FrequencyPlot plot =
      o.plot.dir.empty() ? FrequencyPlot({}) : stiffness_plot(o.system, freqs, res, lim.numeric);
  draw_and_write(&plot, o.plot, {{o.json_out, json_text}, {o.csv_out, csv_text}});
  return 0;
}

}  // namespace

void add_stiffness_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<StiffnessOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stiffness", "Added mode stiffness and damping of a system's network (body, wheel stations)");
  cmd->add_option("SYSTEM", o->system, "System JSON file with a netlist")->required();
  add_frequency_options(cmd, o->freq);  // neither given: 1 Hz
  add_set_option(cmd, o->sets);
  add_operating_point_option(cmd, o->operating_point);
  add_json_option(cmd, o->json_out);
  cmd->add_option("--csv", o->csv_out, "Write every matrix entry as CSV to FILE");
  cmd->add_flag("--quiet", o->quiet, "Do not print the tables");
  add_plot_options(cmd, o->plot, "K(f) and C(f) per mode", /*complex_results=*/false);
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
