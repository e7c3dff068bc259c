#include "lib/method/term_sum_flux.hpp"

#include <vector>

namespace sphconv {

namespace {

// The real roots of P' (extrema = true) or P'' in (lo, hi), sorted.
PolynomialFlux::Points polynomial_points(const TermSumFlux& phi, bool extrema, double lo, double hi) {
  std::vector<double> a;
  for (int i = extrema ? 1 : 2; i <= phi.n; ++i)
    a.push_back(extrema ? i * phi.p[i] : static_cast<double>(i) * (i - 1) * phi.p[i]);
  PolynomialFlux::Points out;
  for (double r : real_polynomial_roots(a))
    if (r > lo && r < hi) out.push_back(r);
  return out;
}

// A sin u + B cos u = C sin(u + δ).
struct Phase {
  double C, delta;
};
Phase phase(const TermSumFlux& phi) { return {std::hypot(phi.A, phi.B), std::atan2(phi.B, phi.A)}; }

// The certified search of the mixed case, for a function g with derivative
// dg and a bound M(a, b) ≥ sup |dg'| on [a, b] (g = φ: dg = φ', M = d2_bound;
// g = φ': dg = φ'', M = d3_bound).  [lo, hi] is cut into pieces, visited
// left to right, on each of which either g is monotone — certified:
// |dg(m)| > M w/2 at the midpoint m of a piece of width w, so dg has no zero
// on it — or the oscillation of g is at most tol: (|dg(m)| + M w/2) w ≤ tol
// bounds sup |dg| × w.  The extrema of g are then at piece ends up to tol
// per undecided piece (they lie at the zeros of dg, each needing ~log₂((hi −
// lo)/√(tol/M)) bisections).  visit(a, b, monotone).
template <class G, class DG, class Bound, class Visit>
void certified_pieces(G&& g, DG&& dg, Bound&& bound, double lo, double hi, double tol, Visit&& visit) {
  (void)g;
  struct Piece {
    double a, b;
    int depth;
  };
  std::vector<Piece> stack{{lo, hi, 0}};
  while (!stack.empty()) {
    const Piece q = stack.back();
    stack.pop_back();
    const double w = q.b - q.a, m = 0.5 * (q.a + q.b);
    const double slope = std::abs(dg(m)), spread = 0.5 * bound(q.a, q.b) * w;
    if (slope > spread) {
      visit(q.a, q.b, true);
    } else if ((slope + spread) * w <= tol || m <= q.a || m >= q.b || q.depth >= 200) {
      visit(q.a, q.b, false);
    } else {
      stack.push_back({m, q.b, q.depth + 1});  // the right half after the left one
      stack.push_back({q.a, m, q.depth + 1});
    }
  }
}

double search_tolerance(const TermSumFlux& phi, double lo, double hi) {
  return kTermSearchTolerance * (1.0 + std::abs(phi.f(lo)) + std::abs(phi.f(hi)));
}

}  // namespace

double TermSumFlux::d2f(double u) const {
  double r = 0.0;
  for (int i = n; i >= 2; --i) r = r * u + static_cast<double>(i) * (i - 1) * p[i];
  return r - A * std::sin(u) - B * std::cos(u);
}

double TermSumFlux::d3_bound(double lo, double hi) const {
  const double M = std::max(std::abs(lo), std::abs(hi));
  double r = 0.0;
  for (int i = n; i >= 3; --i) r = r * M + std::abs(static_cast<double>(i) * (i - 1) * (i - 2) * p[i]);
  return r + std::hypot(A, B);
}

double TermSumFlux::d2_bound(double lo, double hi) const {
  const double M = std::max(std::abs(lo), std::abs(hi));
  double r = 0.0;
  for (int i = n; i >= 2; --i) r = r * M + std::abs(static_cast<double>(i) * (i - 1) * p[i]);
  return r + std::hypot(A, B);
}

void TermSumFlux::range(double lo, double hi, double& fmin, double& fmax) const {
  const double flo = f(lo), fhi = f(hi);
  fmin = std::min(flo, fhi), fmax = std::max(flo, fhi);
  if (!trigonometric()) {
    for (double r : polynomial_points(*this, true, lo, hi)) {
      const double fr = f(r);
      fmin = std::min(fmin, fr), fmax = std::max(fmax, fr);
    }
  } else if (n == 0) {
    // C sin(w) + p0, w = u + δ: its maximum at w = π/2 + 2kπ, minimum at w = 3π/2 + 2kπ.
    const Phase ph = phase(*this);
    if (SineFlux::holds(lo + ph.delta, hi + ph.delta, 0.5 * pi, 2.0 * pi)) fmax = p[0] + ph.C;
    if (SineFlux::holds(lo + ph.delta, hi + ph.delta, 1.5 * pi, 2.0 * pi)) fmin = p[0] - ph.C;
  } else {
    certified_pieces([&](double u) { return f(u); }, [&](double u) { return df(u); },
                     [&](double a, double b) { return d2_bound(a, b); }, lo, hi, search_tolerance(*this, lo, hi),
                     [&](double, double b, bool) {
                       const double fb = f(b);
                       fmin = std::min(fmin, fb), fmax = std::max(fmax, fb);
                     });
  }
}

double TermSumFlux::max_abs_df(double lo, double hi) const {
  double best = std::max(std::abs(df(lo)), std::abs(df(hi)));
  if (!trigonometric()) {
    for (double r : polynomial_points(*this, false, lo, hi)) best = std::max(best, std::abs(df(r)));
    return best;
  }
  if (n == 0) {
    // |φ'| = C |cos(u + δ)| is C where sin(u + δ) = 0, at u + δ = kπ.
    const Phase ph = phase(*this);
    return SineFlux::holds(lo + ph.delta, hi + ph.delta, 0.0, pi) ? ph.C : best;
  }
  // The same search on g = φ' (its extrema are the zeros of φ''), with
  // M₃ = d3_bound: |φ'| is largest at the ends of a piece where φ' is
  // monotone; on an undecided piece Taylor at its midpoint bounds it by
  // |φ'(m)| + |φ''(m)| w/2 + M₃ w²/8, within tol of the sup there.  The
  // result is an upper bound of sup |φ'| by at most tol (an upper bound
  // keeps Rusanov an E-flux).
  const double tol = kTermSearchTolerance * (1.0 + best);
  certified_pieces([&](double u) { return df(u); }, [&](double u) { return d2f(u); },
                   [&](double a, double b) { return d3_bound(a, b); }, lo, hi, tol,
                   [&](double a, double b, bool monotone) {
                     if (monotone) {
                       best = std::max(best, std::abs(df(b)));
                     } else {
                       const double w = b - a, m = 0.5 * (a + b);
                       best = std::max(best, std::abs(df(m)) + 0.5 * std::abs(d2f(m)) * w +
                                                 0.125 * d3_bound(a, b) * w * w);
                     }
                   });
  return best;
}

double TermSumFlux::variation(double lo, double hi) const {
  if (!trigonometric()) {
    double total = 0.0, f_left = f(lo);
    for (double r : polynomial_points(*this, true, lo, hi)) {
      const double fr = f(r);
      total += std::abs(fr - f_left);
      f_left = fr;
    }
    return total + std::abs(f(hi) - f_left);
  }
  if (n == 0) {
    // C sin(w) + p0 is monotone between its extrema w = π/2 + kπ, where it is p0 + (−1)^k C.
    const Phase ph = phase(*this);
    const double a = 0.5 * pi;
    const double k1 = std::ceil((lo + ph.delta - a) / pi), k2 = std::floor((hi + ph.delta - a) / pi);
    if (k1 > k2) return std::abs(f(hi) - f(lo));
    const auto at = [&](double k) { return p[0] + (std::fmod(k, 2.0) == 0.0 ? ph.C : -ph.C); };
    return std::abs(at(k1) - f(lo)) + 2.0 * ph.C * (k2 - k1) + std::abs(f(hi) - at(k2));
  }
  double total = 0.0, f_left = f(lo);
  certified_pieces([&](double u) { return f(u); }, [&](double u) { return df(u); },
                   [&](double a, double b) { return d2_bound(a, b); }, lo, hi, search_tolerance(*this, lo, hi),
                   [&](double, double b, bool) {
                     const double fb = f(b);
                     total += std::abs(fb - f_left);
                     f_left = fb;
                   });
  return total;
}

}  // namespace sphconv
