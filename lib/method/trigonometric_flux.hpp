// f(u) = sin u and f(u) = cos u (F = V f(u); with two terms the KPP flux).
//
// Their critical points are infinitely many, π/2 + kπ for sine and kπ for
// cosine, so instead of a list they give the three interval quantities of
// lib/method/scalar_flux.hpp in closed form: the range of f over [lo, hi]
// (±1 where the interval holds a maximum / minimum), sup |f'| (1 where it
// holds a zero of f) and ∫|f'| (2 per whole monotone piece between the
// extrema a + kπ, the ends exact), so the E-fluxes stay exact.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sphconv {

template <bool Cosine>
struct TrigonometricFlux {
  static constexpr const char* name = Cosine ? "cosine" : "sine";
  // f(a + 2kπ) = 1, f(a + π + 2kπ) = −1: a = π/2 (sine), 0 (cosine).
  static constexpr double a = Cosine ? 0.0 : 0.5 * std::numbers::pi;
  static constexpr double pi = std::numbers::pi;

  double f(double u) const { return Cosine ? std::cos(u) : std::sin(u); }
  double df(double u) const { return Cosine ? -std::sin(u) : std::cos(u); }
  // Sum to product: sin v − sin u = 2 cos m sin d, cos v − cos u = −2 sin m sin d,
  // m = (u + v)/2, d = (v − u)/2: [f] = ±(cos m | sin m) · sin d / d, with
  // sin d / d → 1 (no cancellation: sin d is accurate to an ulp for small d).
  double divided_difference(double u, double v) const {
    const double m = 0.5 * (u + v), h = 0.5 * (v - u);
    const double sinc = h == 0.0 ? 1.0 : std::sin(h) / h;
    return Cosine ? -std::sin(m) * sinc : std::cos(m) * sinc;
  }

  // Whether [lo, hi] holds a point p + k·period.
  static bool holds(double lo, double hi, double p, double period) {
    return p + std::ceil((lo - p) / period) * period <= hi;
  }
  void range(double lo, double hi, double& fmin, double& fmax) const {
    const double flo = f(lo), fhi = f(hi);
    fmax = holds(lo, hi, a, 2.0 * pi) ? 1.0 : std::max(flo, fhi);
    fmin = holds(lo, hi, a + pi, 2.0 * pi) ? -1.0 : std::min(flo, fhi);
  }
  // The extrema of f' are the zeros of f, a + π/2 + kπ.
  double max_abs_df(double lo, double hi) const {
    if (holds(lo, hi, a + 0.5 * pi, pi)) return 1.0;
    return std::max(std::abs(df(lo)), std::abs(df(hi)));
  }
  // ∫_lo^hi |f'|: f is monotone between its extrema a + kπ, where f = (−1)^k.
  double variation(double lo, double hi) const {
    const double k1 = std::ceil((lo - a) / pi), k2 = std::floor((hi - a) / pi);
    if (k1 > k2) return std::abs(f(hi) - f(lo));
    const auto at = [](double k) { return std::fmod(k, 2.0) == 0.0 ? 1.0 : -1.0; };
    return std::abs(at(k1) - f(lo)) + 2.0 * (k2 - k1) + std::abs(f(hi) - at(k2));
  }
};

using SineFlux = TrigonometricFlux<false>;
using CosineFlux = TrigonometricFlux<true>;

}  // namespace sphconv
