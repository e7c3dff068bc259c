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
//
// TOMS 748 finds a smooth root in a few steps, but a sign change at a jump
// (the common case here: u − c across a discontinuity) gives it nothing to
// interpolate, and with values of very different size (c near one state)
// it creeps along at ~3 evaluations per halving.  After kToms steps the
// bracket is finished by bisection down to adjacent doubles instead.
template <class H>
double bracketed_root(H&& h, double a, double b, double ha, double hb) {
  if (ha == 0.0) return a;
  if (hb == 0.0) return b;
  if ((ha > 0) == (hb > 0))
    throw std::runtime_error("bracketed_root: no sign change");
  constexpr std::uintmax_t kToms = 12;
  std::uintmax_t iters = kToms;
  boost::math::tools::eps_tolerance<double> tol(52);
  const auto r = boost::math::tools::toms748_solve(h, a, b, ha, hb, tol, iters);
  double lo = r.first, hi = r.second;
  if (iters < kToms || tol(lo, hi)) return 0.5 * (lo + hi);
  double hlo = h(lo);
  if (hlo == 0.0) return lo;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi) || tol(lo, hi)) break;
    const double hm = h(mid);
    if (hm == 0.0) return mid;
    if ((hm > 0) == (hlo > 0))
      lo = mid, hlo = hm;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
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
//
// Where h vanishes on a run of samples (u ≡ c on a constant piece, the normal
// case of an error norm) only the ends of the run are reported, not every
// sample inside it: those would be no kinks, only useless splits that the
// nested quadrature multiplies (16 per piece and corner line and axis).
// Samples with |h| <= noise count as zero for that purpose, and a sign change
// between two such samples is not refined: it is round-off of u − c, whose
// kink changes ∫|c − u|^p by at most noise^p per unit length.  noise = 0
// (the default) keeps every sign change.
template <class H>
std::vector<double> sampled_roots(H&& h, double a, double b, int n,
                                  double noise = 0.0) {
  std::vector<double> roots;
  std::vector<double> xs(n + 1), hs(n + 1);
  for (int i = 0; i <= n; ++i) {
    xs[i] = i == n ? b : a + (b - a) * i / n;
    hs[i] = h(xs[i]);
  }
  auto quiet = [&](int i) { return std::abs(hs[i]) <= noise; };
  for (int i = 0; i < n; ++i) {
    // An exact zero at an interior sample is a root unless both neighbours
    // are zero (or noise) as well: then it lies inside a run where u = c.
    if (i > 0 && hs[i] == 0.0 && !(quiet(i - 1) && quiet(i + 1)))
      roots.push_back(xs[i]);
    const double h0 = hs[i], h1 = hs[i + 1];
    if (h0 != 0.0 && h1 != 0.0 && (h0 > 0) != (h1 > 0) &&
        !(quiet(i) && quiet(i + 1)))
      roots.push_back(bracketed_root(h, xs[i], xs[i + 1], h0, h1));
  }
  return roots;
}

}  // namespace sphconv::reference
