// Bracketing root finding: Boost's TOMS 748 to full double precision.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>

namespace sphconv::reference {

// The root of h in [a, b], given h(a) and h(b) of opposite signs (or one of
// them zero), to within a few ulps.  Throws if the bracket is not one.
template <class H>
double bracketed_root(H&& h, double a, double b, double ha, double hb) {
  if (ha == 0.0) return a;
  if (hb == 0.0) return b;
  if ((ha > 0) == (hb > 0))
    throw std::runtime_error("bracketed_root: no sign change");
  std::uintmax_t iters = 200;
  const auto r = boost::math::tools::toms748_solve(
      h, a, b, ha, hb, boost::math::tools::eps_tolerance<double>(52), iters);
  return 0.5 * (r.first + r.second);
}

template <class H>
double bracketed_root(H&& h, double a, double b) {
  return bracketed_root(h, a, b, h(a), h(b));
}

// The roots of h in the open interval (a, b) found by sampling h at n + 1
// equispaced points and refining every sign change.  Roots closer than
// (b − a)/n to each other, or where h touches zero without changing sign, may
// be missed: callers use it where such roots do not matter (a double root of
// u − c is not a kink of |c − u|).
template <class H>
std::vector<double> sampled_roots(H&& h, double a, double b, int n) {
  std::vector<double> roots;
  double x0 = a, h0 = h(a);
  for (int i = 1; i <= n; ++i) {
    const double x1 = i == n ? b : a + (b - a) * i / n;
    const double h1 = h(x1);
    if (h0 == 0.0) {
      if (x0 > a) roots.push_back(x0);
    } else if (h1 != 0.0 && (h0 > 0) != (h1 > 0)) {
      roots.push_back(bracketed_root(h, x0, x1, h0, h1));
    }
    x0 = x1, h0 = h1;
  }
  return roots;
}

}  // namespace sphconv::reference
