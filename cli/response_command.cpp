// hydronet response: random-road ride and handling indexes of one system, or
// two side by side (the paper's Tables 1 and 2), with JSON, PSD CSV and plots.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {

struct ResponseOptions {
  std::string system, compare, json_out, csv_out, csv_psd, plot_dir;
  std::vector<std::string> sets;
  std::string operating_point = "given";
  double speed_kmh = 0;  // 0: the system's operating point
  bool speed_given = false;
  std::string road = "gravel";
  std::string coherence = "isotropic";
  double f_min_hz = 0.5, f_max_hz = 80.0;
  bool quiet = false;
};

struct Run {
  std::string file;
  RandomResponse r;
  std::optional<double> roll_hz;             // none when no mode is dominated by roll (a quarter car)
  std::map<std::string, std::string> units;  // metric key -> unit
  double speed_kmh = 0;
};

Run run_one(const std::string& path, const std::vector<std::string>& sets, const ResponseOptions& o) {
  System sys = System::load(path);
  for (const auto& a : sets) {
    try {
      sys.set_from_string(a);
    } catch (const InputError&) {
      // With --compare an override may belong to one system only.
    }
  }
  sys = at_operating_point(sys, o.operating_point);
  const SystemModel m = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  Run run;
  run.file = path;
  for (const MetricInfo& mi : random_response_metrics(m.vehicle)) run.units[mi.key] = mi.unit;
  run.speed_kmh = o.speed_kmh > 0 ? o.speed_kmh : m.operating_point.speed_kmh;
  const RoadInputs road(m.vehicle, RoadSpectrum::parse(o.road), run.speed_kmh / 3.6,
                        parse_coherence(o.coherence));
  RandomResponseOptions ro;
  ro.f_min_hz = o.f_min_hz;
  ro.f_max_hz = o.f_max_hz;
  try {
    run.r = random_response(m, road, ro);
    run.roll_hz = undamped_roll_frequency_hz(sys, default_registry());
  } catch (const SingularError& e) {
    throw InputError(path + ": " + e.what());
  }
  return run;
}

