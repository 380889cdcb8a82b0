// The sweep runner (core/analysis/sweep/runner.*) as a library user drives it:
//  (a) a run stopped by the cancel flag (as a signal handler would set it) and
//      resumed from its checkpoint gives the uninterrupted run's result, byte
//      for byte in JSON and CSV; the checkpoint goes once the result is stored;
//  (b) the budget stops a run after N new points, and runs resume until done;
//  (c) a store that fails keeps the checkpoint; a resume then evaluates nothing;
//  (d) bad options are refused by field (jobs, budget, resume, shard);
//  (e) two ranks of an in-process distribution (threads standing in for MPI
//      ranks) give the single-process result on rank 0, resume per rank, and
//      drop every rank's checkpoint once rank 0 has stored the result.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;

// 6 points of the quarter car (fast to evaluate).
SweepEvaluator quarter_sweep() {
  SweepSpec s;
  s.system = source_path("netlists/systems/quarter_car_strut.json");
  s.variables = {parse_sweep_variable("R_B=1e9,2e9,4e9"), parse_sweep_variable("V_P=2e-4:4e-4:2")};
  return SweepEvaluator(s, default_registry());
}

std::string json_bytes(const SweepResult& r) { return r.to_json().dump(1) + "\n"; }

// The uninterrupted run, on one thread, without a checkpoint.
const SweepResult& reference() {
  static const SweepResult r = [] {
    SweepRunnerOptions o;
    o.jobs = 1;
    const SweepOutcome out = run_sweep(quarter_sweep(), o);
    EXPECT_EQ(out.status, SweepStatus::finished);
    return out.result;
  }();
  return r;
}

long lines_in(const std::string& path) {
  long n = 0;
  for (char c : slurp(path)) n += c == '\n';
  return n;
}

TEST(SweepRunner, CancelledAndResumedEqualsUninterrupted) {
  const SweepEvaluator ev = quarter_sweep();
  const std::string ck = fresh_dir("sweep_runner/cancel") + "/run.checkpoint";
  ASSERT_EQ(reference().points.size(), 6u);

  std::atomic<bool> cancel{false};
  SweepRunnerOptions o;
  o.jobs = 2;
  o.checkpoint = ck;
  o.cancel = &cancel;
  std::vector<long> progress;
  o.on_progress = [&](long done, long total) {
    EXPECT_EQ(total, 6);
    progress.push_back(done);
    if (done == 2) cancel = true;  // what a SIGINT handler does
  };
  {
    SweepRunner run(ev, o);
    EXPECT_FALSE(run.resumed_from_checkpoint());
    EXPECT_EQ(run.in_shard(), 6);
    EXPECT_EQ(run.evaluate(), SweepStatus::cancelled);
    // The point in flight on the other thread may still finish.
    EXPECT_GE(run.done(), 2);
    EXPECT_LT(run.done(), 6);
    EXPECT_EQ(progress.front(), 1);
    EXPECT_EQ(progress.back(), run.done());
    EXPECT_THROW(run.finish({}), std::logic_error);
    EXPECT_EQ(lines_in(ck), 1 + run.done());  // header + the finished points
  }

  // Without resume an existing checkpoint is refused (and left alone).
  o.cancel = nullptr;
  o.on_progress = {};
  try {
    SweepRunner again(ev, o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "resume");
    EXPECT_NE(std::string(e.what()).find(ck + ": a checkpoint of an unfinished run exists"),
              std::string::npos);
  }
  ASSERT_TRUE(fs::exists(ck));

  o.resume = true;
  o.jobs = 1;
  SweepRunner resumed(ev, o);
  EXPECT_TRUE(resumed.resumed_from_checkpoint());
  const long before = resumed.done();
  EXPECT_EQ(resumed.evaluate(), SweepStatus::finished);
  EXPECT_EQ(resumed.evaluated(), 6 - before);
  bool stored = false;
  const SweepResult r = resumed.finish([&](SweepResult& res) {
    stored = true;
    EXPECT_TRUE(fs::exists(ck)) << "the checkpoint goes only after the result is stored";
    EXPECT_EQ(json_bytes(res), json_bytes(reference()));
  });
  EXPECT_TRUE(stored);
  EXPECT_FALSE(fs::exists(ck));
  EXPECT_EQ(json_bytes(r), json_bytes(reference()));
  EXPECT_EQ(r.to_csv(), reference().to_csv());
}

