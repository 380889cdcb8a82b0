// hydronet modes SYSTEM: natural frequencies, damping ratios and mode shapes.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <hydronet/analysis/results.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct ModesOptions {
  std::string system, json_out, csv_out;
  std::vector<std::string> sets;
  std::string operating_point = "given";
  bool undamped = false, quiet = false;
  int segments = 0;
};

void print_table(const ModesOptions& o, const SystemModel& model, const std::vector<Mode>& modes) {
  const VehicleModel& v = model.vehicle;
  std::printf("# %s modes of %s (%d vehicle DOF%s)\n", o.undamped ? "undamped" : "damped", o.system.c_str(),
              v.num_dofs(),
              model.has_network() ? (", network lumped with " + std::to_string(model.lumped_segments) +
                                     " segments per distributed line")
                                        .c_str()
                                  : "");
  std::printf("%4s %12s %10s  %-18s %s\n", "#", "f [Hz]", "zeta", "dominant DOF", "shape (|x|, normalised)");
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Mode& m = modes[k];
    std::string shape;
    for (int j = 0; j < v.num_dofs(); ++j) {
      if (std::abs(m.shape[j]) < 0.05) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s %.2f", shape.empty() ? "" : ", ", v.dofs[j].c_str(),
                    std::abs(m.shape[j]));
      shape += buf;
    }
    // Rounding leaves |zeta| ~ 1e-12 on undamped modes: show 0.
    const double zeta = std::abs(m.damping_ratio) < 5e-10 ? 0.0 : m.damping_ratio;
    std::printf("%4zu %12.4f %10.4f  %-18s %s\n", k + 1, table_value(m.frequency_hz), table_value(zeta),
                m.dominant_dof.c_str(), shape.c_str());
  }
  if (modes.empty())
    std::printf("# no oscillatory mode: every mode is overdamped (real eigenvalues)%s\n",
                o.undamped ? "" : "; --undamped gives the natural frequencies");
}

// One row per mode; the shape as |x| and arg x [deg] per vehicle DOF.
std::string modes_csv(const std::vector<Mode>& modes, const std::vector<std::string>& dofs) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "mode,frequency_hz,damping_ratio,dominant_dof";
  for (const auto& d : dofs) csv << ",abs_" << d << ",arg_deg_" << d;
  csv << '\n';
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Mode& m = modes[k];
    csv << k + 1 << ',' << table_value(m.frequency_hz) << ',' << table_value(m.damping_ratio) << ','
        << m.dominant_dof;
    for (std::size_t j = 0; j < dofs.size(); ++j)
      csv << ',' << table_value(std::abs(m.shape[j])) << ',' << table_value(phase_deg(m.shape[j]));
    csv << '\n';
  }
  return csv.str();
}

int run(const ModesOptions& o) {
  const bool table = prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}}, o.quiet);
  const System sys = at_operating_point(load_system(o.system, o.sets, o.segments), o.operating_point);
  BuildOptions build_opts;
  build_opts.lossless = o.undamped;
  const SystemModel model = sys.build(default_registry(), build_opts);
  ModeOptions opts;
  opts.undamped = o.undamped;
  std::vector<Mode> modes;
  solve_all(o.system, [&] { modes = compute_modes(model, opts); });
  if (table) print_table(o, model, modes);
  std::string json_text;
  if (!o.json_out.empty()) {
    nlohmann::json out;
    out["system"] = o.system;
    out["undamped"] = o.undamped;
    if (model.has_network()) out["lumped_segments"] = model.lumped_segments;
    out["dofs"] = model.vehicle.dofs;
    out["modes"] = modes_json(modes, model.vehicle.dofs, ModeDetail::Full);
    out["units"] = {{"frequency_hz", "Hz"}, {"damping_ratio", "1"}, {"eigenvalue", "s^-1"}};
    json_text = dump_json(out) + "\n";
  }
  const std::string csv_text = o.csv_out.empty() ? "" : modes_csv(modes, model.vehicle.dofs);
  write_outputs({{o.json_out, json_text}, {o.csv_out, csv_text}});
  return 0;
}

}  // namespace

void add_modes_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<ModesOptions>();
  CLI::App* cmd =
      app.add_subcommand("modes", "Natural frequencies, damping ratios and mode shapes of a system");
  cmd->add_option("SYSTEM", o->system, "System JSON file (or a vehicle file)")->required();
  cmd->add_flag("--undamped", o->undamped, "Undamped modes: no dampers, the network without its resistances");
  cmd->add_option("--segments", o->segments, "Lumped segments per distributed line (default: the system's)")
      ->check(CLI::Range(1, 1000));
  add_set_option(cmd, o->sets);
  add_operating_point_option(cmd, o->operating_point);
  add_json_option(cmd, o->json_out, "Write the modes as JSON to FILE");
  cmd->add_option("--csv", o->csv_out, "Write the modes as CSV to FILE (one row per mode)");
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
