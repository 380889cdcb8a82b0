// Design sweeps: the random-road indexes of a system over a full-factorial grid
// of named parameters (Ding et al. 2016 sec. 5.4, Figs. 13-21).
//
// A sweep is a system file, fixed overrides (--set), variables
// (NAME=START:STOP:COUNT[:log] or NAME=V1,V2,...; NAME a netlist or vehicle
// parameter, or speed_kmh), the road and the metrics (keys of random_response()).
// Point p of the grid has the variable indices of a nested loop with the LAST
// variable fastest: p = ((i_0 n_1 + i_1) n_2 + i_2) ...
//
// Every point is evaluated from scratch on its own copy of the parsed system
// (build, then random_response()), so a point's result does not depend on which
// thread, process or rank computed it, or on what it computed before: sweeps
// give bit-identical results for any --jobs, --shard or MPI rank count.
#pragma once

#include <atomic>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct SweepVariable {
  std::string name;  // parameter name, or "speed_kmh"
  std::string spec;  // as given: "R_T=0.5e9:2e9:21:log"
  std::vector<double> values;
};

// "NAME=START:STOP:COUNT[:log]" or "NAME=V1,V2,...". Throws InputError.
SweepVariable parse_sweep_variable(const std::string& text);

// The variables' values at grid point `index` (last variable fastest).
std::vector<double> grid_point_values(const std::vector<SweepVariable>& variables, long index);

struct SweepSpec {
  std::string system;             // system (or vehicle) file
  std::vector<std::string> sets;  // NAME=VALUE, applied before the variables
  std::vector<SweepVariable> variables;
  std::vector<std::string> metrics;  // requested; empty: Table 1 (see resolve_metrics)
  std::string road = "gravel";
  std::string coherence = "isotropic";
  double speed_kmh = 0;  // 0: the system's operating point (resolved by SweepEvaluator)
  double f_min_hz = 0.5, f_max_hz = 80.0, tolerance = 1e-3;
  long num_points() const;
  std::vector<double> point_values(long index) const;  // one per variable
  nlohmann::json to_json() const;                      // canonical form (the "inputs" and "variables")
};

// Metric keys: "all", a key of random_response(), or a prefix pattern
// ("dlc.*"). The default (empty request) is the paper's Table 1: roll_angle,
// suspension_roll_angle, pitch_angle, heave_acceleration, a_w, sws.*, dlc.*.
// `option` names the option in messages.
std::vector<MetricInfo> resolve_metrics(const std::vector<MetricInfo>& available,
                                        const std::vector<std::string>& requested,
                                        const std::string& option = "--metrics");

struct SweepPoint {
  long index = -1;              // grid point
  std::vector<double> metrics;  // NaN where failed
  std::string error;            // empty on success
  int grid_points = 0;
  bool converged = false;
  bool ok() const { return error.empty(); }
};

void sort_by_index(std::vector<SweepPoint>& points);

// Points index % count == index of a sweep, for batch schedulers (--shard I/N).
struct Shard {
  int index = 0, count = 1;
  bool contains(long point) const { return point % count == index; }
  static Shard parse(const std::string& text);  // "I/N", 0 <= I < N
};

// Loads and checks a sweep once; evaluate() is const and thread-safe (workers
// share the evaluator; each evaluation owns its system copy and workspace).
class SweepEvaluator {
 public:
  SweepEvaluator(SweepSpec spec, const Registry& registry);
  const SweepSpec& spec() const { return spec_; }
  const std::vector<MetricInfo>& metrics() const { return metrics_; }
  long num_points() const { return spec_.num_points(); }
  // sha256 over the canonical spec (without the system's path, so that shards
  // run from other checkouts merge), the metric list and every input file's
  // bytes: checkpoints and shards of different sweeps are never mixed.
  const std::string& fingerprint() const { return fingerprint_; }
  SweepPoint evaluate(long index) const;

 private:
  SweepSpec spec_;
  const Registry& registry_;
  System base_;
  RoadSpectrum road_;  // parsed once: a table file is read (and fingerprinted) once
  Coherence coherence_ = Coherence::Isotropic;
  std::vector<MetricInfo> metrics_;
  std::string fingerprint_;
};

