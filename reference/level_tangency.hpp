// Level crossings that sampling misses, and the kinks of an outer integrand
// where a level curve u = c is tangent to the inner integration lines.
//
// ∫|c − u|^p over a 2D cell, iterated as ∫ do ∫ di, has kinks in the inner
// integrand at the roots of u = c (found by sampled_roots) and kinks in the
// outer integrand F(o) = ∫ |c − u(o, i)|^p di where the number of inner roots
// changes.  Roots enter or leave through the cell's sides (the roots of u = c
// on the corner lines/rays, found by sampling too) or are born in pairs where
// the level curve is tangent to a line o = const: there an interior extremum
// of i ↦ u(o, i) − c changes sign and F behaves like |o − o*|^(p + 1/2) on
// one side — a square-root-type singularity that bisection cannot integrate
// to 1e-13 unless the outer integral is split at o* (then tanh–sinh takes the
// end singularity: piece_integral.hpp).  Near o* the two roots are closer
// than any sampling step, so sampled_roots misses them as well.
//
// interior_extrema: the local extrema of h on [a, b] (refined by Brent from a
// sampling with n steps).  extremum_roots: sampled_roots plus the root pairs
// around an extremum whose sign differs from the samples around it.
// level_tangencies: the o in (a, b) where an interior extremum of
// i ↦ h(o, i) crosses zero, found by following the extrema over a sampling of
// o and refining sign changes with bracketed_root.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "reference/roots.hpp"

