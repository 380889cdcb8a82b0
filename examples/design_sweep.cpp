// A design sweep from C++: the roll damper valve R_A against the direction
// damper R_B on the HIS truck, on two threads, then the feasible set under a
// limit on body roll and its best compromise (the library behind
// `hydronet sweep`, docs/design-study.md).
//
//   build/examples/example_design_sweep netlists/systems/tri_axle_his.json
#include <cmath>
#include <cstdio>
#include <exception>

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

    std::vector<long> points;
    for (long p = 0; p < sweep.num_points(); ++p) points.push_back(p);
    hydronet::SweepRunOptions run;
    run.jobs = 2;
    run.on_point = [](const hydronet::SweepPoint& p) {  // completion order, serialised
      if (!p.ok()) std::fprintf(stderr, "point %ld failed: %s\n", p.index, p.error.c_str());
    };
    hydronet::SweepResult result =
        hydronet::SweepResult::from(sweep, {}, hydronet::run_sweep_points(sweep, points, run));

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
