// Adaptive Gauss–Kronrod over [a, b], mapped to [−1, 1] first.
//
// Why the mapping: Boost 1.74's recursive_adaptive_integrate compares the
// unscaled error estimate on [−1, 1] (floored at 2ε|K|) with a tolerance
// scaled by (b − a)/2, so on an interval shorter than ~1e-2 a relative
// tolerance of 1e-13 can never be met and every call bisects to max_depth.
// Integrating g(s) = f(m + r s) over [−1, 1] makes the top-level comparison
// the intended relative one; the returned error is then rescaled by r.
//
// The bisection is Boost's recursive_adaptive_integrate step for step (its
// non-adaptive rule on each subinterval, the same splitting and error
// bookkeeping, hence the same results), plus an absolute tolerance abs_tol on
// [a, b], halved with every bisection: an integrand that is ≡ 0 up to
// round-off (|c − u| where u = c on a constant piece) has an error estimate
// of its own size, which no relative tolerance is met by, and without it
// would bisect to `depth` on every call.  abs_tol = 0 is Boost's behaviour.
#pragma once

#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace sphconv::reference {

namespace detail {

template <unsigned Points, class G>
double gk_bisect(const G& g, double lo, double hi, unsigned levels,
                 double tol, double inherited, double floor, double* error,
                 double* L1) {
  using GK = boost::math::quadrature::gauss_kronrod<double, Points>;
  double err = 0.0, l1 = 0.0;
  double estimate = GK::integrate(g, lo, hi, 0, tol, &err, &l1);
  const double rel = std::abs(estimate * tol);
  if (inherited == 0) inherited = rel;
  if (levels && rel < err && inherited < err && floor < err) {
    const double mid = (lo + hi) / 2;
    double err2 = 0.0, l12 = 0.0;
    estimate = gk_bisect<Points>(g, lo, mid, levels - 1, tol, inherited / 2,
                                 floor / 2, &err, &l1);
    estimate += gk_bisect<Points>(g, mid, hi, levels - 1, tol, inherited / 2,
                                  floor / 2, &err2, &l12);
    err += err2;
    l1 += l12;
  }
  *error = err;
  *L1 = l1;
  return estimate;
}

}  // namespace detail

// Points: the Kronrod rule's (21 by default; 15 where a smooth integrand is
// asked on many short pieces).
template <unsigned Points = 21, class F>
double gauss_kronrod_unit(const F& f, double a, double b, unsigned depth,
                          double tol, double* error = nullptr,
                          double* L1 = nullptr, double abs_tol = 0.0) {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  if (r == 0) {
    if (error) *error = 0.0;
    if (L1) *L1 = 0.0;
    return 0.0;
  }
  double err = 0.0, l1 = 0.0;
  const auto g = [&](double s) { return f(m + r * s); };
  const double v =
      detail::gk_bisect<Points>(g, -1.0, 1.0, depth, tol, 0.0, abs_tol / std::abs(r), &err, &l1);
  if (error) *error = err * r;
  if (L1) *L1 = l1 * r;
  return v * r;
}

}  // namespace sphconv::reference
