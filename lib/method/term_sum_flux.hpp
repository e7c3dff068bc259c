// φ(u) = Σ_j s_j f_j(u): the one-dimensional flux along a direction n of a
// flux with several terms, F(u, x, t) = Σ_j V_j(x, t) f_j(u), s_j = V_j·n.
//
// Every term of the catalogue but Buckley–Leverett is a polynomial (linear,
// burgers, cubic, polynomial) or sin u / cos u, so along n
//   φ(u) = P(u) + A sin u + B cos u,  P = Σ_{poly j} s_j p_j,  A, B = Σ s_j over
// the sine, cosine terms.
// The E-fluxes of (29)/(30) need the range of φ (Godunov), sup |φ'|
// (Rusanov) and ∫|φ'| (Engquist–Osher) over a state interval; they take them
// from the three methods below (lib/method/scalar_flux.hpp), so the numerical
// fluxes of lib/method/numerical_flux.hpp apply unchanged with s = 1:
//  - A = B = 0: φ = P is a polynomial; the extrema of φ and φ' are among the
//    real roots of P' and P'' (real_polynomial_roots, as PolynomialFlux): exact.
//  - P constant: A sin u + B cos u = C sin(u + δ), C = hypot(A, B),
//    δ = atan2(B, A): the closed forms of SineFlux shifted by δ: exact.
//  - both: a certified global search (certified_* below), exact to a stated
//    tolerance: see there.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "lib/method/polynomial_flux.hpp"
#include "lib/method/trigonometric_flux.hpp"

namespace sphconv {

// The mixed case: the relative tolerance of the certified search.
// The range of φ and ∫|φ'| are exact up to kTermSearchTolerance × (1 + |φ(lo)| +
// |φ(hi)|) per zero of φ' in the interval; sup |φ'| is returned as an upper
// bound at most kTermSearchTolerance × (1 + sup |φ'|) per zero of φ'' above
// the true sup (an upper bound keeps Rusanov an E-flux).
inline constexpr double kTermSearchTolerance = 1e-12;

struct TermSumFlux {
  static constexpr int kMaxDegree = PolynomialFlux::kMaxDegree;
  static constexpr double pi = std::numbers::pi;

  std::array<double, kMaxDegree + 1> p{};  // P = Σ p_i u^i
  int n = 0;                               // degree of P (p[n] != 0 unless n == 0)
  double A = 0.0, B = 0.0;                 // the sin u and cos u coefficients

  // Drops trailing zeros of p (call after filling p, A, B).
  void normalise() {
    n = kMaxDegree;
    while (n > 0 && p[n] == 0.0) --n;
  }
  bool trigonometric() const { return A != 0.0 || B != 0.0; }

  double P(double u) const {
    double r = p[n];
    for (int i = n - 1; i >= 0; --i) r = r * u + p[i];
    return r;
  }
  double dP(double u) const {
    if (n == 0) return 0.0;
    double r = n * p[n];
    for (int i = n - 1; i >= 1; --i) r = r * u + i * p[i];
    return r;
  }
  double f(double u) const { return trigonometric() ? P(u) + A * std::sin(u) + B * std::cos(u) : P(u); }
  double df(double u) const { return trigonometric() ? dP(u) + A * std::cos(u) - B * std::sin(u) : dP(u); }
  // [φ](u, v): the quotient polynomial of P by Horner (PolynomialFlux), plus
  // the sum-to-product forms of TrigonometricFlux; f'(u) at v = u.
  double divided_difference(double u, double v) const {
    double q = 0.0;
    if (n > 0) {
      double b = p[n];
      q = b;
      for (int k = n - 1; k >= 1; --k) {
        b = p[k] + u * b;
        q = q * v + b;
      }
    }
    if (!trigonometric()) return q;
    const double m = 0.5 * (u + v), h = 0.5 * (v - u);
    const double sinc = h == 0.0 ? 1.0 : std::sin(h) / h;
    return q + (A * std::cos(m) - B * std::sin(m)) * sinc;
  }

  void range(double lo, double hi, double& fmin, double& fmax) const;
  double max_abs_df(double lo, double hi) const;
  double variation(double lo, double hi) const;

  // sup |φ''| over [lo, hi], an upper bound: Σ |i (i − 1) p_i| max(|lo|, |hi|)^(i−2)
  // + hypot(A, B) (|A sin u + B cos u| ≤ hypot(A, B)).  The certified search's
  // Lipschitz constant of φ'.
  double d2_bound(double lo, double hi) const;
  // φ'' and the bound Σ |i (i − 1)(i − 2) p_i| max(|lo|, |hi|)^(i−3) + hypot(A, B)
  // ≥ sup |φ'''| (the Lipschitz constant of φ'' for the search of sup |φ'|).
  double d2f(double u) const;
  double d3_bound(double lo, double hi) const;
};

}  // namespace sphconv
