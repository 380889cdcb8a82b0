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

// Integrates the tri-axle HIS truck over `inputs` once per iteration.
void run_his(benchmark::State& state, const hydronet::TransientInputs& in, double t_end, double dt_output) {
  const hydronet::System sys =
      hydronet::System::load(std::string(HYDRONET_SOURCE_DIR) + "/netlists/systems/tri_axle_his.json");
  const hydronet::SystemModel model = sys.build(hydronet::default_registry());
  hydronet::TransientOptions opt;
  opt.t_end = t_end;
  opt.rtol = 1e-6;
  opt.dt_output = dt_output;
  long steps = 0;
  for (auto _ : state) {
    const hydronet::TransientResult r = hydronet::transient(model, in, opt);
    if (!r.complete) state.SkipWithError(r.failure.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r.values.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_Transient_TriAxleHisBump(benchmark::State& state) {
  hydronet::TransientInputs in;
  in.road.push_back(hydronet::RoadEvent::parse("bump"));
  run_his(state, in, 3.0, 0.0);  // outputs every t_end / 1000 = 3 ms
}
BENCHMARK(BM_Transient_TriAxleHisBump)->Unit(benchmark::kMillisecond);

void BM_Transient_TriAxleHisStepSteer(benchmark::State& state) {
  run_his(state, hydronet::parse_transient_inputs({"step_steer:ay=2.942"}), 10.0, 0.01);
}
BENCHMARK(BM_Transient_TriAxleHisStepSteer)->Unit(benchmark::kMillisecond);

}  // namespace
