// The shipped HIS circuit's port impedance at 1000 frequencies, exactly the work
// of one hydronet.impedance() call from Python (build the network, solve, copy
// Z out), so bench/python_overhead.py can put the two side by side.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>

namespace {

void BM_HisPortImpedance1000(benchmark::State& state) {
  const hydronet::Netlist nl =
      hydronet::Netlist::load(HYDRONET_SOURCE_DIR "/netlists/circuits/roll_resistant_tri_axle.json");
  const std::vector<double> freqs = hydronet::log_grid(0.1, 100.0, 1000);
  const std::vector<std::string> ports{"I/st7", "II/st7"};
  std::vector<std::complex<double>> out(freqs.size() * ports.size() * ports.size());
  for (auto _ : state) {
    const hydronet::Network net = nl.build(hydronet::default_registry());
    hydronet::PortImpedance pz(net, ports);
    std::vector<Eigen::MatrixXcd> z(freqs.size());
    for (std::size_t k = 0; k < freqs.size(); ++k) pz.compute({0.0, 2.0 * M_PI * freqs[k]}, z[k]);
    std::size_t n = 0;
    for (const auto& zk : z)
      for (int i = 0; i < zk.rows(); ++i)
        for (int j = 0; j < zk.cols(); ++j) out[n++] = zk(i, j);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_HisPortImpedance1000)->Unit(benchmark::kMillisecond);

}  // namespace
