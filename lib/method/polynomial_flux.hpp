// f(u) = Σ_{i ≤ n} c_i u^i, n ≤ 8: a polynomial scalar flux (F = V f(u)).
//
// The E-fluxes of (29)/(30) need the extrema of f (Godunov, Engquist–Osher)
// and of f' (Rusanov, global Lax–Friedrichs) over a state interval.  For a
// polynomial they are among the real roots of f' and f'' (degree ≤ 7 and
// ≤ 6), found once when the flux is made (lib/method/polynomial_flux.cpp),
// so the generic routines of lib/method/scalar_flux.hpp stay exact.  The
// divided difference [f](u, v) is the quotient polynomial (f(x) − f(u))/(x − u)
// evaluated at v: no division, and f'(u) at v = u.
#pragma once

#include <array>
#include <vector>

#include <boost/container/static_vector.hpp>

namespace sphconv {

struct PolynomialFlux {
  static constexpr const char* name = "polynomial";
  static constexpr int kMaxDegree = 8;
  // At most 7 roots of f', 6 of f''.
  using Points = boost::container::static_vector<double, kMaxDegree - 1>;

  // coefficients = [c0, c1, ...], 1 to 9 finite numbers; trailing zeros are
  // dropped.  Throws std::invalid_argument otherwise.
  explicit PolynomialFlux(const std::vector<double>& coefficients);

  double f(double u) const {
    double r = c[n];
    for (int i = n - 1; i >= 0; --i) r = r * u + c[i];
    return r;
  }
  double df(double u) const {
    if (n == 0) return 0.0;
    double r = d[n - 1];
    for (int i = n - 2; i >= 0; --i) r = r * u + d[i];
    return r;
  }
  // Horner at u gives the quotient's coefficients b_{k−1} = c_k + u b_k
  // (b_{n−1} = c_n); the same pass evaluates the quotient at v by Horner.
  double divided_difference(double u, double v) const {
    if (n == 0) return 0.0;
    double b = c[n], q = b;
    for (int k = n - 1; k >= 1; --k) {
      b = c[k] + u * b;
      q = q * v + b;
    }
    return q;
  }
  const Points& critical_points() const { return critical_; }
  const Points& inflection_points() const { return inflections_; }
  int degree() const { return n; }
  const std::array<double, kMaxDegree + 1>& coefficients() const { return c; }

 private:
  int n = 0;                               // degree (c[n] != 0 unless n == 0)
  std::array<double, kMaxDegree + 1> c{};  // f
  std::array<double, kMaxDegree> d{};      // f' = Σ d_i u^i, d_i = (i + 1) c_{i+1}
  Points critical_, inflections_;
};

// The real roots of p = Σ a_i u^i (a.size() ≤ 8 after trailing zeros are
// dropped), sorted: GSL's companion-matrix QR (gsl_poly_complex_solve), the
// roots kept whose imaginary part is within 1e-6 (1 + |z|) of the axis, each
// polished by Newton steps while they decrease |p|.  A kept near-real pair is
// harmless (a candidate point at which f is only evaluated); a missed one
// could only be a double root (no sign change: no extremum) or two simple
// roots so close that the extremum between them differs by round-off.
PolynomialFlux::Points real_polynomial_roots(std::vector<double> a);

}  // namespace sphconv
