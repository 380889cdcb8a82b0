// hydronet transient FILE: the time-domain response of a system to road events
// (or of a netlist to its sources' waveforms), integrated by SUNDIALS IDA
// (core/analysis/transient.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <hydronet/analysis/transient.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct TransientCliOptions {
  std::string file, compare, outputs, json_out, csv_out, plot_dir, model = "nonlinear",
                                                                   operating_point = "given";
  std::vector<std::string> inputs, sets, initial;
  double t_end = 0, dt = 0, rtol = 1e-6, speed_kmh = 0;
  int segments = 0, max_order = 2;
  long max_steps = 10000000;
  bool quiet = false, list_outputs = false, lift_off = false;
};

struct Summary {
  double min, max, t_min, t_max, rms, last;
};

Summary summarise(const std::vector<double>& t, const std::vector<double>& v) {
  Summary s{v[0], v[0], t[0], t[0], 0, v.back()};
  double integral = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] < s.min) s.min = v[k], s.t_min = t[k];
    if (v[k] > s.max) s.max = v[k], s.t_max = t[k];
    if (k > 0) integral += 0.5 * (v[k] * v[k] + v[k - 1] * v[k - 1]) * (t[k] - t[k - 1]);
  }
  const double span = t.back() - t.front();
  s.rms = span > 0 ? std::sqrt(integral / span) : std::fabs(v[0]);
  return s;
}

void print_table(const TransientResult& r, const std::string& file) {
  std::printf("# transient of %s: %zu samples to t = %g s (%ld steps)%s\n", file.c_str(), r.time.size(),
              r.time.empty() ? 0.0 : r.time.back(), r.steps, r.complete ? "" : ", INCOMPLETE");
  std::printf("%-40s %14s %10s %14s %10s %14s %14s  %s\n", "output", "min", "t_min [s]", "max", "t_max [s]",
              "rms", "final", "unit");
  if (r.time.empty()) return;
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const Summary s = summarise(r.time, r.values[i]);
    std::printf("%-40s %14.6e %10.4f %14.6e %10.4f %14.6e %14.6e  %s\n", r.names[i].c_str(),
                table_value(s.min), s.t_min, table_value(s.max), s.t_max, table_value(s.rms),
                table_value(s.last), r.units[i].c_str());
  }
}

std::string to_csv(const TransientResult& r) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "t_s";
  for (const auto& n : r.names) csv << ',' << n;
  csv << '\n';
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    csv << r.time[k];
    for (const auto& v : r.values) csv << ',' << v[k];
    csv << '\n';
  }
  return csv.str();
}

nlohmann::json to_json(const TransientResult& r, const TransientCliOptions& o, const TransientOptions& opts) {
  nlohmann::json out;
  out["file"] = o.file;
  out["inputs"] = o.inputs;
  out["t_end"] = opts.t_end;
  out["rtol"] = opts.rtol;
  out["model"] = opts.model;
  if (!opts.initial.empty()) out["initial"] = opts.initial;
  out["complete"] = r.complete;
  if (!r.complete) out["failure"] = r.failure;
  out["steps"] = r.steps;
  out["time"] = r.time;
  nlohmann::json units = {{"time", "s"}}, values = nlohmann::json::object();
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    units[r.names[i]] = r.units[i];
    values[r.names[i]] = r.values[i];
  }
  out["units"] = units;
  out["outputs"] = values;
  return out;
}

int list_outputs(const std::vector<TransientOutputInfo>& infos) {
  for (const auto& info : infos)
    std::printf("%-40s %s%s\n", info.name.c_str(), info.unit.c_str(),
                info.is_default ? "" : "  (on request)");
  return 0;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// The same inputs on two systems: peaks and RMS side by side.
void print_comparison(const TransientResult& a, const TransientResult& b, const TransientCliOptions& o) {
  std::printf("# transient of %s vs %s: the same inputs, to t = %g s (%ld and %ld steps)%s\n", o.file.c_str(),
              o.compare.c_str(), a.time.empty() ? 0.0 : a.time.back(), a.steps, b.steps,
              a.complete && b.complete ? "" : ", INCOMPLETE");
  std::printf("%-40s %14s %14s %9s %14s %14s  %s\n", "output", ("peak " + stem(o.file)).c_str(),
              ("peak " + stem(o.compare)).c_str(), "change", ("rms " + stem(o.file)).c_str(),
              ("rms " + stem(o.compare)).c_str(), "unit");
  if (a.time.empty() || b.time.empty()) return;
  for (std::size_t i = 0; i < a.names.size(); ++i) {
    const auto it = std::find(b.names.begin(), b.names.end(), a.names[i]);
    if (it == b.names.end()) continue;
    const std::size_t j = static_cast<std::size_t>(it - b.names.begin());
    const Summary sa = summarise(a.time, a.values[i]), sb = summarise(b.time, b.values[j]);
    const double pa = std::max(std::fabs(sa.min), std::fabs(sa.max)),
                 pb = std::max(std::fabs(sb.min), std::fabs(sb.max));
    char change[32] = "-";
    // A peak at the rounding level of the other (a symmetric output of one system) has no ratio.
    if (pa > 1e-9 * std::max(pa, pb)) std::snprintf(change, sizeof change, "%+.1f%%", 100.0 * (pb - pa) / pa);
    std::printf("%-40s %14.6e %14.6e %9s %14.6e %14.6e  %s\n", a.names[i].c_str(), table_value(pa),
                table_value(pb), change, table_value(sa.rms), table_value(sb.rms), a.units[i].c_str());
  }
}

// Both runs' series, as STEM:OUTPUT columns; a run that ended early leaves its cells empty.
std::string to_csv(const TransientResult& a, const TransientResult& b, const TransientCliOptions& o) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "t_s";
  for (const auto& n : a.names) csv << ',' << stem(o.file) << ':' << n;
  for (const auto& n : b.names) csv << ',' << stem(o.compare) << ':' << n;
  csv << '\n';
  const TransientResult& longer = a.time.size() >= b.time.size() ? a : b;
  for (std::size_t k = 0; k < longer.time.size(); ++k) {
    csv << longer.time[k];
    for (const TransientResult* r : {&a, &b})
      for (const auto& v : r->values) {
        csv << ',';
        if (k < v.size()) csv << v[k];
      }
    csv << '\n';
  }
  return csv.str();
}