std::string sys_label(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// Checks the options before any solve: a typo should not cost one.
void validate(const ResponseOptions& o) {
  RandomResponseOptions band;
  band.f_min_hz = o.f_min_hz;
  band.f_max_hz = o.f_max_hz;
  check_random_response_options(band);
  // speed_kmh = 0 means "the system's operating point" only when the option is absent.
  if (o.speed_given) check_speed_kmh(o.speed_kmh);
  (void)RoadSpectrum::parse(o.road);
  (void)parse_coherence(o.coherence);
  // Every override must belong to at least one system.
  for (const auto& a : o.sets) {
    bool used = false;
    for (const std::string& path : {o.system, o.compare}) {
      if (path.empty()) continue;
      System s = System::load(path);
      try {
        s.set_from_string(a);
        used = true;
      } catch (const InputError&) {
      }
    }
    if (!used) {
      System s = System::load(o.system);
      s.set_from_string(a);  // throws the standard message
    }
  }
}

using Rows = std::vector<std::pair<std::string, std::string>>;  // metric key, label

void print_table(const std::vector<Run>& runs, const char* title, const Rows& rows) {
  const Run& a = runs[0];
  std::printf("\n%s\n%-30s", title, "index (RMS)");
  for (const Run& r : runs) std::printf(" %16s", sys_label(r.file).c_str());
  if (runs.size() == 2) std::printf(" %10s", "change");
  std::printf("\n");
  for (const auto& row : rows) {
    if (!a.r.rms.count(row.first)) continue;
    std::printf("%-30s", row.second.c_str());
    for (const Run& r : runs) {
      auto it = r.r.rms.find(row.first);
      if (it == r.r.rms.end())
        std::printf(" %16s", "-");
      else
        std::printf(" %16.5e", table_value(it->second));
    }
    if (runs.size() == 2 && runs[1].r.rms.count(row.first)) {
      const double x0 = a.r.rms.at(row.first), x1 = runs[1].r.rms.at(row.first);
      if (x0 != 0) std::printf(" %9.1f%%", 100.0 * (x1 - x0) / x0);
    }
    std::printf("\n");
  }
}

// Table layout of the paper: Table 1 (body and corner indexes), Table 2 (wheel-station modes).
void print_tables(const ResponseOptions& o, const std::vector<Run>& runs) {
  const Run& a = runs[0];
  // Each label ends with the unit the library states for its metric.
  auto unit = [&](const std::string& key) {
    const auto it = a.units.find(key);
    return " [" + (it == a.units.end() || it->second.empty() ? std::string("1") : it->second) + "]";
  };
  Rows rows = {{"roll_angle", "RAD body roll" + unit("roll_angle")},
               {"suspension_roll_angle", "suspension roll" + unit("suspension_roll_angle")},
               {"pitch_angle", "PAD pitch" + unit("pitch_angle")},
               {"heave_acceleration", "SMA heave accel." + unit("heave_acceleration")},
               {"a_w", "a_w ISO 2631" + unit("a_w")}};
  for (const auto& kv : a.r.rms)
    if (kv.first.rfind("sws.", 0) == 0)
      rows.push_back({kv.first, "SWS " + kv.first.substr(4) + unit(kv.first)});
  for (const auto& kv : a.r.rms)
    if (kv.first.rfind("dlc.", 0) == 0)
      rows.push_back({kv.first, "DLC " + kv.first.substr(4) + unit(kv.first)});
  Rows rows2;
  for (const auto& m : WheelStations::mode_names()) {
    const std::string key = "wheel_station_mode_displacement." + m;
    rows2.push_back({key, "disp. " + m + unit(key)});
  }
  for (const auto& m : WheelStations::mode_names()) {
    const std::string key = "wheel_station_mode_force." + m;
    rows2.push_back({key, "force " + m + unit(key)});
  }
  std::printf("# random-road response at %g km/h on %s, left/right coherence %s, RMS over %g-%g Hz\n",
              a.speed_kmh, RoadSpectrum::parse(o.road).description().c_str(), o.coherence.c_str(), o.f_min_hz,
              o.f_max_hz);
  for (const Run& r : runs) {
    // Only the modes the vehicle has: a quarter car has no roll mode.
    char roll[64] = "";
    if (r.roll_hz) std::snprintf(roll, sizeof roll, ", body roll mode %.3f Hz", *r.roll_hz);
    std::printf("# %s: %d frequencies, %s (last refinement changed the RMS values by %.2g %%)%s\n",
                r.file.c_str(), r.r.grid_points, r.r.converged ? "converged" : "NOT converged",
                100 * r.r.last_change, roll);
  }
  print_table(runs, "Table 1: ride and handling indexes", rows);
  if (a.r.rms.count("wheel_station_mode_displacement.bounce"))
    print_table(runs, "Table 2: wheel-station modes", rows2);
}

std::string response_json(const ResponseOptions& o, const std::vector<Run>& runs) {
  json out;
  out["inputs"] = {{"speed_kmh", runs[0].speed_kmh},
                   {"road", o.road},
                   {"road_description", RoadSpectrum::parse(o.road).description()},
                   {"coherence", o.coherence},
                   {"band_hz", {o.f_min_hz, o.f_max_hz}}};
  json systems = json::array();
  for (const Run& r : runs) {
    json loads = json::object();
    for (const auto& kv : r.r.static_load) loads[kv.first] = kv.second;
    json units = json::object();  // metric key -> unit, as the table states them
    for (const auto& kv : r.r.rms) {
      const auto it = r.units.find(kv.first);
      units[kv.first] = it == r.units.end() || it->second.empty() ? "1" : it->second;
    }
    json modes = json::object();
    if (r.roll_hz) modes["body_roll_frequency_hz"] = *r.roll_hz;
    systems.push_back(
        {{"system", r.file},
         {"rms", rms_json(r.r.rms, RmsLayout::Nested)},
         {"units", {{"rms", units}, {"static_tyre_load_n", "N"}, {"body_roll_frequency_hz", "Hz"}}},
         {"static_tyre_load_n", loads},
         {"modes", modes},
         {"grid",
          {{"points", r.r.grid_points}, {"converged", r.r.converged}, {"last_change", r.r.last_change}}}});
  }
  if (runs.size() == 1) {
    json one = systems[0];
    one["inputs"] = out["inputs"];
    out = one;
  } else {
    out["systems"] = systems;
    // Convenience: the first system's keys at the top level.
    out["rms"] = systems[0]["rms"];
    out["modes"] = systems[0]["modes"];
    out["units"] = systems[0]["units"];
  }
  return dump_json(out, 1) + "\n";
}

// One row per system and metric: the RMS indexes of the tables.
std::string rms_csv(const std::vector<Run>& runs) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "system,metric,rms,unit\n";
  for (const Run& r : runs)
    for (const auto& kv : r.r.rms) {
      const auto it = r.units.find(kv.first);
      csv << sys_label(r.file) << ',' << kv.first << ',' << kv.second << ','
          << (it == r.units.end() || it->second.empty() ? "1" : it->second) << '\n';
    }
  return csv.str();
}

