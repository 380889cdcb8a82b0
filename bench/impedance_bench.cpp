// Per-frequency cost of the port-impedance loop: KLU (refactor, fixed pattern)
// against the dense-LU path on the same networks, side by side so the figure
// that matters is the ratio (these machines are noisy). Run:
//   build/bench/hydronet_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/linear_solver.hpp>
#include <hydronet/network/netlist.hpp>

// LAPACK (Fortran) band LU, for the floor the ladder benchmark compares with.
extern "C" {
void zgbtrf_(const int* m, const int* n, const int* kl, const int* ku, std::complex<double>* ab,
             const int* ldab, int* ipiv, int* info);
void zgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
             const std::complex<double>* ab, const int* ldab, const int* ipiv, std::complex<double>* b,
             const int* ldb, int* info, std::size_t trans_len);
}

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
void BM_PortImpedance_Auto(benchmark::State& state) { run(state, hydronet::SolverKind::Auto); }

// The ladder: a 10 m, 12 mm line as one lumped Pipe of `sections` Pi sections.
hydronet::Network ladder_network(int sections) {
  const std::string text =
      R"({"fluid":{"density":870,"kinematic_viscosity":3.2e-5,"bulk_modulus":1.1e9},"components":[)"
      R"({"name":"line","type":"Pipe","ports":{"a":"in","b":"end"},"params":{"length":10,"diameter":0.012,)"
      R"("model":"lumped","segments":)" +
      std::to_string(sections) + "}}]}";
  return hydronet::Netlist::parse(text, "ladder.json").build(hydronet::default_registry());
}

// The ladder of docs/performance.md: a 10 m, 12 mm line as one lumped Pipe of
// N Pi sections (2N + 1 unknowns). The figure that matters is ns per unknown
// per frequency (counter "ns_per_unknown"), side by side for Auto (a one-port
// of two-terminal elements: the series-parallel reduction), the band LU and
// KLU.
void ladder(benchmark::State& state, hydronet::SolverKind kind) {
  const hydronet::Network net = ladder_network(static_cast<int>(state.range(0)));
  hydronet::PortImpedance pz(net, {"in"}, kind);
  Eigen::MatrixXcd z;
  double f_hz = 0.1;
  for (auto _ : state) {
    pz.compute(cplx(0.0, 2.0 * M_PI * f_hz), z);
    benchmark::DoNotOptimize(z.data());
    f_hz = f_hz < 1000.0 ? f_hz * 1.047 : 0.1;
  }
  state.counters["unknowns"] = net.size();
  state.counters["ns_per_unknown"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * net.size() * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations());
}
void BM_Ladder_Auto(benchmark::State& state) { ladder(state, hydronet::SolverKind::Auto); }
void BM_Ladder_Banded(benchmark::State& state) { ladder(state, hydronet::SolverKind::Banded); }

// The floor the issue names: LAPACK's band LU (zgbtrf + zgbtrs, partial
// pivoting) on the same matrix in the same order, assembled the same way.
void BM_Ladder_Lapack(benchmark::State& state) {
  const hydronet::Network net = ladder_network(static_cast<int>(state.range(0)));
  const hydronet::SparsePattern& p = net.pattern();
  const std::vector<int> order = hydronet::reverse_cuthill_mckee(p);
  std::vector<int> position(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  const hydronet::Bandwidth b = hydronet::bandwidth(p, position);
  int n = p.n, kl = b.lower, ku = b.upper, ldab = 2 * b.lower + b.upper + 1, nrhs = 1, info = 0;
  std::vector<int> slot(p.row_idx.size()), ipiv(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int i = position[p.row_idx[k]], j = position[c];
      slot[k] = j * ldab + (kl + ku + i - j);  // AB(kl+ku+1+i-j, j), column-major
    }
  std::vector<cplx> values(p.row_idx.size()), ab(static_cast<std::size_t>(ldab) * n), rhs(n);
  const int in = position[net.node_index("in")];
  double f_hz = 0.1;
  for (auto _ : state) {
    net.assemble(cplx(0.0, 2.0 * M_PI * f_hz), values.data());
    std::fill(ab.begin(), ab.end(), cplx(0.0));
    for (std::size_t k = 0; k < slot.size(); ++k) ab[slot[k]] += values[k];
    zgbtrf_(&n, &n, &kl, &ku, ab.data(), &ldab, ipiv.data(), &info);
    std::fill(rhs.begin(), rhs.end(), cplx(0.0));
    rhs[in] = 1.0;
    const char trans = 'N';
    zgbtrs_(&trans, &n, &kl, &ku, &nrhs, ab.data(), &ldab, ipiv.data(), rhs.data(), &n, &info, 1);
    benchmark::DoNotOptimize(rhs.data());
    f_hz = f_hz < 1000.0 ? f_hz * 1.047 : 0.1;
  }
  if (info != 0) state.SkipWithError("zgbtrf/zgbtrs failed");
  state.counters["unknowns"] = n;
  state.counters["ns_per_unknown"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations());
}
void BM_Ladder_Klu(benchmark::State& state) { ladder(state, hydronet::SolverKind::Klu); }

}  // namespace

BENCHMARK(BM_PortImpedance_Klu)->Arg(7)->Arg(28)->Arg(112)->Arg(448);
BENCHMARK(BM_PortImpedance_Dense)->Arg(7)->Arg(28)->Arg(112);
BENCHMARK(BM_PortImpedance_Auto)->Arg(7)->Arg(28)->Arg(112)->Arg(448);
BENCHMARK(BM_Ladder_Auto)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_Ladder_Banded)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_Ladder_Klu)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_Ladder_Lapack)->Arg(1000)->Arg(10000)->Arg(100000);
