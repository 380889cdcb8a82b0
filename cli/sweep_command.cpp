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
#include <set>
#include <thread>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/commands.hpp"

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

void add_selection_options(CLI::App* c, SweepOptions& o) {
  c->add_option("--limit", o.limits, "Upper limit METRIC<=VALUE defining the feasible set (repeatable)");
  c->add_option("--group-by", o.group_by,
                "Select the best compromise separately for each value of this variable");
  c->add_option("--select-metrics", o.select_metrics,
                "Indexes normalised for the best compromise, M1,M2,... (default: every metric of the sweep)");
}

void add_output_options(CLI::App* c, std::string& json_out, SweepOptions& o) {
  c->add_option("--json", json_out, "Write the result (format hydronet-sweep/1) to FILE");
  c->add_option("--csv", o.csv, "Write one CSV row per point to FILE");
  c->add_option("--plot", o.plot_dir,
                "Draw the design-study figures (PNG and SVG) into DIR (tools/plot_sweep.py)");
  c->add_flag("--quiet", o.quiet,
              "Print the header, the summary and the best compromise, not the table of metrics");
}

SelectionSpec selection_spec(const SweepOptions& o) {
  SelectionSpec s;
  for (const auto& l : o.limits) s.limits.push_back(SweepLimit::parse(l));
  s.group_by = o.group_by;
  s.metrics = split_list(o.select_metrics);
  return s;
}

}  // namespace

void Commands::add_sweep_commands(CLI::App& app) {
  SweepOptions& o = sweep_opts_;
  sweep_ = app.add_subcommand(
      "sweep", "Full-factorial parameter sweep of the random-road indexes (threads, shards, resume)");
  sweep_->add_option("SYSTEM", system_, "System JSON file")->required();
  sweep_->add_option(
      "--vary", o.vary,
      "NAME=START:STOP:COUNT[:log] or NAME=V1,V2,... (repeatable; NAME a parameter or speed_kmh)");
  sweep_->add_option("--set", sets_, "Fixed override NAME=VALUE applied before the variables (repeatable)");
  sweep_->add_option(
      "--metrics", o.metrics,
      "Metrics M1,M2,... ('all', keys of `response --json`, prefixes like dlc.*; default Table 1)");
  sweep_->add_option("--speed-kmh", o.speed_kmh,
                     "Forward speed [km/h] (default: the system's operating point)");
  sweep_->add_option("--road", o.road, "gravel | iso8608:A..H | table:FILE (default gravel)");
  sweep_->add_option("--coherence", o.coherence, "Left/right track coherence: isotropic | full | none");
  sweep_->add_option("--band-hz", o.f_min_hz, "Lower end of the RMS band [Hz] (default 0.5)");
  sweep_->add_option("--band-max-hz", o.f_max_hz, "Upper end of the RMS band [Hz] (default 80)");
  sweep_->add_option("--tolerance", o.tolerance,
                     "Relative RMS convergence of the frequency grid (default 1e-3)");
  sweep_->add_option("--jobs,-j", o.jobs, "Worker threads (default: every core)");
  sweep_->add_option("--shard", o.shard,
                     "Evaluate only the points p with p % N == I (I/N, for batch schedulers)");
  sweep_->add_option("--checkpoint", o.checkpoint,
                     "Checkpoint file (default: the --json or --csv file + .checkpoint)");
  sweep_->add_flag("--resume", o.resume, "Continue an interrupted run from its checkpoint");
  sweep_->add_option("--budget", o.budget, "Evaluate at most N new points, keep the checkpoint (exit 4)");
  sweep_->add_flag("--progress", o.progress, "Draw the progress bar even when stderr is not a terminal");
  sweep_->add_flag("--no-progress", o.no_progress, "Never draw the progress bar");
  add_output_options(sweep_, json_out_, o);
  add_selection_options(sweep_, o);

  merge_ = app.add_subcommand("merge", "Join the shards of one sweep (--shard I/N) into one result");
  merge_->add_option("FILES", o.inputs, "Shard results (hydronet-sweep/1 JSON)")->required();
  add_output_options(merge_, json_out_, o);
  add_selection_options(merge_, o);

  select_ = app.add_subcommand(
      "select", "Feasible set and best compromise (normalised radar factor) of a sweep result");
  select_->add_option("FILE", system_, "Sweep result (hydronet-sweep/1 JSON)")->required();
  add_output_options(select_, json_out_, o);
  add_selection_options(select_, o);
}

