// hydronet sweep | merge | select: full-factorial design sweeps of the
// random-road indexes, sharded runs and their merge, feasible-set selection
// and the best compromise (Ding et al. 2016 sec. 5.4). See docs/design-study.md.
//
// Exit codes: 0 done; 2 bad input; 3 results written but some points failed;
// 4 unfinished on purpose (--budget), checkpoint kept; 130 interrupted
// (SIGINT/SIGTERM), checkpoint kept. Continue both with --resume.
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/command.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<long long> g_first_signal_ns{0};
long long monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}
extern "C" void on_signal(int sig) {
  const long long now = monotonic_ns();
  if (!g_interrupted.exchange(true)) {
    g_first_signal_ns = now;
    return;
  }
  // A second Ctrl-C ends the process at once; one that follows the first within
  // 0.5 s is the same interrupt (`timeout` signals the process and its group).
  if (now - g_first_signal_ns > 500000000LL) {
    remove_live_temporaries();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  SignalGuard() {
    g_interrupted = false;
    old_int = std::signal(SIGINT, on_signal);
    old_term = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

// Progress bar with rate and ETA on stderr, redrawn at most 10 times a second.
class Progress {
 public:
  Progress(bool enabled, long total, long already)
      : on_(enabled), total_(total), done_(already), start_done_(already) {
    start_ = last_ = std::chrono::steady_clock::now();
  }
  void step() {
    ++done_;
    const auto now = std::chrono::steady_clock::now();
    if (!on_ || (now - last_ < std::chrono::milliseconds(100) && done_ < total_)) return;
    last_ = now;
    const double t = std::chrono::duration<double>(now - start_).count();
    const double rate = t > 0 ? static_cast<double>(done_ - start_done_) / t : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    const int width = 30;
    const int fill = total_ > 0
                         ? static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(total_))
                         : width;
    std::string bar(static_cast<std::size_t>(fill), '#');
    bar.resize(width, '.');
    char eta_text[32];
    if (eta < 60)
      std::snprintf(eta_text, sizeof eta_text, "%.0f s", eta);
    else if (eta < 3600)
      std::snprintf(eta_text, sizeof eta_text, "%d min %02d s", static_cast<int>(eta) / 60,
                    static_cast<int>(eta) % 60);
    else
      std::snprintf(eta_text, sizeof eta_text, "%d h %02d min", static_cast<int>(eta) / 3600,
                    static_cast<int>(eta) % 3600 / 60);
    std::fprintf(stderr, "\r  %ld/%ld [%s] %3.0f%%  %.1f points/s  ETA %s   ", done_, total_, bar.c_str(),
                 total_ > 0 ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0, rate,
                 eta_text);
    std::fflush(stderr);
    drawn_ = true;
  }
  void end() {
    if (drawn_) std::fprintf(stderr, "\n");
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  long new_points() const { return done_ - start_done_; }

 private:
  bool on_;
  long total_, done_, start_done_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string point_label(const SweepResult& r, long index) {
  std::string s;
  const std::vector<double> v = r.point_values(index);
  for (std::size_t k = 0; k < v.size(); ++k)
    s += (k ? ", " : "") + r.variables[k].name + "=" + short_number(v[k]);
  return s.empty() ? "the system as given" : s;
}

// The plotting script with an argument vector (no shell: any file name is safe).
void run_plot(const std::string& json_path, const std::string& dir) {
  const std::string script = tool_path("plot_sweep.py");
  const std::vector<std::string> args{python_interpreter(), script, json_path, dir};
  if (run_program(args, /*quiet=*/true) != 0)
    throw InputError("--plot: the plotting script failed (" + join(args, " ") +
                     "); is python3-matplotlib installed? (tools/setup.sh)");
}

// Output and selection options shared by sweep, merge and select.
struct OutputOptions {
  std::string json, csv, plot_dir;
  bool quiet = false;
};

struct SelectionOptions {
  std::vector<std::string> limits;
  std::string group_by, select_metrics;
};

struct SweepCommandOptions {
  std::string system;
  std::vector<std::string> vary, sets;
  std::string metrics;
  std::string road = "gravel", coherence = "isotropic";
  double speed_kmh = 0, f_min_hz = 0.5, f_max_hz = 80.0, tolerance = 1e-3;
  int jobs = 0;  // 0: every core
  long budget = -1;
  std::string shard, checkpoint;
  bool resume = false, progress = false, no_progress = false;
  OutputOptions out;
  SelectionOptions select;
};

struct MergeOptions {
  std::vector<std::string> inputs;
  OutputOptions out;
  SelectionOptions select;
};

struct SelectOptions {
  std::string input;
  OutputOptions out;
  SelectionOptions select;
};

// The library names call arguments by field; the user typed these flags.
int report(const InputError& e) {
  print_input_error(e, {{"variables", "--vary"},
                        {"metrics", "--metrics"},
                        {"speed_kmh", "--speed-kmh"},
                        {"band_hz", "--band-hz / --band-max-hz"},
                        {"tolerance", "--tolerance"},
                        {"jobs", "--jobs"},
                        {"budget", "--budget"},
                        {"shard", "--shard"},
                        {"resume", "--resume"},
                        {"checkpoint", "--checkpoint"},
                        {"limits", "--limit"},
                        {"group_by", "--group-by"},
                        {"selection_metrics", "--select-metrics"}});
  return 2;
}

// Runs `f`, printing an InputError with the flag of its field (exit 2).
template <class F>
CommandSet::Run reporting(F f) {
  return [f]() {
    try {
      return f();
    } catch (const InputError& e) {
      return report(e);
    }
  };
}

void add_selection_options(CLI::App* c, SelectionOptions& o) {
  c->add_option("--limit", o.limits, "Upper limit METRIC<=VALUE defining the feasible set (repeatable)");
  c->add_option("--group-by", o.group_by,
                "Select the best compromise separately for each value of this variable");
  c->add_option("--select-metrics", o.select_metrics,
                "Indexes normalised for the best compromise, M1,M2,... (default: every metric of the sweep)");
}

void add_output_options(CLI::App* c, OutputOptions& o) {
  c->add_option("--json", o.json, "Write the result (format hydronet-sweep/1) to FILE");
  c->add_option("--csv", o.csv, "Write one CSV row per point to FILE");
  c->add_option("--plot", o.plot_dir,
                "Draw the design-study figures (PNG and SVG) into DIR (tools/plot_sweep.py)");
  c->add_flag("--quiet", o.quiet,
              "Print the header, the summary and the best compromise, not the table of metrics");
}

SelectionSpec selection_spec(const SelectionOptions& o) {
  SelectionSpec s;
  for (const auto& l : o.limits) s.limits.push_back(SweepLimit::parse(l));
  s.group_by = o.group_by;
  s.metrics = split_list(o.select_metrics);
  return s;
}

// The range of every metric and where its minimum is.
void print_metric_ranges(const SweepResult& r) {
  std::printf("\n%-36s %12s %12s  %s\n", "metric", "min", "max", "minimum at");
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {
    double lo = INFINITY, hi = -INFINITY;
    long at = -1;
    for (const auto& p : r.points) {
      if (!p.ok()) continue;
      if (p.metrics[k] < lo) {
        lo = p.metrics[k];
        at = p.index;
      }
      hi = std::max(hi, p.metrics[k]);
    }
    if (at < 0) continue;
    const std::string name = r.metrics[k].key + " [" + r.metrics[k].unit + "]";
    std::printf("%-36s %12.5e %12.5e  %s\n", name.c_str(), lo, hi, point_label(r, at).c_str());
  }
}

void print_selection(const SweepResult& r) {
  const Selection& s = *r.selection;
  std::printf(
      "\nBest compromise: the feasible point with the largest mean eta = (max - x)/(max - min) over %zu "
      "indexes\n",
      s.metrics.size());
  for (const auto& l : s.spec.limits) std::printf("  limit %s <= %g\n", l.metric.c_str(), l.upper);
  for (const SelectionGroup& g : s.groups) {
    const std::string head = g.has_value ? s.spec.group_by + "=" + short_number(g.value) + ": " : "";
    if (g.best < 0) {
      std::printf("  %sno feasible point\n", head.c_str());
      continue;
    }
    const auto& eta = g.eta.at(g.best);
    double mean = 0;
    for (double e : eta) mean += e / static_cast<double>(eta.size());
    std::printf("  %s%zu feasible; best point %ld (%s), mean eta %.3f\n", head.c_str(), g.feasible.size(),
                g.best, point_label(r, g.best).c_str(), mean);
  }
}

// The JSON file the plotting script reads: --json FILE, else (none, or "-")
// DIR/sweep.json with --plot DIR; "" without --plot.
std::string plot_json_path(const OutputOptions& o) {
  if (o.plot_dir.empty()) return "";
  if (!o.json.empty() && o.json != "-") return o.json;
  return (std::filesystem::path(o.plot_dir) / "sweep.json").string();
}

// The files of the output options (and the checkpoint), checked before any
// work: distinct files, at most one "-" (docs/cli.md, "Output files").
void check_outputs(const OutputOptions& o, const std::string& checkpoint = "") {
  const std::string plot_json = plot_json_path(o);
  (void)prepare_outputs({{"--json", o.json},
                         {"--plot", plot_json == o.json ? "" : plot_json},
                         {"--csv", o.csv},
                         {"--checkpoint", checkpoint}},
                        /*quiet=*/false);
}

// JSON, CSV and plots: all or nothing (a failed plot leaves no result behind).
void write_result(const SweepResult& r, const OutputOptions& o) {
  const std::string json_path = plot_json_path(o);
  if (!o.plot_dir.empty()) make_output_dir(o.plot_dir, "--plot");
  const std::string text = o.json.empty() && json_path.empty() ? "" : dump_json(r.to_json(), 1) + "\n";
  write_outputs({{o.json, o.json.empty() ? "" : text},
                 {json_path == o.json ? "" : json_path, text},
                 {o.csv, o.csv.empty() ? "" : r.to_csv()}});
  if (o.plot_dir.empty()) return;
  try {
    run_plot(json_path, o.plot_dir);
  } catch (const InputError&) {
    for (const std::string& f : {json_path, o.json, o.csv})
      if (!f.empty() && f != "-") std::remove(f.c_str());
    throw;
  }
}

// Selection, the summary on stdout (none when an output is "-": it goes
// there alone), the output files; 3 when points failed.
int finish_sweep(SweepResult& r, const OutputOptions& o, const SelectionOptions& so, const std::string& label,
                 const std::string& time_note) {
  const SelectionSpec ss = selection_spec(so);
  if (!ss.empty()) r.selection = select_points(r, ss);
  long failed = 0, unconverged = 0;
  for (const auto& p : r.points) {
    if (!p.ok())
      ++failed;
    else if (!p.converged)
      ++unconverged;
  }
  if (o.json == "-" || o.csv == "-") {
    write_result(r, o);
    return failed > 0 ? 3 : 0;
  }
  std::printf(
      "# %s of %s: %zu of %ld points%s, %zu metrics\n", label.c_str(), r.system.c_str(), r.points.size(),
      r.num_points,
      r.shard.count > 1
          ? (" (shard " + std::to_string(r.shard.index) + "/" + std::to_string(r.shard.count) + ")").c_str()
          : "",
      r.metrics.size());
  for (const auto& v : r.variables)
    std::printf("#   %s: %zu values, %s .. %s\n", v.name.c_str(), v.values.size(),
                short_number(v.values.front()).c_str(), short_number(v.values.back()).c_str());
  if (!time_note.empty()) std::printf("# %s\n", time_note.c_str());
  std::printf("# %ld failed, %ld with a grid that did not converge\n", failed, unconverged);
  if (!o.quiet) {
    for (const auto& p : r.points)
      if (!p.ok())
        std::printf("point %ld (%s) failed: %s\n", p.index, point_label(r, p.index).c_str(), p.error.c_str());
    print_metric_ranges(r);
  }
  if (r.selection) print_selection(r);
  write_result(r, o);
  return failed > 0 ? 3 : 0;
}

SweepSpec sweep_spec(const SweepCommandOptions& o, bool speed_given) {
  SweepSpec spec;
  spec.system = o.system;
  spec.sets = o.sets;
  for (const auto& v : o.vary) spec.variables.push_back(parse_sweep_variable(v));
  spec.metrics = split_list(o.metrics);
  spec.road = o.road;
  spec.coherence = o.coherence;
  if (speed_given) spec.speed_kmh = o.speed_kmh;
  spec.f_min_hz = o.f_min_hz;
  spec.f_max_hz = o.f_max_hz;
  spec.tolerance = o.tolerance;
  return spec;
}

// Explicit, or beside the first output (DIR/sweep.json with --plot alone).
std::string checkpoint_name(const SweepCommandOptions& o) {
  if (!o.checkpoint.empty()) return o.checkpoint;
  if (!o.out.json.empty() && o.out.json != "-") return o.out.json + ".checkpoint";
  if (!o.out.csv.empty() && o.out.csv != "-") return o.out.csv + ".checkpoint";
  if (!o.out.plot_dir.empty())
    return (std::filesystem::path(o.out.plot_dir) / "sweep.json.checkpoint").string();
  return "";
}

std::string rate_note(long points, double seconds, int jobs, const std::string& tail) {
  char note[256];
  std::snprintf(note, sizeof note, "%ld new points in %.2f s on %d thread%s (%.1f points/s)%s", points,
                seconds, jobs, jobs == 1 ? "" : "s",
                seconds > 0 ? static_cast<double>(points) / seconds : 0.0, tail.c_str());
  return note;
}

int run_sweep(const SweepCommandOptions& o, bool speed_given, const Distribution& dist) {
  const SweepSpec spec = sweep_spec(o, speed_given);
  (void)selection_spec(o.select);  // parse --limit before the work
  SweepRunnerOptions ro;
  ro.jobs = o.jobs;
  ro.budget = o.budget;
  if (!o.shard.empty()) ro.shard = Shard::parse(o.shard);
  ro.distribution = dist;
  ro.resume = o.resume;
  ro.checkpoint = checkpoint_name(o);
  check_outputs(o.out, ro.checkpoint);
  if (o.resume && ro.checkpoint.empty())
    throw InputError("--resume: give --json, --csv or --checkpoint so that the checkpoint has a name");
  ro.cancel = &g_interrupted;
  const SweepEvaluator ev(spec, default_registry());
  // Selection names (--limit, --group-by, --select-metrics) are checked before any work.
  check_selection(ev, selection_spec(o.select));
  // The plot directory may hold the outputs and so the checkpoint.
  if (!o.out.plot_dir.empty()) make_output_dir(o.out.plot_dir, "--plot");

  std::unique_ptr<Progress> progress;
  ro.on_progress = [&](long, long) { progress->step(); };
  SweepRunner runner(ev, ro);
  if (o.resume && !runner.resumed_from_checkpoint() && dist.rank == 0)
    std::fprintf(stderr, "hydronet: note: no checkpoint %s; starting from the beginning\n",
                 runner.checkpoint().c_str());
  if (runner.in_shard() == 0)
    std::fprintf(stderr, "hydronet: note: shard %d/%d holds none of the %ld points\n", runner.shard().index,
                 runner.shard().count, ev.num_points());
  const bool bar = !o.no_progress && (o.progress || isatty(fileno(stderr))) && dist.rank == 0;
  progress = std::make_unique<Progress>(bar, runner.in_shard(), runner.done());
  SweepStatus status;
  {
    SignalGuard guard;
    status = runner.evaluate();
  }
  progress->end();
  const int jobs = runner.jobs();
  std::string note = rate_note(
      runner.evaluated(), progress->seconds(), jobs,
      dist.size > 1 ? ", rank " + std::to_string(dist.rank) + " of " + std::to_string(dist.size) : "");
  std::fprintf(stderr, "hydronet: sweep: %s\n", note.c_str());
  if (status != SweepStatus::finished) {
    if (runner.done() < runner.in_shard())
      std::fprintf(
          stderr,
          "hydronet: sweep: %ld of %ld points done; the finished points are in %s; continue with --resume\n",
          runner.done(), runner.in_shard(),
          runner.checkpoint().empty() ? "(no checkpoint: give --json, --csv or --checkpoint)"
                                      : runner.checkpoint().c_str());
    return status == SweepStatus::cancelled || g_interrupted ? 130 : 4;
  }
  int code = 0;
  (void)runner.finish([&](SweepResult& r) {
    if (dist.size > 1) {
      const double t = progress->seconds();  // until every rank is done
      char buf[256];
      std::snprintf(buf, sizeof buf, "%zu points on %d ranks x %d thread%s in %.2f s (%.1f points/s)",
                    r.points.size(), dist.size, jobs, jobs == 1 ? "" : "s", t,
                    t > 0 ? static_cast<double>(r.points.size()) / t : 0.0);
      note = buf;
    }
    code = finish_sweep(r, o.out, o.select, "sweep", note);  // throws: the checkpoints stay
  });
  return code;
}

int run_merge(const MergeOptions& o) {
  check_outputs(o.out);
  std::vector<SweepResult> shards;
  for (const auto& f : o.inputs) shards.push_back(SweepResult::from_json(read_json_file(f), f));
  SweepResult merged = merge_sweep_results(shards, o.inputs);
  return finish_sweep(merged, o.out, o.select, "merged sweep", "");
}

int run_select(const SelectOptions& o) {
  check_outputs(o.out);
  SweepResult r = SweepResult::from_json(read_json_file(o.input), o.input);
  if (r.shard.count > 1)
    throw InputError(o.input + ": a shard holds part of the sweep; merge the shards first (hydronet merge)");
  return finish_sweep(r, o.out, o.select, "selection", "");
}

CLI::App* add_sweep(CLI::App& app, SweepCommandOptions& o) {
  CLI::App* c = app.add_subcommand(
      "sweep", "Full-factorial parameter sweep of the random-road indexes (threads, shards, resume)");
  c->add_option("SYSTEM", o.system, "System JSON file")->required();
  c->add_option("--vary", o.vary,
                "NAME=START:STOP:COUNT[:log] or NAME=V1,V2,... (repeatable; NAME a parameter or speed_kmh; "
                "values SI or with a unit: \"P_W=20 bar:40 bar:5\")");
  c->add_option("--set", o.sets, "Fixed override NAME=VALUE applied before the variables (repeatable)");
  c->add_option("--metrics", o.metrics,
                "Metrics M1,M2,... ('all', keys of `response --json`, prefixes like dlc.*; default Table 1)");
  c->add_option("--speed-kmh", o.speed_kmh, "Forward speed [km/h] (default: the system's operating point)");
  c->add_option("--road", o.road, "gravel | iso8608:A..H | table:FILE (default gravel)");
  c->add_option("--coherence", o.coherence, "Left/right track coherence: isotropic | full | none");
  c->add_option("--band-hz", o.f_min_hz, "Lower end of the RMS band [Hz] (default 0.5)");
  c->add_option("--band-max-hz", o.f_max_hz, "Upper end of the RMS band [Hz] (default 80)");
  c->add_option("--tolerance", o.tolerance, "Relative RMS convergence of the frequency grid (default 1e-3)");
  c->add_option("--jobs,-j", o.jobs, "Worker threads (default: every core)");
  c->add_option("--shard", o.shard, "Evaluate only the points p with p % N == I (I/N, for batch schedulers)");
  c->add_option("--checkpoint", o.checkpoint,
                "Checkpoint file (default: the --json or --csv file + .checkpoint)");
  c->add_flag("--resume", o.resume, "Continue an interrupted run from its checkpoint");
  c->add_option("--budget", o.budget, "Evaluate at most N new points, keep the checkpoint (exit 4)");
  c->add_flag("--progress", o.progress, "Draw the progress bar even when stderr is not a terminal");
  c->add_flag("--no-progress", o.no_progress, "Never draw the progress bar");
  add_output_options(c, o.out);
  add_selection_options(c, o.select);
  return c;
}

}  // namespace

void add_sweep_commands(CLI::App& app, CommandSet& commands, const Distribution& distribution) {
  auto sweep = std::make_shared<SweepCommandOptions>();
  CLI::App* s = add_sweep(app, *sweep);
  const Distribution* dist = &distribution;
  commands.add(s, reporting([sweep, s, dist] {
                 return run_sweep(*sweep, s->get_option("--speed-kmh")->count() > 0, *dist);
               }));

  auto merge = std::make_shared<MergeOptions>();
  CLI::App* m = app.add_subcommand("merge", "Join the shards of one sweep (--shard I/N) into one result");
  m->add_option("FILES", merge->inputs, "Shard results (hydronet-sweep/1 JSON)")->required();
  add_output_options(m, merge->out);
  add_selection_options(m, merge->select);
  commands.add(m, reporting([merge] { return run_merge(*merge); }));

  auto select = std::make_shared<SelectOptions>();
  CLI::App* c = app.add_subcommand(
      "select", "Feasible set and best compromise (normalised radar factor) of a sweep result");
  c->add_option("FILE", select->input, "Sweep result (hydronet-sweep/1 JSON)")->required();
  add_output_options(c, select->out);
  add_selection_options(c, select->select);
  commands.add(c, reporting([select] { return run_select(*select); }));
}

}  // namespace hydronet::cli
