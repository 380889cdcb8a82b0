// Running a design sweep: worker threads over the points, shards, a
// checkpoint that every finished point is appended to, resume from it, a
// budget of points per run, cancellation by a flag the caller sets (e.g. from
// a signal handler), progress, and a split over processes (MPI ranks) through
// a small distribution interface.
//
// A run that stops part way (budget or cancellation) keeps its checkpoint;
// run again with `resume` and the same checkpoint and the result is the same,
// byte for byte, as that of an uninterrupted run (each point is evaluated from
// scratch and stored with round-trip numbers).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <hydronet/analysis/sweep/evaluator.hpp>
#include <hydronet/analysis/sweep/grid.hpp>
#include <hydronet/analysis/sweep/result_io.hpp>
#include <hydronet/base/parallel.hpp>

namespace hydronet {

constexpr int kMaxSweepJobs = kMaxJobs;  // base/parallel.hpp

// ---- The thread pool alone ----
struct SweepRunOptions {
  int jobs = 1;                                     // 1 .. kMaxSweepJobs
  long budget = -1;                                 // at most this many points (-1: all)
  const std::atomic<bool>* cancel = nullptr;        // stop taking new points when set
  std::function<void(const SweepPoint&)> on_point;  // after each point, serialised, completion order
};

// Evaluates `indices` on `jobs` threads (dynamic scheduling); returns the
// finished points sorted by index (fewer than asked when cancelled or over budget).
// An exception from on_point stops the workers and is rethrown.
std::vector<SweepPoint> run_sweep_points(const SweepEvaluator& evaluator, const std::vector<long>& indices,
                                         const SweepRunOptions& options);

// ---- The whole workflow ----

// How a sweep is split over processes. The default is one process; an MPI
// driver sets rank, size and the two collectives. Rank r takes the points of
// shard r/size.
struct SweepDistribution {
  int rank = 0, size = 1;
  // Collective: every rank's points, on rank 0 (sorted by index); empty elsewhere.
  std::function<std::vector<SweepPoint>(const std::vector<SweepPoint>&, std::size_t num_metrics)> gather;
  // Collective: true on every rank when any rank passes true.
  std::function<bool(bool)> any;
};

struct SweepRunnerOptions {
  int jobs = 0;      // worker threads per process, 1 .. kMaxSweepJobs; 0: every core
  long budget = -1;  // at most this many new points in this run (-1: no limit)
  Shard shard;       // the points of this run (under a distribution: the rank's)
  // JSON-lines file of the finished points ("": none). Under a distribution
  // each rank keeps its own, this name + ".rank<r>".
  std::string checkpoint;
  bool resume = false;  // continue from the checkpoint (an existing one is refused otherwise)
  const std::atomic<bool>* cancel = nullptr;  // set to stop taking new points; the checkpoint is kept
  // After each point of this process, serialised: points of the shard done
  // (resumed ones included) and the shard's total.
  std::function<void(long done, long total)> on_progress;
  SweepDistribution distribution;
};

enum class SweepStatus {
  finished,     // every point of the sweep is done (on every rank)
  over_budget,  // stopped by the budget (here or on another rank); resume to go on
  cancelled,    // stopped by the cancel flag; resume to go on
};

// Use: construct (checks the options, reads the checkpoint when resuming),
// evaluate(), and when it returns finished, finish() with a function that
// stores the result; the checkpoint is removed once that has succeeded.
class SweepRunner {
 public:
  // InputError: field "jobs", "budget", "shard" or "resume", or a damaged or
  // foreign checkpoint (named by its file).
  SweepRunner(const SweepEvaluator& evaluator, SweepRunnerOptions options);
  ~SweepRunner();
  SweepRunner(const SweepRunner&) = delete;
  SweepRunner& operator=(const SweepRunner&) = delete;

  const std::string& checkpoint() const { return checkpoint_; }  // the file in use ("": none)
  bool resumed_from_checkpoint() const { return resumed_; }      // an existing checkpoint was read
  Shard shard() const { return shard_; }
  int jobs() const { return jobs_; }                               // threads, resolved
  long in_shard() const { return in_shard_; }                      // points of this process
  long done() const { return static_cast<long>(points_.size()); }  // of those, finished
  long evaluated() const { return evaluated_; }                    // by evaluate(), this run

  // Evaluates the remaining points of the shard, appending each to the
  // checkpoint. Collective under a distribution (unfinished when any rank is).
  SweepStatus evaluate();

  // After evaluate() returned finished: the result of the shard (under a
  // distribution every rank's points, on rank 0; an empty result elsewhere).
  // `store` (may be empty) runs on rank 0 with the result; when it returns the
  // checkpoints of every rank are removed, when it throws they stay.
  SweepResult finish(const std::function<void(SweepResult&)>& store);

 private:
  const SweepEvaluator& evaluator_;
  SweepRunnerOptions options_;
  Shard shard_;
  int jobs_ = 1;
  std::string checkpoint_;
  bool resumed_ = false, evaluated_once_ = false, finished_ = false;
  long in_shard_ = 0, evaluated_ = 0;
  std::vector<long> todo_;
  std::vector<SweepPoint> points_;  // finished, sorted by index
};

// The runner start to end: status, and when finished the result (after `store`).
struct SweepOutcome {
  SweepStatus status = SweepStatus::finished;
  SweepResult result;  // finished only (rank 0 under a distribution)
};
SweepOutcome run_sweep(const SweepEvaluator& evaluator, SweepRunnerOptions options,
                       const std::function<void(SweepResult&)>& store = {});

}  // namespace hydronet
