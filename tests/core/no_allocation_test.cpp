// The per-frequency loop allocates nothing: the pattern is fixed at build time,
// values are restamped into the same arrays and KLU refactorises in place.
// Oracle: counting every operator new and every SuiteSparse (KLU) allocation
// while a sweep runs.
#include <gtest/gtest.h>

#include <SuiteSparse_config.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* (*g_klu_malloc)(size_t) = nullptr;
void* (*g_klu_calloc)(size_t, size_t) = nullptr;
void* (*g_klu_realloc)(void*, size_t) = nullptr;

void* counting_malloc(size_t n) {
  if (g_counting) ++g_allocations;
  return g_klu_malloc(n);
}
void* counting_calloc(size_t n, size_t m) {
  if (g_counting) ++g_allocations;
  return g_klu_calloc(n, m);
}
void* counting_realloc(void* p, size_t n) {
  if (g_counting) ++g_allocations;
  return g_klu_realloc(p, n);
}
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace hydronet {
namespace {

TEST(NoAllocation, ImpedanceSweepAllocatesNothingPerFrequency) {
  g_klu_malloc = SuiteSparse_config.malloc_func;
  g_klu_calloc = SuiteSparse_config.calloc_func;
  g_klu_realloc = SuiteSparse_config.realloc_func;
  SuiteSparse_config.malloc_func = counting_malloc;
  SuiteSparse_config.calloc_func = counting_calloc;
  SuiteSparse_config.realloc_func = counting_realloc;

  // Every component kind, distributed and lumped lines, a neck accumulator.
  const Network net = test::build_text(R"({"components": [
    {"name": "v1", "type": "Valve", "ports": {"a": "p1", "b": "n1"}, "params": {"loss_coefficient": 1e9}},
    {"name": "v0", "type": "Valve", "ports": {"a": "n1", "b": "n2"}, "params": {"loss_coefficient": 0}},
    {"name": "o1", "type": "Orifice", "ports": {"a": "n2", "b": "n3"}, "params": {"area": 1e-5, "operating_flow": 1e-4}},
    {"name": "l1", "type": "Inertance", "ports": {"a": "n3", "b": "n4"}, "params": {"inertance": 1e7}},
    {"name": "pd", "type": "Pipe", "ports": {"a": "n4", "b": "n5"}, "params": {"length": 4, "diameter": 0.02}},
    {"name": "px", "type": "Pipe", "ports": {"a": "n5", "b": "n6"}, "params": {"length": 1, "diameter": 0.01, "friction": "dissipative"}},
    {"name": "pl", "type": "Pipe", "ports": {"a": "n6", "b": "p2"}, "params": {"length": 2, "diameter": 0.016, "model": "lumped", "segments": 8}},
    {"name": "vol", "type": "Volume", "ports": {"a": "p1"}, "params": {"volume": 3e-4}},
    {"name": "acc", "type": "Accumulator", "ports": {"a": "n5"}, "params": {"precharge_pressure": 2e6, "precharge_volume": 3e-3, "working_pressure": 3.5e6, "neck_loss_coefficient": 1e8}}
  ]})");
  // Both per-frequency paths: KLU refactorisation and the band LU (Auto's choice here).
  long in_loop = 0;
  int klu_full_factorizations = 0;
  double checksum = 0.0;
  for (SolverKind kind : {SolverKind::Klu, SolverKind::Banded}) {
    PortImpedance pz(net, {"p1", "p2"}, kind);
    Eigen::MatrixXcd z;
    pz.compute(cplx(0.0, 2.0 * M_PI * 0.5), z);  // first call: symbolic + numeric factor
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 200; ++k) {
      const double f_hz = 0.5 * std::pow(10.0, 3.0 * k / 199.0);
      pz.compute(cplx(0.0, 2.0 * M_PI * f_hz), z);
      checksum += std::abs(z(0, 1));
    }
    g_counting = false;
    in_loop += g_allocations.load();
    if (kind == SolverKind::Klu) klu_full_factorizations = pz.solver().full_factorizations();
  }

  // The series-parallel reduction of a one-port of lumped elements.
  const Network lumped = test::build_text(R"({"components": [
    {"name": "v1", "type": "Valve", "ports": {"a": "p1", "b": "n1"}, "params": {"loss_coefficient": 1e9}},
    {"name": "l1", "type": "Inertance", "ports": {"a": "n1", "b": "n2"}, "params": {"inertance": 1e7}},
    {"name": "pl", "type": "Pipe", "ports": {"a": "n2", "b": "n3"}, "params": {"length": 2, "diameter": 0.016, "model": "lumped", "segments": 8}},
    {"name": "vol", "type": "Volume", "ports": {"a": "p1"}, "params": {"volume": 3e-4}},
    {"name": "acc", "type": "Accumulator", "ports": {"a": "n3"}, "params": {"precharge_pressure": 2e6, "precharge_volume": 3e-3, "working_pressure": 3.5e6, "neck_loss_coefficient": 1e8}}
  ]})");
  {
    // Counts the allocations of 200 frequencies of compute(s) after a first one.
    auto sweep = [&](auto& solver, auto& out, auto&& value) {
      solver.compute(cplx(0.0, 2.0 * M_PI * 0.5), out);
      g_allocations = 0;
      g_counting = true;
      for (int k = 0; k < 200; ++k) {
        solver.compute(cplx(0.0, 2.0 * M_PI * 0.5 * std::pow(10.0, 3.0 * k / 199.0)), out);
        checksum += std::abs(value(out));
      }
      g_counting = false;
      in_loop += g_allocations.load();
    };
    PortImpedance pz(lumped, {"p1"});
    ASSERT_TRUE(pz.reduced());
    Eigen::MatrixXcd z;
    sweep(pz, z, [](const Eigen::MatrixXcd& m) { return m(0, 0); });
    // Transfer ratios by the same reduction, the pressures run back from the port.
    TransferRatio tr(lumped, "p1", {"n1", "n3"});
    ASSERT_TRUE(tr.reduced());
    Eigen::VectorXcd h;
    sweep(tr, h, [](const Eigen::VectorXcd& v) { return v[1]; });
  }

  // The counters see both kinds of allocation (so the zero above can fail):
  // a fresh solver allocates its KLU symbolic analysis and its vectors.
  g_allocations = 0;
  g_counting = true;
  { PortImpedance fresh(net, {"p1"}); }
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
  g_allocations = 0;
  g_counting = true;
  {
    KluSolver klu;
    klu.analyze(net.pattern());
  }
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0) << "the SuiteSparse allocation hook is not counting";

  SuiteSparse_config.malloc_func = g_klu_malloc;
  SuiteSparse_config.calloc_func = g_klu_calloc;
  SuiteSparse_config.realloc_func = g_klu_realloc;

  EXPECT_TRUE(std::isfinite(checksum));
  EXPECT_EQ(in_loop, 0) << "allocations inside the per-frequency loop";
  EXPECT_EQ(klu_full_factorizations, 1) << "refactorisation should not re-pivot here";
}

}  // namespace
}  // namespace hydronet
