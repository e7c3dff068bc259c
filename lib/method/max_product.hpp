// The CFL bound's maximum of (46)/(54) and the blow-up check's test, written
// so that they vectorise and can be taken in pieces (a thread's rows, a
// block of particles) for the same results.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace sphconv {

// max(0, a[k] b[k] over k), what the loop m = std::max(m, a[k] * b[k])
// gives: the maximum of numbers is exact in any order, a NaN product is
// passed over by every partial maximum as by std::max, and -0 never
// displaces the +0 they start from.  So the maximum of the pieces' results
// is the whole range's, however it is cut.  Eight partial maxima, so that
// the loop is not one chain of dependent comparisons.
[[gnu::always_inline]] inline double max_product(const double* a, const double* b, std::size_t n) {
  constexpr std::size_t lanes = 8;
  double part[lanes] = {};
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes)
#pragma GCC unroll 8
    for (std::size_t i = 0; i < lanes; ++i) {
      const double x = a[k + i] * b[k + i];
      part[i] = part[i] < x ? x : part[i];  // std::max(part[i], x)
    }
  double m = 0.0;
  for (; k < n; ++k) m = std::max(m, a[k] * b[k]);
  for (double p : part) m = std::max(m, p);
  return m;
}

// Whether some u[k] is not finite or above limit in magnitude (the blow-up
// check's condition), without a branch per particle: |u| ≤ min(limit,
// DBL_MAX) fails for every such u (and for NaN); the caller then finds the
// first one with the exact condition.
[[gnu::always_inline]] inline bool any_beyond(const double* u, std::size_t n, double limit) {
  const double bound = std::min(limit, std::numeric_limits<double>::max());
  bool out = false;
  for (std::size_t k = 0; k < n; ++k) out |= !(std::abs(u[k]) <= bound);
  return out;
}

}  // namespace sphconv