int Commands::finish_sweep(SweepResult& r, const std::string& label, const std::string& time_note) {
  const SweepOptions& o = sweep_opts_;
  const SelectionSpec ss = selection_spec(o);
  if (!ss.empty()) r.selection = select_points(r, ss);
  long failed = 0, unconverged = 0;
  for (const auto& p : r.points) {
    if (!p.ok())
      ++failed;
    else if (!p.converged)
      ++unconverged;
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
    // The range of every metric and where its minimum is.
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
  {
    if (r.selection) {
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
  }
  std::string json_path = json_out_;
  if (json_path.empty() && !o.plot_dir.empty())
    json_path = (std::filesystem::path(o.plot_dir) / "sweep.json").string();
  if (!o.plot_dir.empty()) make_output_dir(o.plot_dir, "--plot");
  const std::string text =
      json_path.empty() ? ""
                        : r.to_json().dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  write_outputs({{json_path, text}, {o.csv, o.csv.empty() ? "" : r.to_csv()}});
  if (!o.plot_dir.empty()) {
    try {
      run_plot(json_path, o.plot_dir);
    } catch (const InputError&) {
      // All or nothing: a failed plot leaves no result behind (a sweep keeps its checkpoint).
      for (const std::string& f : {json_path, o.csv})
        if (!f.empty()) std::remove(f.c_str());
      throw;
    }
  }
  return failed > 0 ? 3 : 0;
}

int Commands::run_sweep() {
  SweepOptions& o = sweep_opts_;
  const Distribution& dist = distribution_;
  SweepSpec spec;
  spec.system = system_;
  spec.sets = sets_;
  for (const auto& v : o.vary) spec.variables.push_back(parse_sweep_variable(v));
  spec.metrics = split_list(o.metrics);
  spec.road = o.road;
  spec.coherence = o.coherence;
  if (sweep_->get_option("--speed-kmh")->count() > 0 && !(o.speed_kmh > 0 && std::isfinite(o.speed_kmh)))
    throw InputError("--speed-kmh " + format_number(o.speed_kmh) + ": the speed must be > 0 km/h");
  spec.speed_kmh = o.speed_kmh;
  spec.f_min_hz = o.f_min_hz;
  spec.f_max_hz = o.f_max_hz;
  spec.tolerance = o.tolerance;
  if (o.jobs < 0 || o.jobs > kMaxSweepJobs)
    throw InputError("--jobs " + std::to_string(o.jobs) + ": need 1 to " + std::to_string(kMaxSweepJobs) +
                     " (0: every core)");
  if (o.budget < -1) throw InputError("--budget: need N >= 0");
  (void)selection_spec(o);  // parse --limit before the work
  Shard shard;
  if (!o.shard.empty()) shard = Shard::parse(o.shard);
  if (dist.size > 1) {
    if (!o.shard.empty()) throw InputError("--shard: the MPI driver shards by rank already");
    shard = {dist.rank, dist.size};
  }
  const SweepEvaluator ev(spec, default_registry());
  // Selection names (--limit, --group-by, --select-metrics) are checked before any work.
  check_selection(ev, selection_spec(o));

  // The plot directory may hold the outputs and so the checkpoint.
  if (!o.plot_dir.empty()) make_output_dir(o.plot_dir, "--plot");
  // Checkpoint: explicit, or beside the first output (DIR/sweep.json with --plot
  // alone); one per rank under MPI.
  std::string ck = o.checkpoint;
  if (ck.empty() && !json_out_.empty()) ck = json_out_ + ".checkpoint";
  if (ck.empty() && !o.csv.empty()) ck = o.csv + ".checkpoint";
  if (ck.empty() && !o.plot_dir.empty())
    ck = (std::filesystem::path(o.plot_dir) / "sweep.json.checkpoint").string();
  if (!ck.empty() && dist.size > 1) ck += ".rank" + std::to_string(dist.rank);
  if (o.resume && ck.empty())
    throw InputError("--resume: give --json, --csv or --checkpoint so that the checkpoint has a name");
  std::vector<SweepPoint> points;
  std::error_code ec;
  if (!ck.empty() && std::filesystem::exists(ck, ec)) {
    if (!o.resume)
      throw InputError(ck +
                       ": a checkpoint of an unfinished run exists; continue it with --resume, or delete it");
    points = SweepCheckpoint::read(ck, ev.fingerprint(), shard, ev.metrics().size(), ev.num_points());
  } else if (o.resume && dist.rank == 0) {
    std::fprintf(stderr, "hydronet: note: no checkpoint %s; starting from the beginning\n", ck.c_str());
  }
  std::set<long> have;
  for (const auto& p : points) have.insert(p.index);
  std::vector<long> todo;
  long in_shard = 0;
  for (long i = 0; i < ev.num_points(); ++i) {
    if (!shard.contains(i)) continue;
    ++in_shard;
    if (!have.count(i)) todo.push_back(i);
  }
  if (in_shard == 0)
    std::fprintf(stderr, "hydronet: note: shard %d/%d holds none of the %ld points\n", shard.index,
                 shard.count, ev.num_points());

  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const bool bar = !o.no_progress && (o.progress || isatty(fileno(stderr))) && dist.rank == 0;
  Progress progress(bar, in_shard, in_shard - static_cast<long>(todo.size()));
  std::unique_ptr<SweepCheckpoint> checkpoint;
  if (!ck.empty()) checkpoint = std::make_unique<SweepCheckpoint>(ck, ev.fingerprint(), shard);
  SweepRunOptions ro;
  ro.jobs = jobs;
  ro.budget = o.budget;
  ro.cancel = &g_interrupted;
  ro.on_point = [&](const SweepPoint& p) {
    if (checkpoint) checkpoint->append(p);
    progress.step();
  };
  std::vector<SweepPoint> fresh;
  {
    SignalGuard guard;
    fresh = run_sweep_points(ev, todo, ro);
  }
  progress.end();
  checkpoint.reset();
  const double seconds = progress.seconds();
  const long n_new = static_cast<long>(fresh.size());
  points.insert(points.end(), fresh.begin(), fresh.end());
  sort_by_index(points);
  char note[256];
  std::snprintf(note, sizeof note, "%ld new points in %.2f s on %d thread%s (%.1f points/s)%s", n_new,
                seconds, jobs, jobs == 1 ? "" : "s", seconds > 0 ? static_cast<double>(n_new) / seconds : 0.0,
                dist.size > 1
                    ? (", rank " + std::to_string(dist.rank) + " of " + std::to_string(dist.size)).c_str()
                    : "");
  std::fprintf(stderr, "hydronet: sweep: %s\n", note);

  // Finished when every point still to do was done (the checkpoint's points are in the shard, in range).
  const bool unfinished = fresh.size() < todo.size();
  const bool any_unfinished = dist.any ? dist.any(unfinished) : unfinished;
  if (any_unfinished) {
    if (unfinished)
      std::fprintf(
          stderr,
          "hydronet: sweep: %zu of %ld points done; the finished points are in %s; continue with --resume\n",
          points.size(), in_shard,
          ck.empty() ? "(no checkpoint: give --json, --csv or --checkpoint)" : ck.c_str());
    return g_interrupted ? 130 : 4;
  }
  if (dist.size > 1) {
    std::vector<SweepPoint> all = dist.gather(points, ev.metrics().size());
    if (dist.rank != 0) {
      // Keep the checkpoint until rank 0 has written the result.
      const bool written = dist.any(false);
      if (written && !ck.empty()) std::filesystem::remove(ck, ec);
      return 0;
    }
    points = std::move(all);
    shard = {0, 1};
    const double t = progress.seconds();  // until every rank is done
    std::snprintf(note, sizeof note, "%zu points on %d ranks x %d thread%s in %.2f s (%.1f points/s)",
                  points.size(), dist.size, jobs, jobs == 1 ? "" : "s", t,
                  t > 0 ? static_cast<double>(points.size()) / t : 0.0);
  }
  SweepResult result = SweepResult::from(ev, shard, std::move(points));
  const int code = finish_sweep(result, "sweep", note);  // throws: the checkpoints stay
  if (dist.size > 1) (void)dist.any(true);               // the other ranks may drop theirs
  if (!ck.empty()) std::filesystem::remove(ck, ec);
  return code;
}

int Commands::run_merge() {
  std::vector<SweepResult> shards;
  for (const auto& f : sweep_opts_.inputs) shards.push_back(SweepResult::from_json(read_json_file(f), f));
  SweepResult merged = merge_sweep_results(shards, sweep_opts_.inputs);
  return finish_sweep(merged, "merged sweep", "");
}

int Commands::run_select() {
  SweepResult r = SweepResult::from_json(read_json_file(system_), system_);
  if (r.shard.count > 1)
    throw InputError(system_ + ": a shard holds part of the sweep; merge the shards first (hydronet merge)");
  return finish_sweep(r, "selection", "");
}

}  // namespace hydronet::cli