namespace sphconv::reference {

// The level searches of the cell quadratures (box, polar and clipped cells)
// share these: samples per piece, and the round-off of u − c relative to |c|
// (sign changes of u − c between samples both within it are noise, not level
// crossings; roots.hpp).
inline constexpr int kLevelSamples = 16;
inline constexpr double kLevelNoise = 8 * std::numeric_limits<double>::epsilon();

struct Extremum {
  double x, value;
  bool is_min;
  double lo, hi;  // a bracket of x (neighbouring samples)
  double h_lo, h_sample, h_hi;  // h there, and at the discrete extremum
};

namespace detail {

// The extremum of h on [lo, hi] (a minimum if is_min), by Brent's method.
// Its position is accurate to ~√ε only, its value to round-off.
template <class H>
std::pair<double, double> local_extremum(const H& h, double lo, double hi, bool is_min) {
  std::uintmax_t iters = 200;
  const auto r = boost::math::tools::brent_find_minima(
      [&](double x) { return is_min ? h(x) : -h(x); }, lo, hi,
      std::numeric_limits<double>::digits, iters);
  return {r.first, is_min ? r.second : -r.second};
}

}  // namespace detail

// Discrete extrema whose sample and neighbours are all within noise of zero
// are round-off of u − c (as in sampled_roots) and are not refined.
template <class H>
std::vector<Extremum> interior_extrema(const H& h, double a, double b, int n,
                                       double noise = 0.0) {
  std::vector<Extremum> out;
  if (!(b > a)) return out;
  std::vector<double> xs(n + 1), hs(n + 1);
  for (int i = 0; i <= n; ++i) {
    xs[i] = i == n ? b : a + (b - a) * i / n;
    hs[i] = h(xs[i]);
  }
  // Discrete extrema, the ends included (an extremum between the first two
  // samples shows as one at the end); Brent then decides where it lies.
  for (int i = 0; i <= n; ++i) {
    const double l = i > 0 ? hs[i - 1] : hs[i], r = i < n ? hs[i + 1] : hs[i];
    const bool mn = hs[i] <= l && hs[i] <= r && (hs[i] < l || hs[i] < r);
    const bool mx = hs[i] >= l && hs[i] >= r && (hs[i] > l || hs[i] > r);
    if (!mn && !mx) continue;
    if (std::abs(l) <= noise && std::abs(hs[i]) <= noise && std::abs(r) <= noise) continue;
    const double lo = xs[std::max(i - 1, 0)], hi = xs[std::min(i + 1, n)];
    const auto [x, v] = detail::local_extremum(h, lo, hi, mn);
    // At (or next to) an end of [a, b] it is no interior extremum.
    const double edge = 1e-9 * (b - a);
    if (!(x > a + edge && x < b - edge)) continue;
    out.push_back({x, v, mn, lo, hi, hs[std::max(i - 1, 0)], hs[i], hs[std::min(i + 1, n)]});
  }
  return out;
}

// sampled_roots(h, a, b, n, noise), plus the two roots around every interior
// extremum whose value has the other sign than the three samples around it
// (a pair of roots closer than the sampling step: a level curve nearly
// tangent to the line).
template <class H>
std::vector<double> extremum_roots(const H& h, double a, double b, int n, double noise = 0.0) {
  auto roots = sampled_roots(h, a, b, n, noise);
  for (const auto& e : interior_extrema(h, a, b, n, noise)) {
    if (std::abs(e.value) <= noise || e.value == 0.0) continue;
    // Sign changes between samples are sampled_roots': only an extremum
    // whose three samples all have the other sign brings new roots.
    const bool pos = e.value > 0;
    auto other = [&](double v) { return v != 0.0 && (v > 0) != pos; };
    if (!(other(e.h_lo) && other(e.h_sample) && other(e.h_hi))) continue;
    const double hl = e.h_lo, hr = e.h_hi;
    roots.push_back(bracketed_root(h, e.lo, e.x, hl, e.value));
    roots.push_back(bracketed_root(h, e.x, e.hi, e.value, hr));
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

// h(o, i) = u − c on the line o = const; inner_pieces(o) the sorted splits of
// the inner line at o (its ends included: extrema are sought on each piece).
template <class H2, class Pieces>
std::vector<double> level_tangencies(const H2& h, const Pieces& inner_pieces, double a,
                                     double b, int n_outer, int n_inner, double noise) {
  std::vector<double> out;
  if (!(b > a)) return out;
  auto extrema_at = [&](double o) {
    std::vector<Extremum> all;
    const std::vector<double> s = inner_pieces(o);
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      auto e = interior_extrema([&](double i) { return h(o, i); }, s[k], s[k + 1], n_inner,
                                noise);
      all.insert(all.end(), e.begin(), e.end());
    }
    return all;
  };
  std::vector<double> os(n_outer + 1);
  for (int j = 0; j <= n_outer; ++j) os[j] = j == n_outer ? b : a + (b - a) * j / n_outer;
  std::vector<Extremum> prev = extrema_at(os[0]);
  for (int j = 0; j < n_outer; ++j) {
    std::vector<Extremum> next = extrema_at(os[j + 1]);
    for (const auto& e : prev) {
      // Its continuation at os[j + 1]: the nearest extremum of the same kind.
      const Extremum* f = nullptr;
      for (const auto& g : next)
        if (g.is_min == e.is_min && (!f || std::abs(g.x - e.x) < std::abs(f->x - e.x))) f = &g;
      if (!f) continue;
      if (std::abs(e.value) <= noise || std::abs(f->value) <= noise) continue;
      if ((e.value > 0) == (f->value > 0)) continue;
      // Follow the extremum between the two: Brent on a bracket covering
      // both positions (the extremum moves continuously in o).
      const double lo = std::min(e.lo, f->lo), hi = std::max(e.hi, f->hi);
      auto phi = [&](double o) {
        return detail::local_extremum([&](double i) { return h(o, i); }, lo, hi, e.is_min)
            .second;
      };
      const double pa = phi(os[j]), pb = phi(os[j + 1]);
      if (pa != 0.0 && pb != 0.0 && (pa > 0) == (pb > 0)) continue;
      out.push_back(bracketed_root(phi, os[j], os[j + 1], pa, pb));
    }
    prev = std::move(next);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace sphconv::reference
