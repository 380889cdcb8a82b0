// A design sweep from C++: the roll damper valve R_A against the direction
// damper R_B on the HIS truck, on two threads, then the feasible set under a
// limit on body roll and its best compromise (the library behind
// `hydronet sweep`, docs/design-study.md).
//
// The run is stopped part way, as a long run would be by Ctrl-C (a flag the
// caller sets; here after 5 points) and by its budget, then resumed from its
// checkpoint; the result equals an uninterrupted run byte for byte.
//
//   build/examples/example_design_sweep netlists/systems/tri_axle_his.json
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/components/register.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SYSTEM\n", argv[0]);
    return 2;
  }
  try {
    hydronet::SweepSpec spec;
    spec.system = argv[1];
    spec.variables = {hydronet::parse_sweep_variable("R_A=0,0.4e9,1.6e9,6.4e9"),
                      hydronet::parse_sweep_variable("R_B=3e9:12e9:3:log")};
    spec.metrics = {"roll_angle", "a_w", "dlc.*"};
    const hydronet::SweepEvaluator sweep(spec, hydronet::default_registry());  // loads and checks once

    // The uninterrupted run (no checkpoint), for comparison.
    hydronet::SweepRunnerOptions whole;
    whole.jobs = 2;
    const hydronet::SweepResult uninterrupted = hydronet::run_sweep(sweep, whole).result;

    // A run with a checkpoint, cancelled after 5 points: the flag is what a
    // SIGINT handler would set; the points in flight finish and are kept.
    const std::string checkpoint = "example_design_sweep.checkpoint";  // in the working directory
    std::filesystem::remove(checkpoint);
    std::atomic<bool> stop{false};
    hydronet::SweepRunnerOptions run;
    run.jobs = 2;
    run.checkpoint = checkpoint;
    run.cancel = &stop;
    run.on_progress = [&](long done, long) {
      if (done == 5) stop = true;
    };
    {
      hydronet::SweepRunner first(sweep, run);
      const hydronet::SweepStatus status = first.evaluate();
      std::printf("first run: %s after %ld of %ld points\n",
                  status == hydronet::SweepStatus::cancelled ? "cancelled" : "not cancelled?", first.done(),
                  first.in_shard());
    }
    // Resume from the checkpoint with a budget of 4 new points, then to the end.
    run.cancel = nullptr;
    run.on_progress = {};
    run.resume = true;
    run.budget = 4;
    {
      hydronet::SweepRunner second(sweep, run);
      (void)second.evaluate();
      std::printf("second run: %ld new points, %ld of %ld done\n", second.evaluated(), second.done(),
                  second.in_shard());
    }
    run.budget = -1;
    hydronet::SweepRunner last(sweep, run);
    if (last.evaluate() != hydronet::SweepStatus::finished)
      throw std::runtime_error("the last run is unfinished");
    // The checkpoint is removed once the store function returns (here nothing is stored).
    hydronet::SweepResult result = last.finish([](hydronet::SweepResult&) {});
    const bool same = result.to_json().dump() == uninterrupted.to_json().dump();
    std::printf("last run: %ld new points; resumed result %s the uninterrupted run\n", last.evaluated(),
                same ? "equals" : "DIFFERS FROM");
    if (!same || std::filesystem::exists(checkpoint)) return 1;
    for (const hydronet::SweepPoint& p : result.points)
      if (!p.ok()) std::fprintf(stderr, "point %ld failed: %s\n", p.index, p.error.c_str());

    std::printf("%8s %8s %12s %10s %8s\n", "R_A", "R_B", "RAD [rad]", "a_w", "DLC fl");
    const int rad = result.metric_column("roll_angle"), aw = result.metric_column("a_w"),
              dlc = result.metric_column("dlc.fl");
    for (const hydronet::SweepPoint& p : result.points) {
      const std::vector<double> v = result.point_values(p.index);
      std::printf("%8.2g %8.2g %12.5e %10.4f %8.4f\n", v[0], v[1], p.metrics[rad], p.metrics[aw],
                  p.metrics[dlc]);
    }

    // Feasible designs: body roll at most 4.5 mrad; best compromise by the mean of
    // eta = (max - x)/(max - min) over the metrics (Ding et al. 2016, Fig. 20).
    hydronet::SelectionSpec select;
    select.limits = {hydronet::SweepLimit::parse("roll_angle<=4.5e-3")};
    const hydronet::Selection s = hydronet::select_points(result, select);
    const hydronet::SelectionGroup& g = s.groups.front();
    if (g.best < 0) {
      std::printf("no design meets RAD <= 4.5e-3 rad\n");
      return 0;
    }
    const std::vector<double> best = result.point_values(g.best);
    std::printf("%zu of %zu designs feasible; best compromise R_A = %.3g, R_B = %.3g\n", g.feasible.size(),
                result.points.size(), best[0], best[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
