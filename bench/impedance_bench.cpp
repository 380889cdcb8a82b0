// Per-frequency cost of the port-impedance loop: KLU (refactor, fixed pattern)
// against the dense-LU path on the same networks, side by side so the figure
// that matters is the ratio (these machines are noisy). Run:
//   build/bench/hydronet_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>

namespace {

using hydronet::cplx;

// A branched HIS-like network of `sections` sections: valve + distributed line
// + volume per section on a main line, a side branch with an accumulator every
// fourth section.
hydronet::Network make_network(int sections) {
  std::string c;
  auto add = [&c](const std::string& s) { c += (c.empty() ? "" : ",") + s; };
  for (int k = 0; k < sections; ++k) {
    const std::string a = "n" + std::to_string(k), m = "m" + std::to_string(k),
                      b = "n" + std::to_string(k + 1);
    add(R"({"name":"v)" + std::to_string(k) + R"(","type":"Valve","ports":{"a":")" + a + R"(","b":")" + m +
        R"("},"params":{"loss_coefficient":1e9}})");
    add(R"({"name":"p)" + std::to_string(k) + R"(","type":"Pipe","ports":{"a":")" + m + R"(","b":")" + b +
        R"("},"params":{"length":1.0,"diameter":0.02}})");
    add(R"({"name":"c)" + std::to_string(k) + R"(","type":"Volume","ports":{"a":")" + b +
        R"("},"params":{"volume":2e-4}})");
    if (k % 4 == 0)
      add(R"({"name":"a)" + std::to_string(k) + R"(","type":"Accumulator","ports":{"a":")" + m +
          R"("},"params":{"precharge_pressure":2e6,"precharge_volume":1e-3,"working_pressure":3.5e6}})");
  }
  const std::string text =
      R"({"fluid":{"density":870,"kinematic_viscosity":3.2e-5,"bulk_modulus":1.1e9},"components":[)" + c +
      "]}";
  return hydronet::Netlist::parse(text, "bench.json").build(hydronet::default_registry());
}

void run(benchmark::State& state, hydronet::SolverKind kind) {
  const hydronet::Network net = make_network(static_cast<int>(state.range(0)));
  hydronet::PortImpedance pz(net, {"n0", "n" + std::to_string(state.range(0))}, kind);
  Eigen::MatrixXcd z;
  double f_hz = 0.5;
  for (auto _ : state) {
    pz.compute(cplx(0.0, 2.0 * M_PI * f_hz), z);
    benchmark::DoNotOptimize(z.data());
    f_hz = f_hz < 80.0 ? f_hz * 1.01 : 0.5;
  }
  state.counters["unknowns"] = net.size();
  state.SetItemsProcessed(state.iterations());  // frequencies per second
}

void BM_PortImpedance_Klu(benchmark::State& state) { run(state, hydronet::SolverKind::Klu); }
void BM_PortImpedance_Dense(benchmark::State& state) { run(state, hydronet::SolverKind::Dense); }

}  // namespace

BENCHMARK(BM_PortImpedance_Klu)->Arg(7)->Arg(28)->Arg(112)->Arg(448);
BENCHMARK(BM_PortImpedance_Dense)->Arg(7)->Arg(28)->Arg(112);
