// The integral of one smooth piece [a, b] of a split integrand: adaptive
// Gauss–Kronrod (mapped to [−1, 1], gauss_kronrod_unit.hpp), falling back to
// tanh–sinh where bisection does not converge — a section integral with a
// square-root end singularity (a curved discontinuity tangent to the
// section), which tanh–sinh integrates at its double-exponential rate where
// bisection would need ~30 levels.  Slivers (pieces shorter than
// sliver·scale or than 16 ulps of their ends: artefacts of splitting points
// that agree to round-off, such as one crossing of a clip edge computed by
// two formulas) take the midpoint rule: their integral is far below the
// tolerance.  (Without the ulp bound a piece of 3 ulps at x ≈ 0.67 in a cell
// of width 0.02, holding the jump at the edge, passes for a piece and goes
// to tanh–sinh: ~10^4 evaluations for an integral of 1e-17.)
//
// A piece has converged when its error estimate is below rel_tol × its L1
// norm or below abs_tol (absolute, for the whole piece: callers pass the
// accuracy their cell asks for on the piece's share of it), whichever is
// larger; an integrand ≡ 0 up to round-off meets only the latter, at once.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/quadrature/tanh_sinh.hpp>

#include "reference/gauss_kronrod_unit.hpp"

namespace sphconv::reference {

struct PieceRule {
  double rel_tol;       // relative to the piece's L1 norm
  unsigned max_depth;   // Gauss–Kronrod bisections before tanh–sinh
  double sliver;        // relative to `scale`
};

template <class F>
double piece_integral(const F& f, double a, double b, double scale,
                      const PieceRule& rule, double* error,
                      double abs_tol = 0.0) {
  const double ulps = 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
  if (b - a < std::max(rule.sliver * scale, ulps)) {
    *error = 0.0;
    return (b - a) * f(0.5 * (a + b));
  }
  double err = 0.0, L1 = 0.0;
  double v = gauss_kronrod_unit(f, a, b, rule.max_depth, rule.rel_tol, &err,
                                &L1, abs_tol);
  if (err > rule.rel_tol * L1 && err > abs_tol && err > 1e-300) {
    // Boost builds its abscissa tables lazily under a mutex: one shared
    // instance is safe from several threads.
    static boost::math::quadrature::tanh_sinh<double> ts;
    // Mapped to [−1, 1] here, not by Boost: Boost 1.74 maps [a, b] itself and
    // asserts that no abscissa rounds onto a or b, which abscissae within
    // 1e-16 of ±1 do (a Debug build aborts; Release evaluates f at the end).
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    const auto on_unit = [&](double z) { return f(mid + half * z); };
    double err2 = 0.0;
    const double v2 = half * ts.integrate(on_unit, -1.0, 1.0, rule.rel_tol, &err2);
    err2 *= half;
    if (err2 < err) v = v2, err = err2;
  }
  *error = err;
  return v;
}

}  // namespace sphconv::reference