struct SweepRunOptions {
  int jobs = 1;                                     // 1 .. kMaxSweepJobs
  long budget = -1;                                 // at most this many points (-1: all)
  const std::atomic<bool>* cancel = nullptr;        // stop taking new points when set
  std::function<void(const SweepPoint&)> on_point;  // after each point, serialised, completion order
};

constexpr int kMaxSweepJobs = 256;

// Evaluates `indices` on `jobs` threads (dynamic scheduling); returns the
// finished points sorted by index (fewer than asked when cancelled or over budget).
std::vector<SweepPoint> run_sweep_points(const SweepEvaluator& evaluator, const std::vector<long>& indices,
                                         const SweepRunOptions& options);

// ---- Feasible-set selection and the best compromise (Ding et al. 2016 Fig. 20-21) ----
struct SweepLimit {
  std::string metric;
  double upper = 0;
  static SweepLimit parse(const std::string& text);  // "METRIC<=VALUE" or "METRIC=VALUE"
};

struct SelectionSpec {
  std::vector<SweepLimit> limits;
  std::vector<std::string> metrics;  // normalised indexes (empty: all metrics of the sweep)
  std::string group_by;              // a variable: one selection per value
  bool empty() const { return limits.empty() && group_by.empty() && metrics.empty(); }
};

struct SelectionGroup {
  bool has_value = false;
  double value = 0;                         // of the group_by variable
  std::vector<long> feasible;               // point indices meeting every limit (and evaluated)
  long best = -1;                           // feasible point with the largest mean eta (-1: none feasible)
  std::vector<double> min, max;             // per selection metric over the feasible set
  std::map<long, std::vector<double>> eta;  // per feasible point
};

struct Selection {
  SelectionSpec spec;
  std::vector<std::string> metrics;  // resolved
  std::vector<SelectionGroup> groups;
};

// ---- Results ----
struct SweepResult {
  std::string format = "hydronet-sweep/1";
  nlohmann::json spec_json;  // SweepSpec::to_json()
  std::string system;
  std::vector<SweepVariable> variables;
  std::vector<MetricInfo> metrics;
  std::string fingerprint;
  long num_points = 0;
  Shard shard;
  std::vector<SweepPoint> points;  // sorted by index
  std::optional<Selection> selection;

  static SweepResult from(const SweepEvaluator& evaluator, Shard shard, std::vector<SweepPoint> points);
  std::vector<double> point_values(long index) const;
  int metric_column(const std::string& key) const;  // -1 if absent
  nlohmann::json to_json() const;
  static SweepResult from_json(const nlohmann::json& doc, const std::string& file);  // InputError
  std::string to_csv() const;
};

// eta_k(x) = (max_k - x_k)/(max_k - min_k) over the feasible set (1 when max = min).
Selection select_points(const SweepResult& result, const SelectionSpec& spec);
// Checks the names in `spec` against the sweep's metrics and variables before
// anything is evaluated (InputError as select_points would throw).
void check_selection(const SweepEvaluator& evaluator, const SelectionSpec& spec);

// One result from the shards of one sweep: same fingerprint, every point once.
SweepResult merge_sweep_results(const std::vector<SweepResult>& shards,
                                const std::vector<std::string>& files);

// ---- Checkpoints (--resume) ----
// JSON lines: a header {"checkpoint": "hydronet-sweep/1", "fingerprint", "shard"}
// then one line per finished point, flushed as it is written. A torn last line
// (a killed process) is ignored.
class SweepCheckpoint {
 public:
  // Opens for appending; writes the header when the file is new or empty.
  SweepCheckpoint(const std::string& path, const std::string& fingerprint, Shard shard);
  ~SweepCheckpoint();
  SweepCheckpoint(const SweepCheckpoint&) = delete;
  SweepCheckpoint& operator=(const SweepCheckpoint&) = delete;
  void append(const SweepPoint& point);
  // The points of an existing checkpoint; InputError when it belongs to another sweep or shard.
  // Indices outside 0 .. num_points-1 are refused (num_points < 0: not checked).
  static std::vector<SweepPoint> read(const std::string& path, const std::string& fingerprint, Shard shard,
                                      std::size_t num_metrics, long num_points = -1);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

nlohmann::json sweep_point_json(const SweepPoint& point);
SweepPoint sweep_point_from_json(const nlohmann::json& j, std::size_t num_metrics, const std::string& where);

}  // namespace hydronet