// A system with the --set overrides that belong to it: with --compare an
// override may belong to one system only, but to at least one.
System compare_system(const std::string& path, const TransientCliOptions& o) {
  System s = System::load(path);
  for (const auto& a : o.sets) try {
      s.set_from_string(a);
    } catch (const InputError&) {
      System other = System::load(path == o.file ? o.compare : o.file);
      other.set_from_string(a);  // the standard message when it belongs to neither
    }
  if (o.segments > 0) s.set_lumped_segments(o.segments);
  return at_operating_point(s, o.operating_point);
}

void plot(const std::string& dir, const std::string& json_text) {
  // The figures from the JSON document (tools/plot_transient.py), after the
  // other outputs: a plotting failure leaves them written and says so.
  make_output_dir(dir, "--plot");
  const std::string data = (std::filesystem::path(dir) / "transient.json").string();
  write_outputs({{data, json_text}});
  const std::vector<std::string> args{python_interpreter(), tool_path("plot_transient.py"), data, dir};
  if (run_program(args, /*quiet=*/true) != 0)
    throw InputError("--plot " + dir + ": the plotting script failed (" + args[1] +
                     "); is python3-matplotlib installed? (tools/setup.sh)");
}

int run_compare(const TransientCliOptions& o, const TransientInputs& inputs, const TransientOptions& opts,
                bool table) {
  if (file_kind(o.compare) == FileKind::Netlist || file_kind(o.file) == FileKind::Netlist)
    throw InputError::for_field("compare",
                                o.compare + ": --compare takes two systems (or vehicles), not a netlist");
  if (o.list_outputs)
    throw InputError::for_field("compare", "--list-outputs lists one file's outputs: drop --compare");
  TransientResult a, b;
  for (auto [path, r] : {std::pair{&o.file, &a}, std::pair{&o.compare, &b}}) {
    const SystemModel model = compare_system(*path, o).build(default_registry());
    solve_all(*path, [&, r = r] { *r = transient(model, inputs, opts); });
  }
  if (table) print_comparison(a, b, o);
  TransientCliOptions ob = o;
  ob.file = o.compare;
  // Each document once: both go under "systems", and each is its own plot's data.
  const nlohmann::json da = to_json(a, o, opts), db = to_json(b, ob, opts);
  write_outputs({{o.json_out, o.json_out.empty() ? "" : dump_json({{"systems", {da, db}}}) + "\n"},
                 {o.csv_out, o.csv_out.empty() ? "" : to_csv(a, b, o)}});
  if (!o.plot_dir.empty()) {
    plot((std::filesystem::path(o.plot_dir) / stem(o.file)).string(), dump_json(da) + "\n");
    plot((std::filesystem::path(o.plot_dir) / stem(o.compare)).string(), dump_json(db) + "\n");
  }
  std::fflush(stdout);
  if (!a.complete) throw InputError(o.file + ": transient: " + a.failure);
  if (!b.complete) throw InputError(o.compare + ": transient: " + b.failure);
  return 0;
}

