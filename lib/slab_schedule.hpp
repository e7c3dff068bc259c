// The order in which the pair loops visit the slabs of a cell list
// (lib/neighbours.hpp): a slab's pairs write only its own particles and those
// of the next slab, so the slabs of one pass — every other slab, and on a
// periodic axis with an odd number of slabs the last one alone, since it
// writes slab 0 — can run on different threads.  Within a slab the order is
// fixed, and the passes follow one another, so every sum of the loops is
// taken in the same order whatever the number of threads: the results are
// bitwise identical for 1 and N threads.
#pragma once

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

// f(j) for every slab, pass after pass, the slabs of a pass on the threads of
// the run (OpenMP; one thread runs them in the same order).
template <class F>
void for_each_slab(const SlabPasses& passes, F&& f) {
  for (const auto& pass : passes) {
    const long n = static_cast<long>(pass.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) f(pass[static_cast<std::size_t>(i)]);
  }
}

}  // namespace sphconv
