// The CFL bound's maximum of (46)/(54), the blow-up check's test and the
// data's range after a step, written so that they vectorise (the first two
// can be taken in pieces, a thread's rows or a block of particles, for the
// same results).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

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

// The values std::minmax_element gives (the first least and the last
// greatest element: which zero, −0 or +0, where the extreme is zero) for
// finite u, n > 0: eight partial extremes, so that the loop vectorises, then
// the sign of a zero extreme taken from the element minmax_element would
// have picked.  The step's tracking of the maximum principle reads the data's
// range this way after every step.
[[gnu::always_inline]] inline std::pair<double, double> value_range(const double* u, std::size_t n) {
  constexpr std::size_t lanes = 8;
  double lo[lanes], hi[lanes];
  for (std::size_t i = 0; i < lanes; ++i) lo[i] = hi[i] = u[0];
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes)
#pragma GCC unroll 8
    for (std::size_t i = 0; i < lanes; ++i) {
      const double x = u[k + i];
      lo[i] = x < lo[i] ? x : lo[i];
      hi[i] = hi[i] < x ? x : hi[i];
    }
  double mn = lo[0], mx = hi[0];
  for (; k < n; ++k) mn = u[k] < mn ? u[k] : mn, mx = mx < u[k] ? u[k] : mx;
  for (std::size_t i = 0; i < lanes; ++i) mn = lo[i] < mn ? lo[i] : mn, mx = mx < hi[i] ? hi[i] : mx;
  if (mn == 0.0)
    for (std::size_t j = 0; j < n; ++j)
      if (u[j] == 0.0) {
        mn = u[j];
        break;
      }
  if (mx == 0.0)
    for (std::size_t j = n; j-- > 0;)
      if (u[j] == 0.0) {
        mx = u[j];
        break;
      }
  return {mn, mx};
}

}  // namespace sphconv
