#include <hydronet/analysis/sweep/runner.hpp>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/parallel.hpp>

namespace hydronet {

std::vector<SweepPoint> run_sweep_points(const SweepEvaluator& ev, const std::vector<long>& indices,
                                         const SweepRunOptions& opt) {
  std::vector<SweepPoint> done;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  const std::size_t limit =
      opt.budget >= 0 ? std::min(indices.size(), static_cast<std::size_t>(opt.budget)) : indices.size();
  done.reserve(limit);
  check_jobs(opt.jobs, false);
  auto worker = [&] {
    while (!failed && !(opt.cancel && opt.cancel->load())) {
      const std::size_t i = next++;
      if (i >= limit) break;
      SweepPoint p = ev.evaluate(indices[i]);
      std::lock_guard<std::mutex> lock(mutex);
      try {
        if (opt.on_point) opt.on_point(p);
        done.push_back(std::move(p));
      } catch (...) {
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<std::size_t>(1, limit))));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    try {
      for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
    } catch (const std::system_error&) {
      // The system refuses more threads: go on with those that started.
      if (pool.empty()) worker();
    }
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  sort_by_index(done);
  return done;
}

// ---------------------------------------------------------------- the runner

SweepRunner::SweepRunner(const SweepEvaluator& ev, SweepRunnerOptions options)
    : evaluator_(ev), options_(std::move(options)), shard_(options_.shard) {
  const SweepDistribution& dist = options_.distribution;
  check_jobs(options_.jobs, true);
  if (options_.budget < -1) throw InputError::for_field("budget", "need N >= 0 (or -1: no limit)");
  if (dist.size > 1) {
    if (shard_.count != 1)
      throw InputError::for_field("shard",
                                  "a run over several processes (MPI ranks) is sharded by rank already");
    if (!dist.gather || !dist.any)
      throw std::invalid_argument("SweepDistribution over several processes needs gather and any");
    shard_ = {dist.rank, dist.size};
  }
  jobs_ = resolve_jobs(options_.jobs);
  checkpoint_ = options_.checkpoint;
  if (!checkpoint_.empty() && dist.size > 1) checkpoint_ += ".rank" + std::to_string(dist.rank);
  if (options_.resume && checkpoint_.empty())
    throw InputError::for_field("resume",
                                "there is no checkpoint to resume from (no checkpoint file is named)");
  std::error_code ec;
  if (!checkpoint_.empty()) check_checkpoint_path(checkpoint_);  // a directory is not "an unfinished run"
  if (!checkpoint_.empty() && std::filesystem::exists(checkpoint_, ec)) {
    if (!options_.resume)
      throw InputError::for_field(
          "resume", checkpoint_ + ": a checkpoint of an unfinished run exists; resume it, or delete it");
    points_ =
        SweepCheckpoint::read(checkpoint_, ev.fingerprint(), shard_, ev.metrics().size(), ev.num_points());
    sort_by_index(points_);
    resumed_ = true;
  }
  std::set<long> have;
  for (const auto& p : points_) have.insert(p.index);
  for (long i = 0; i < ev.num_points(); ++i) {
    if (!shard_.contains(i)) continue;
    ++in_shard_;
    if (!have.count(i)) todo_.push_back(i);
  }
}

SweepRunner::~SweepRunner() = default;

SweepStatus SweepRunner::evaluate() {
  if (evaluated_once_) throw std::logic_error("SweepRunner::evaluate() runs once");
  evaluated_once_ = true;
  std::unique_ptr<SweepCheckpoint> file;
  if (!checkpoint_.empty())
    file = std::make_unique<SweepCheckpoint>(checkpoint_, evaluator_.fingerprint(), shard_);
  long done = static_cast<long>(points_.size());
  SweepRunOptions ro;
  ro.jobs = jobs_;
  ro.budget = options_.budget;
  ro.cancel = options_.cancel;
  ro.on_point = [&](const SweepPoint& p) {
    if (file) file->append(p);
    if (options_.on_progress) options_.on_progress(++done, in_shard_);
  };
  std::vector<SweepPoint> fresh = run_sweep_points(evaluator_, todo_, ro);
  file.reset();
  evaluated_ = static_cast<long>(fresh.size());
  points_.insert(points_.end(), fresh.begin(), fresh.end());
  sort_by_index(points_);
  // Finished when every point still to do was done (the checkpoint's points are in the shard, in range).
  const bool unfinished = fresh.size() < todo_.size();
  const SweepDistribution& dist = options_.distribution;
  const bool any_unfinished = dist.size > 1 ? dist.any(unfinished) : unfinished;
  finished_ = !any_unfinished;
  if (finished_) return SweepStatus::finished;
  return options_.cancel && options_.cancel->load() ? SweepStatus::cancelled : SweepStatus::over_budget;
}

SweepResult SweepRunner::finish(const std::function<void(SweepResult&)>& store) {
  if (!finished_) throw std::logic_error("SweepRunner::finish() needs a finished evaluate()");
  const SweepDistribution& dist = options_.distribution;
  std::error_code ec;
  std::vector<SweepPoint> points = points_;
  Shard shard = shard_;
  if (dist.size > 1) {
    points = dist.gather(points_, evaluator_.metrics().size());
    if (dist.rank != 0) {
      // Keep the checkpoint until rank 0 has stored the result.
      const bool stored = dist.any(false);
      if (stored && !checkpoint_.empty()) std::filesystem::remove(checkpoint_, ec);
      return SweepResult{};
    }
    shard = {0, 1};
  }
  SweepResult result = SweepResult::from(evaluator_, shard, std::move(points));
  if (store) store(result);                 // throws: the checkpoints stay
  if (dist.size > 1) (void)dist.any(true);  // the other ranks may drop theirs
  if (!checkpoint_.empty()) std::filesystem::remove(checkpoint_, ec);
  return result;
}

SweepOutcome run_sweep(const SweepEvaluator& evaluator, SweepRunnerOptions options,
                       const std::function<void(SweepResult&)>& store) {
  SweepRunner runner(evaluator, std::move(options));
  SweepOutcome out;
  out.status = runner.evaluate();
  if (out.status == SweepStatus::finished) out.result = runner.finish(store);
  return out;
}

}  // namespace hydronet
