// Independent items (frequencies) split over threads.
//
//   for_each_parallel(freqs.size(), jobs,
//                     [&] { return PortImpedance(net, ports); },   // one state per thread
//                     [&](PortImpedance& pz) { pz.compute(s0, z0); },  // before its block
//                     [&](PortImpedance& pz, std::size_t k) { pz.compute(s(k), out[k]); });
//
// Each thread takes one contiguous block of items in order and its own state,
// built by make_state and first given `prime` (a solver that keeps the pivot
// sequence of its first factorisation is primed at the first item, so every
// thread pivots as the serial loop does and results are identical for any
// number of threads). When items fail, the exception of the lowest-numbered
// failing item is rethrown after every thread has stopped: the same error as
// the serial loop gives.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

// Threads of one process: beyond any machine this runs on, and a bound on
// what a typo (-j 100000) starts.
inline constexpr int kMaxJobs = 256;
// InputError for the field "jobs" unless 1 <= jobs <= kMaxJobs (or 0, "every
// core", when zero_is_every_core).
void check_jobs(int jobs, bool zero_is_every_core = false);
// jobs, with 0 read as every core (std::thread::hardware_concurrency, at least 1).
int resolve_jobs(int jobs);

template <class MakeState, class Prime, class Body>
void for_each_parallel(std::size_t count, int jobs, MakeState&& make_state, Prime&& prime, Body&& body) {
  check_jobs(jobs);
  const std::size_t threads =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), count));
  if (threads == 1) {
    auto state = make_state();
    for (std::size_t k = 0; k < count; ++k) body(state, k);
    return;
  }
  struct Failure {
    std::size_t item = 0;
    std::exception_ptr error;
  };
  std::vector<Failure> failures(threads);
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    const std::size_t begin = count * t / threads, end = count * (t + 1) / threads;
    pool.emplace_back([&, t, begin, end] {
      std::size_t k = begin;
      try {
        auto state = make_state();
        if (begin != 0) prime(state);
        for (; k < end; ++k) body(state, k);
      } catch (...) {
        failures[t] = {k, std::current_exception()};
      }
    });
  }
  for (auto& th : pool) th.join();
  const Failure* first = nullptr;
  for (const auto& f : failures)
    if (f.error && (!first || f.item < first->item)) first = &f;
  if (first) std::rethrow_exception(first->error);
}

}  // namespace hydronet
