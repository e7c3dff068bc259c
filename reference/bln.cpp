#include "reference/bln.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/tools/minima.hpp>

namespace sphconv::reference {

RiemannSolution boundary_riemann(const ScalarFlux& f, double b,
                                 double u_interior, Side side) {
  return side == Side::left ? solve_riemann(f, b, u_interior)
                            : solve_riemann(f, u_interior, b);
}

double bln_trace(const ScalarFlux& f, double b, double u, Side side) {
  const auto r = boundary_riemann(f, b, u, side);
  // value(ξ) returns the right state on a wave of speed ξ: W(0+) directly;
  // W(0−) as the limit from below, the largest double below 0 resolving any
  // wave of speed exactly 0 to its left state.
  return side == Side::left ? r.value(0.0) : r.value(-1e-300);
}

namespace {

// min of s·f over [a, c] (s = ±1), from the ends and refined local minima.
double min_over(const ScalarFlux& f, double s, double a, double c) {
  auto g = [&](double u) { return s * f.f(u); };
  double m = std::min(g(a), g(c));
  constexpr int n = 512;
  double h0 = g(a), h1 = g(a + (c - a) / n);
  for (int i = 1; i < n; ++i) {
    const double u2 = a + (c - a) * (i + 1) / n, h2 = g(u2);
    if (h1 <= h0 && h1 <= h2) {
      const auto r = boost::math::tools::brent_find_minima(
          g, a + (c - a) * (i - 1) / n, u2, 52);
      m = std::min({m, r.second, h1});
    }
    h0 = h1, h1 = h2;
  }
  return m;
}

}  // namespace

bool bln_admissible(const ScalarFlux& f, double b, double gamma, Side side,
                    double tol) {
  if (gamma == b) return true;
  const double lo = std::min(b, gamma), hi = std::max(b, gamma);
  // left, γ > b: f(γ) is the min; left, γ < b: the max; right: swapped.
  const bool want_min = (side == Side::left) == (gamma > b);
  const double s = want_min ? 1.0 : -1.0;
  return s * f.f(gamma) <= min_over(f, s, lo, hi) + tol;
}

}  // namespace sphconv::reference
