// Adaptive Gauss–Kronrod over [a, b] by Boost, mapped to [−1, 1] first.
//
// Why the mapping: Boost 1.74's recursive_adaptive_integrate compares the
// unscaled error estimate on [−1, 1] (floored at 2ε|K|) with a tolerance
// scaled by (b − a)/2, so on an interval shorter than ~1e-2 a relative
// tolerance of 1e-13 can never be met and every call bisects to max_depth.
// Integrating g(s) = f(m + r s) over [−1, 1] makes the top-level comparison
// the intended relative one; the returned error is then rescaled by r.
#pragma once

#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace sphconv::reference {

template <class F>
double gauss_kronrod_unit(const F& f, double a, double b, unsigned depth,
                          double tol, double* error = nullptr,
                          double* L1 = nullptr) {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double err = 0.0, l1 = 0.0;
  const double v = boost::math::quadrature::gauss_kronrod<double, 21>::integrate(
      [&](double s) { return f(m + r * s); }, -1.0, 1.0, depth, tol, &err, &l1);
  if (error) *error = err * r;
  if (L1) *L1 = l1 * r;
  return v * r;
}

}  // namespace sphconv::reference
