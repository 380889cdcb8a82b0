// Throughput of full design-point evaluations of the HIS truck (issue:
// sweeps): build the system at the point's parameters, then every Table 1
// index with the RMS grid converged to 0.1 %. Side by side: one thread, and the
// sweep runner on 1 and 2 threads over the same points, so the figures that
// matter are the ratios. Run:
//   build/bench/hydronet_bench --benchmark_filter='Design|Sweep' --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/components/register.hpp>

namespace {

hydronet::SweepEvaluator make_evaluator() {
  hydronet::SweepSpec spec;
  spec.system = std::string(HYDRONET_SOURCE_DIR) + "/netlists/systems/tri_axle_his.json";
  // R_T and R_B around the design point: every point is a different network.
  spec.variables = {hydronet::parse_sweep_variable("R_T=0.8e9:1.25e9:8:log"),
                    hydronet::parse_sweep_variable("R_B=5e9:7e9:8")};
  return hydronet::SweepEvaluator(spec, hydronet::default_registry());
}

// One evaluation per iteration, on the calling thread.
void BM_DesignPointEvaluation(benchmark::State& state) {
  const hydronet::SweepEvaluator ev = make_evaluator();
  long i = 0;
  for (auto _ : state) {
    const hydronet::SweepPoint p = ev.evaluate(i++ % ev.num_points());
    if (!p.ok()) state.SkipWithError(p.error.c_str());
    benchmark::DoNotOptimize(p.metrics.data());
  }
  state.SetItemsProcessed(state.iterations());  // evaluations per second
}

// The sweep runner over all 64 points per iteration on `jobs` threads.
void BM_SweepThroughput(benchmark::State& state) {
  const hydronet::SweepEvaluator ev = make_evaluator();
  std::vector<long> points;
  for (long i = 0; i < ev.num_points(); ++i) points.push_back(i);
  hydronet::SweepRunOptions opt;
  opt.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const std::vector<hydronet::SweepPoint> r = hydronet::run_sweep_points(ev, points, opt);
    benchmark::DoNotOptimize(r.data());
  }
  state.SetItemsProcessed(state.iterations() * ev.num_points());  // evaluations per second
  state.counters["jobs"] = static_cast<double>(opt.jobs);
}

}  // namespace

BENCHMARK(BM_DesignPointEvaluation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
