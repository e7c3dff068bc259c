// The order in which the pair loops visit the slabs of a cell list
// (lib/method/neighbours.hpp): a slab's pairs write only its own particles and those
// of the next slab, so the slabs of one pass — every other slab, and on a
// periodic axis with an odd number of slabs the last one alone, since it
// writes slab 0 — can run on different threads.  Within a slab the order is
// fixed, and the passes follow one another, so every sum of the loops is
// taken in the same order whatever the number of threads: the results are
// bitwise identical for 1 and N threads.
#pragma once

#include <omp.h>

#include <algorithm>
#include <ctime>
#include <type_traits>
#include <vector>

namespace sphconv {

using SlabPasses = std::vector<std::vector<long>>;

inline SlabPasses slab_passes(long slabs, bool periodic) {
  if (slabs <= 1) return {{0}};
  SlabPasses passes(2);
  const bool last_alone = periodic && slabs % 2 == 1;
  for (long j = 0; j < slabs; ++j) {
    if (last_alone && j == slabs - 1) continue;
    passes[j % 2].push_back(j);
  }
  if (last_alone) passes.push_back({slabs - 1});
  return passes;
}

// The CPU seconds that the other threads of the calling thread's pair loops
// have spent (their work only, not their wait at the barrier), so that a
// run's CPU time counts all its threads (lib/harness/run.cpp): per calling thread,
// since the points of a sweep run on threads of their own.
inline double& worker_cpu_seconds() {
  thread_local double seconds = 0.0;
  return seconds;
}

inline double this_thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// loop() on every thread of the run (an OpenMP parallel region; loop holds
// an orphaned `omp for`), the workers' CPU time added to sink
// (worker_cpu_seconds() unless the caller counts it elsewhere).
template <class Loop>
void on_the_run_threads(Loop&& loop, double& sink = worker_cpu_seconds()) {
#pragma omp parallel
  {
    const bool worker = omp_get_thread_num() != 0;
    const double t0 = worker ? this_thread_cpu_seconds() : 0.0;
    loop();
    if (worker) {
      const double spent = this_thread_cpu_seconds() - t0;
#pragma omp atomic
      sink += spent;
    }
  }
}

// f(i) for i = 0 .. n − 1 on the threads of the run (OpenMP; dynamic
// schedule, so f must not depend on which thread runs it); the workers' CPU
// time added to sink.
template <class F>
void parallel_for_each(long n, F&& f, double& sink = worker_cpu_seconds()) {
  if (n == 1 || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) f(i);
    return;
  }
  on_the_run_threads(
      [&] {
#pragma omp for schedule(dynamic, 1) nowait
        for (long i = 0; i < n; ++i) f(i);
      },
      sink);
}

// f(i) for i = 0 .. n − 1 in one contiguous block of i per thread (static
// schedule), for loops whose iterations cost alike and whose neighbours
// share data (the lattice's rows: the rows around row i are in cache for row
// i + 1), and the f(i) combined: combine(...combine(identity, f(i0)), ...)
// over each thread's block, then the threads' parts in the order they
// finish.  So `combine` must be exact in any order (associative and
// commutative to the bit, as max and `or` are, not a floating-point sum).
// identity for n = 0.  Every f(i) is called.  An empty T (no result) takes
// no lock.
template <class T, class F, class Combine>
T parallel_blocks_reduce(long n, T identity, F&& f, Combine&& combine) {
  T all = identity;
  if (n == 1 || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) all = combine(all, f(i));
    return all;
  }
  on_the_run_threads([&] {
    T mine = identity;
#pragma omp for schedule(static) nowait
    for (long i = 0; i < n; ++i) mine = combine(mine, f(i));
    if constexpr (!std::is_empty_v<T>) {
#pragma omp critical(sphconv_parallel_blocks_reduce)
      all = combine(all, mine);
    }
  });
  return all;
}

// The same without a result.
template <class F>
void parallel_blocks(long n, F&& f) {
  struct None {};
  parallel_blocks_reduce(
      n, None{},
      [&](long i) {
        f(i);
        return None{};
      },
      [](None, None) { return None{}; });
}

// Each f(i) returning a number ≥ 0 (never NaN): their maximum, 0 for n = 0.
// The maximum is exact in any order, so it is the same for any number of
// threads.
template <class F>
double parallel_blocks_max(long n, F&& f) {
  return parallel_blocks_reduce(n, 0.0, f, [](double a, double b) { return std::max(a, b); });
}

// Each f(i) returning a bool: whether any of them is true.
template <class F>
bool parallel_blocks_any(long n, F&& f) {
  return parallel_blocks_reduce(n, false, f, [](bool a, bool b) { return a || b; });
}

// f(j) for every slab, pass after pass, the slabs of a pass on the threads of
// the run (OpenMP; one thread runs them in the same order).
template <class F>
void for_each_slab(const SlabPasses& passes, F&& f) {
  for (const auto& pass : passes)
    parallel_for_each(static_cast<long>(pass.size()), [&](long i) { f(pass[static_cast<std::size_t>(i)]); });
}

}  // namespace sphconv
