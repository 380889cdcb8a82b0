// "No allocation in the per-frequency loop", measured for the coupled vehicle
// and the random response: this program (its own executable, tests/CMakeLists.txt)
// interposes malloc and friends for the whole process, so every heap allocation
// counts, whether from operator new, Eigen's aligned_malloc (which bypasses
// operator new) or KLU. tests/core/no_allocation_test.cpp covers the network
// solve alone with operator new and KLU's hooks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/system.hpp>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
thread_local bool t_counting = false;
thread_local long t_allocations = 0;
inline void count() {
  if (t_counting) ++t_allocations;
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  count();
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

namespace hydronet {
namespace {

// Allocations made by f() on this thread.
template <class F>
long allocations(F&& f) {
  t_allocations = 0;
  t_counting = true;
  f();
  t_counting = false;
  return t_allocations;
}

SystemModel his() {
  System s = System::load(std::string(HYDRONET_SOURCE_DIR) + "/netlists/systems/tri_axle_his.json");
  SystemBuildOptions o;
  o.skip_lumped_network = true;
  return s.build(default_registry(), o);
}

cplx s_at(double f_hz) { return {0.0, 2.0 * M_PI * f_hz}; }

TEST(NoAllocation, CountingSeesAllocations) {
  // The interposition works: a vector and an Eigen matrix are counted.
  EXPECT_GE(allocations([] {
              std::vector<double> v(100);
              Eigen::MatrixXd m(10, 10);
              v[0] = static_cast<double>(m.size());
            }),
            2);
}

TEST(NoAllocation, CoupledResponsePerFrequency) {
  // The coupled truck solve at a frequency: network assembly (distributed
  // lines, Bessel-function line model), KLU refactor and solves, strut
  // stiffness, vehicle LU, the track-factored right-hand side.
  const SystemModel m = his();
  CoupledResponse solver(m);
  const RoadInputs road(m.vehicle, RoadSpectrum::parse("gravel"), 20.0, Coherence::Isotropic);
  Eigen::MatrixXcd e = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(m.vehicle.road_inputs.size()), 2), x,
                   xe, sw;
  for (std::size_t i = 0; i < m.vehicle.road_inputs.size(); ++i)
    e(static_cast<Eigen::Index>(i), road.track(static_cast<int>(i))) = 1.0;
  solver.compute(s_at(1.0), x);  // first call sizes the outputs
  solver.compute(s_at(1.0), e, xe);
  road.spectral_matrix(1.0, sw);
  const long n = allocations([&] {
    for (int k = 0; k < 200; ++k) {
      const double f = 0.5 * std::pow(160.0, k / 199.0);
      solver.compute(s_at(f), x);
      solver.compute(s_at(f), e, xe);
      road.spectral_matrix(f, sw);
      (void)road.track_coherence(f);
    }
  });
  EXPECT_EQ(n, 0) << "allocations in 200 frequencies";
}

TEST(NoAllocation, RandomResponseAllocatesPerRefinementNotPerFrequency) {
  // One more refinement level adds 736 frequencies but only the level's own
  // allocations (the grid, the PSD table, the map of ~40 RMS values): the
  // difference stays far below one allocation per frequency.
  const SystemModel m = his();
  const RoadInputs road(m.vehicle, RoadSpectrum::parse("gravel"), 20.0, Coherence::Isotropic);
  auto run = [&](int max_points) {
    RandomResponseOptions o;
    o.tolerance = 1e-12;  // refine until max_points
    o.max_points = max_points;
    o.psd_outputs.clear();
    return allocations([&] { (void)random_response(m, road, o); });
  };
  const long three = run(737), four = run(1473);
  std::printf("[ allocs   ] 3 levels (737 frequencies): %ld, 4 levels (1473): %ld\n", three, four);
  EXPECT_LT(four - three, 200) << "736 more frequencies";
}

}  // namespace
}  // namespace hydronet