int run(const TransientCliOptions& o) {
  const bool system = file_kind(o.file) != FileKind::Netlist;  // a system or a vehicle
  TransientOptions opts;
  opts.t_end = o.t_end;
  opts.dt_output = o.dt;
  opts.rtol = o.rtol;
  opts.max_order = o.max_order;
  opts.max_steps = o.max_steps;
  opts.outputs = split_list(o.outputs);
  opts.model = o.model;
  opts.initial = o.initial;
  opts.tyre_lift_off = o.lift_off;
  const std::string plot_data =
      o.plot_dir.empty() ? "" : (std::filesystem::path(o.plot_dir) / "transient.json").string();
  const bool table =
      !o.list_outputs &&
      prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}, {"--plot", plot_data}}, o.quiet);
  TransientInputs inputs = parse_transient_inputs(o.inputs);
  inputs.speed_kmh = o.speed_kmh;
  if (!o.list_outputs && o.t_end == 0)
    throw InputError::for_field("t_end", "the end time is required (--t-end T, in s)");
  if (!o.list_outputs) check_transient_options(opts);
  if (!o.compare.empty()) return run_compare(o, inputs, opts, table);
  TransientResult r;
  if (system) {
    const System sys = at_operating_point(load_system(o.file, o.sets, o.segments), o.operating_point);
    const SystemModel model = sys.build(default_registry());
    if (o.list_outputs) return list_outputs(transient_outputs(model));
    solve_all(o.file, [&] { r = transient(model, inputs, opts); });
  } else {
    const Netlist nl = load_with_overrides(o.file, o.sets);
    BuildOptions b;
    b.distributed_as_lumped_segments = o.segments > 0 ? o.segments : 4;
    const Network net = nl.build(default_registry(), b);
    if (o.list_outputs) return list_outputs(transient_outputs(net));
    solve_all(o.file, [&] { r = transient(net, inputs, opts); });
  }
  if (table) print_table(r, o.file);
  const std::string json_text = dump_json(to_json(r, o, opts)) + "\n";
  const std::string csv_text = o.csv_out.empty() ? "" : to_csv(r);
  write_outputs({{o.json_out, o.json_out.empty() ? "" : json_text}, {o.csv_out, csv_text}});
  if (!o.plot_dir.empty()) plot(o.plot_dir, json_text);
  // The samples up to a failure are written (JSON "complete": false), then the error.
  std::fflush(stdout);
  if (!r.complete) throw InputError(o.file + ": transient: " + r.failure);
  return 0;
}

}  // namespace

void add_transient_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<TransientCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "transient",
      "Time-domain response of a system to road events, or of a netlist to source waveforms (IDA)");
  cmd->add_option("FILE", o->file, "System (or vehicle) JSON file, or a netlist")->required();
  cmd->add_option("--input", o->inputs,
                  "A road event bump|pothole|ramp:height=H,length=L,start=S,track=left|right|both, "
                  "table:file=CSV; a lateral acceleration turn|step_steer|sine_dwell|fishhook:ay=A,... or "
                  "ay_table:file=CSV; or SOURCE=step|pulse|sine|table:... (repeatable)");
  cmd->add_option("--compare", o->compare,
                  "A second system run with the same inputs: peaks and RMS side by side (--json: both "
                  "documents under \"systems\"; --csv: STEM:OUTPUT columns; --plot: DIR/STEM/ each)");
  cmd->add_option("--t-end", o->t_end, "End time [s]");
  cmd->add_option("--dt", o->dt, "Output interval [s] (default: t-end/1000)");
  cmd->add_option("--rtol", o->rtol, "Relative tolerance of the integration (default 1e-6)");
  cmd->add_option("--max-order", o->max_order,
                  "Highest BDF order 1..5 (default 2, A-stable: steps over the lines' kHz modes)");
  cmd->add_option("--model", o->model,
                  "nonlinear (default: the components' time-domain laws, e.g. the turbulent Orifice, the "
                  "Accumulator's gas) or linear (every component linearised, as in the frequency domain)");
  cmd->add_option("--initial", o->initial,
                  "Initial deviation NAME=VALUE (SI) of a state: pressure.NODE, flow.UNKNOWN or a DOF "
                  "(repeatable)");
  cmd->add_option("--max-steps", o->max_steps,
                  "Integration steps before the run is called failed (default 1e7)");
  cmd->add_option("--outputs", o->outputs,
                  "Outputs NAME1,NAME2,... (default: the vehicle's; --list-outputs)");
  cmd->add_flag("--lift-off", o->lift_off,
                "Tyres leave the ground when their total load reaches zero (lift.<tyre> outputs)");
  cmd->add_flag("--list-outputs", o->list_outputs, "List the outputs this file can report and stop");
  cmd->add_option("--speed-kmh", o->speed_kmh,
                  "Forward speed [km/h] (default: the system's operating point)");
  cmd->add_option("--segments", o->segments,
                  "Lumped segments per distributed line (default: the system's; 4)")
      ->check(CLI::Range(1, 1000));
  add_set_option(cmd, o->sets);
  add_operating_point_option(cmd, o->operating_point);
  add_json_option(cmd, o->json_out, "Write the time series as JSON to FILE");
  cmd->add_option("--csv", o->csv_out, "Write the time series as CSV to FILE (a row per sample)");
  cmd->add_option("--plot", o->plot_dir, "Plot the time series (PNG and SVG) into DIR");
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