TEST(SweepRunner, BudgetStopsAndResumesToTheSameResult) {
  const SweepEvaluator ev = quarter_sweep();
  const std::string ck = fresh_dir("sweep_runner/budget") + "/run.checkpoint";
  SweepRunnerOptions o;
  o.jobs = 2;
  o.budget = 2;
  o.checkpoint = ck;
  SweepOutcome a = run_sweep(ev, o, [](SweepResult&) { ADD_FAILURE() << "stored an unfinished run"; });
  EXPECT_EQ(a.status, SweepStatus::over_budget);
  EXPECT_TRUE(a.result.points.empty());
  EXPECT_EQ(lines_in(ck), 3);  // header + 2 points

  o.resume = true;
  {
    SweepRunner b(ev, o);
    EXPECT_EQ(b.done(), 2);
    EXPECT_EQ(b.evaluate(), SweepStatus::over_budget);
    EXPECT_EQ(b.evaluated(), 2);
    EXPECT_EQ(b.done(), 4);
  }
  EXPECT_EQ(lines_in(ck), 5);
  o.budget = 5;  // more than is left
  SweepRunner c(ev, o);
  EXPECT_EQ(c.evaluate(), SweepStatus::finished);
  EXPECT_EQ(c.evaluated(), 2);
  EXPECT_EQ(json_bytes(c.finish({})), json_bytes(reference()));
  EXPECT_FALSE(fs::exists(ck));
}

TEST(SweepRunner, FailedStoreKeepsTheCheckpoint) {
  const SweepEvaluator ev = quarter_sweep();
  const std::string ck = fresh_dir("sweep_runner/store") + "/run.checkpoint";
  SweepRunnerOptions o;
  o.jobs = 1;
  o.checkpoint = ck;
  EXPECT_THROW(run_sweep(ev, o, [](SweepResult&) { throw InputError("disk full"); }), InputError);
  ASSERT_TRUE(fs::exists(ck));
  EXPECT_EQ(lines_in(ck), 7);
  // Resuming with a budget of 0 evaluates nothing: everything is in the checkpoint.
  o.resume = true;
  o.budget = 0;
  SweepRunner again(ev, o);
  EXPECT_EQ(again.evaluate(), SweepStatus::finished);
  EXPECT_EQ(again.evaluated(), 0);
  EXPECT_EQ(json_bytes(again.finish({})), json_bytes(reference()));
  EXPECT_FALSE(fs::exists(ck));
}

// Success when making a runner with `o` throws an InputError for `field`
// whose message holds `part` and names no command-line flag.
::testing::AssertionResult refused(const SweepRunnerOptions& o, const std::string& field,
                                   const std::string& part) {
  static const SweepEvaluator ev = quarter_sweep();
  try {
    SweepRunner r(ev, o);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (e.field() != field || what.find(part) == std::string::npos || what.find("--") != std::string::npos)
      return ::testing::AssertionFailure() << "field '" << e.field() << "': " << what;
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError";
}

TEST(SweepRunner, BadOptionsAreRefusedByField) {
  SweepRunnerOptions o;
  o.jobs = -1;
  EXPECT_TRUE(refused(o, "jobs", "-1: need 1 to 256 (0: every core)"));
  o.jobs = kMaxSweepJobs + 1;
  EXPECT_TRUE(refused(o, "jobs", "257: need 1 to 256"));
  o.jobs = 1;
  o.budget = -2;
  EXPECT_TRUE(refused(o, "budget", "need N >= 0"));
  o.budget = -1;
  o.resume = true;  // nothing to resume from
  EXPECT_TRUE(refused(o, "resume", "no checkpoint"));
  o.resume = false;
  o.shard = {0, 2};
  o.distribution.rank = 0;
  o.distribution.size = 2;
  EXPECT_TRUE(refused(o, "shard", "is sharded by rank already"));
  // The thread pool alone checks its thread count the same way.
  SweepRunOptions p;
  p.jobs = 0;
  try {
    (void)run_sweep_points(quarter_sweep(), {0}, p);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "jobs");
  }
}

