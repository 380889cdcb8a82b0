// The transient of the shipped tri-axle HIS truck: 3 s after the default bump
// (50 mm, 0.5 m, at 5 m) on both tracks at the system's speed, rtol 1e-6, the
// default BDF order (2). The system is built once outside the loop; each
// iteration is one integration (IDA + KLU on the lumped DAE) with the default
// outputs sampled every 3 ms. The steps taken are reported as a counter.
// BM_Transient_TriAxleHisStepSteer: 10 s of the same truck's ISO 7401 step
// steer (a_y = 0.3 g, rise 0.15 s) at rtol 1e-6, outputs every 10 ms (issue
// 16's target: under 1 s on one core). docs/performance.md quotes both. Run:
//   build/bench/hydronet_bench --benchmark_filter=Transient --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <string>

#include <hydronet/analysis/transient.hpp>
#include <hydronet/components/register.hpp>

namespace {

void BM_Transient_TriAxleHisBump(benchmark::State& state) {
  const hydronet::System sys =
      hydronet::System::load(std::string(HYDRONET_SOURCE_DIR) + "/netlists/systems/tri_axle_his.json");
  const hydronet::SystemModel model = sys.build(hydronet::default_registry());
  hydronet::TransientInputs in;
  in.road.push_back(hydronet::RoadEvent::parse("bump"));
  hydronet::TransientOptions opt;
  opt.t_end = 3.0;
  opt.rtol = 1e-6;
  long steps = 0;
  for (auto _ : state) {
    const hydronet::TransientResult r = hydronet::transient(model, in, opt);
    if (!r.complete) state.SkipWithError(r.failure.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r.values.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Transient_TriAxleHisBump)->Unit(benchmark::kMillisecond);

void BM_Transient_TriAxleHisStepSteer(benchmark::State& state) {
  const hydronet::System sys =
      hydronet::System::load(std::string(HYDRONET_SOURCE_DIR) + "/netlists/systems/tri_axle_his.json");
  const hydronet::SystemModel model = sys.build(hydronet::default_registry());
  const hydronet::TransientInputs in = hydronet::parse_transient_inputs({"step_steer:ay=2.942"});
  hydronet::TransientOptions opt;
  opt.t_end = 10.0;
  opt.rtol = 1e-6;
  opt.dt_output = 0.01;
  long steps = 0;
  for (auto _ : state) {
    const hydronet::TransientResult r = hydronet::transient(model, in, opt);
    if (!r.complete) state.SkipWithError(r.failure.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r.values.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Transient_TriAxleHisStepSteer)->Unit(benchmark::kMillisecond);

}  // namespace
