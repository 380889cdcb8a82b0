// One point of a design sweep, evaluated from scratch: the random-road indexes
// of a system at the point's parameter values (Ding et al. 2016 sec. 5.4).
//
// Every point is evaluated on its own copy of the parsed system (build, then
// random_response()), so a point's result does not depend on which thread,
// process or rank computed it, or on what it computed before: sweeps give
// bit-identical results for any thread count, shard or MPI rank count.
#pragma once

#include <string>
#include <vector>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/analysis/sweep/grid.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

// Metric keys: "all", a key of random_response(), or a prefix pattern
// ("dlc.*"). The default (empty request) is the paper's Table 1: roll_angle,
// suspension_roll_angle, pitch_angle, heave_acceleration, a_w, sws.*, dlc.*.
// `field` names the request in InputError::field().
std::vector<MetricInfo> resolve_metrics(const std::vector<MetricInfo>& available,
                                        const std::vector<std::string>& requested,
                                        const std::string& field = "metrics");

// The keys of `metrics`, in order.
std::vector<std::string> metric_keys(const std::vector<MetricInfo>& metrics);

struct SweepPoint {
  long index = -1;              // grid point
  std::vector<double> metrics;  // NaN where failed
  std::string error;            // empty on success
  int grid_points = 0;
  bool converged = false;
  bool ok() const { return error.empty(); }
};

void sort_by_index(std::vector<SweepPoint>& points);

// Loads and checks a sweep once; evaluate() is const and thread-safe (workers
// share the evaluator; each evaluation owns its system copy and workspace).
// Checks: speed_kmh > 0, 0 < f_min_hz < f_max_hz, 0 < tolerance < 1, each
// variable a parameter of the system (or speed_kmh > 0), at most 1e8 points.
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
  void check_variables() const;
  SweepSpec spec_;
  const Registry& registry_;
  System base_;
  RoadSpectrum road_;  // parsed once: a table file is read (and fingerprinted) once
  Coherence coherence_ = Coherence::Isotropic;
  std::vector<MetricInfo> metrics_;
  std::string fingerprint_;
};

}  // namespace hydronet