// A shard of a runner holds p % N == I, and its result is that shard.
TEST(SweepRunner, ShardResult) {
  SweepRunnerOptions o;
  o.jobs = 1;
  o.shard = {1, 4};
  const SweepOutcome out = run_sweep(quarter_sweep(), o);
  ASSERT_EQ(out.status, SweepStatus::finished);
  ASSERT_EQ(out.result.points.size(), 2u);
  EXPECT_EQ(out.result.points[0].index, 1);
  EXPECT_EQ(out.result.points[1].index, 5);
  EXPECT_EQ(out.result.shard.count, 4);
  EXPECT_EQ(sweep_point_json(out.result.points[1]), sweep_point_json(reference().points[5]));
}

// Ranks as threads: exchange() is a collective that hands every rank's value to every rank.
class ThreadWorld {
 public:
  explicit ThreadWorld(int size) : size_(size), slots_(static_cast<std::size_t>(size)) {}
  std::vector<std::string> exchange(int rank, std::string value) {
    std::unique_lock<std::mutex> lock(mutex_);
    const long round = round_;
    slots_[static_cast<std::size_t>(rank)] = std::move(value);
    if (++arrived_ == size_) {
      result_ = slots_;
      arrived_ = 0;
      ++round_;
      cv_.notify_all();
    } else {
      cv_.wait(lock, [&] { return round_ != round; });
    }
    return result_;
  }
  SweepDistribution rank(int r) {
    SweepDistribution d;
    d.rank = r;
    d.size = size_;
    d.gather = [this, r](const std::vector<SweepPoint>& mine, std::size_t num_metrics) {
      const std::vector<std::string> all = exchange(r, sweep_points_to_lines(mine));
      std::string text;
      for (const auto& t : all) text += t;
      return r == 0 ? sweep_points_from_lines(text, num_metrics, "thread gather") : std::vector<SweepPoint>{};
    };
    d.any = [this, r](bool mine) {
      bool any = false;
      for (const auto& v : exchange(r, mine ? "1" : "0")) any = any || v == "1";
      return any;
    };
    return d;
  }

 private:
  int size_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::string> slots_, result_;
  int arrived_ = 0;
  long round_ = 0;
};

TEST(SweepRunner, TwoRanksGiveTheSingleProcessResult) {
  const SweepEvaluator ev = quarter_sweep();
  const std::string ck = fresh_dir("sweep_runner/ranks") + "/run.checkpoint";
  ThreadWorld world(2);
  SweepStatus status[2];
  SweepResult result[2];
  long done[2] = {0, 0};
  auto rank_run = [&](int r, long budget, bool resume) {
    SweepRunnerOptions o;
    o.jobs = 1;
    o.budget = budget;
    o.resume = resume;
    o.checkpoint = ck;
    o.distribution = world.rank(r);
    SweepRunner run(ev, o);
    EXPECT_EQ(run.checkpoint(), ck + ".rank" + std::to_string(r));
    EXPECT_EQ(run.shard().index, r);
    EXPECT_EQ(run.in_shard(), 3);
    status[r] = run.evaluate();
    done[r] = run.done();
    if (status[r] == SweepStatus::finished) result[r] = run.finish({});
  };
  auto both = [&](long budget0, long budget1, bool resume) {
    std::thread t1([&] { rank_run(1, budget1, resume); });
    rank_run(0, budget0, resume);
    t1.join();
  };
  // Rank 1 stops by its budget: both ranks are unfinished, both keep their checkpoints.
  both(-1, 1, false);
  EXPECT_EQ(status[0], SweepStatus::over_budget);
  EXPECT_EQ(status[1], SweepStatus::over_budget);
  EXPECT_EQ(done[0], 3);
  EXPECT_EQ(done[1], 1);
  EXPECT_TRUE(fs::exists(ck + ".rank0"));
  EXPECT_TRUE(fs::exists(ck + ".rank1"));
  // Resumed: rank 0 has the whole result, rank 1 an empty one; no checkpoint is left.
  both(-1, -1, true);
  ASSERT_EQ(status[0], SweepStatus::finished);
  ASSERT_EQ(status[1], SweepStatus::finished);
  EXPECT_EQ(json_bytes(result[0]), json_bytes(reference()));
  EXPECT_TRUE(result[1].points.empty());
  EXPECT_FALSE(fs::exists(ck + ".rank0"));
  EXPECT_FALSE(fs::exists(ck + ".rank1"));
}

}  // namespace
}  // namespace hydronet::test