// One row per system and frequency (the grids may differ after refinement).
std::string psd_csv(const std::vector<Run>& runs) {
  const Run& a = runs[0];
  std::ostringstream csv;
  csv.precision(10);
  csv << "system,frequency_hz";
  for (const auto& kv : a.r.psd) csv << ',' << kv.first;
  csv << '\n';
  for (const Run& r : runs)
    for (std::size_t k = 0; k < r.r.psd_freqs_hz.size(); ++k) {
      csv << sys_label(r.file) << ',' << r.r.psd_freqs_hz[k];
      for (const auto& kv : a.r.psd) {
        auto it = r.r.psd.find(kv.first);
        csv << ',';
        if (it != r.r.psd.end()) csv << it->second[k];
      }
      csv << '\n';
    }
  return csv.str();
}

int run(const ResponseOptions& o) {
  validate(o);
  const std::string csv_path = !o.csv_psd.empty() ? o.csv_psd
                               : !o.plot_dir.empty()
                                   ? (std::filesystem::path(o.plot_dir) / "psd.csv").string()
                                   : "";
  const bool table = prepare_outputs(
      {{"--json", o.json_out}, {"--csv", o.csv_out}, {o.csv_psd.empty() ? "--plot" : "--csv-psd", csv_path}},
      o.quiet);
  std::vector<Run> runs{run_one(o.system, o.sets, o)};
  if (!o.compare.empty()) runs.push_back(run_one(o.compare, o.sets, o));
  if (table) print_tables(o, runs);
  // Outputs, all built before any is written.
  const std::string json_text = o.json_out.empty() ? "" : response_json(o, runs);
  const std::string csv_text = csv_path.empty() ? "" : psd_csv(runs);
  const std::string rms_text = o.csv_out.empty() ? "" : rms_csv(runs);
  if (!o.plot_dir.empty()) make_output_dir(o.plot_dir, "--plot");
  write_outputs({{o.json_out, json_text}, {o.csv_out, rms_text}, {csv_path, csv_text}});
  if (!o.plot_dir.empty()) {
    const std::vector<std::string> args{python_interpreter(), tool_path("plot_response.py"), csv_path,
                                        o.plot_dir};
    if (run_program(args, /*quiet=*/false) != 0)
      throw InputError("--plot: the plotting script failed (" + join(args, " ") +
                       "); is python3-matplotlib installed? (tools/setup.sh)");
  }
  return 0;
}

}  // namespace

void add_response_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<ResponseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "response", "Random-road RMS indexes (Tables 1-2 of Ding et al. 2016), PSDs and plots");
  cmd->add_option("SYSTEM", o->system, "System JSON file")->required();
  CLI::Option* speed = cmd->add_option("--speed-kmh", o->speed_kmh,
                                       "Forward speed [km/h] (default: the system's operating point)");
  cmd->add_option("--road", o->road, "gravel | iso8608:A..H | table:FILE (default gravel)");
  cmd->add_option("--coherence", o->coherence, "Left/right track coherence: isotropic | full | none");
  cmd->add_option("--compare", o->compare, "A second system, shown side by side with the relative change");
  cmd->add_option("--band-hz", o->f_min_hz, "Lower end of the RMS band [Hz] (default 0.5)");
  cmd->add_option("--band-max-hz", o->f_max_hz, "Upper end of the RMS band [Hz] (default 80)");
  add_set_option(cmd, o->sets, "Override a named parameter NAME=VALUE in the system(s) (repeatable)");
  add_operating_point_option(cmd, o->operating_point);
  add_json_option(cmd, o->json_out);
  cmd->add_option("--csv", o->csv_out, "Write the RMS indexes as CSV to FILE (system, metric, rms, unit)");
  cmd->add_flag("--quiet", o->quiet, "Do not print the tables");
  cmd->add_option("--csv-psd", o->csv_psd, "Write the output PSDs as CSV to FILE");
  cmd->add_option("--plot", o->plot_dir,
                  "Write PNG and SVG plots of the PSDs to DIR (uses --csv-psd or DIR/psd.csv)");
  commands.add(cmd, [o, speed] {
    o->speed_given = speed->count() > 0;
    return run(*o);
  });
}

}  // namespace hydronet::cli
