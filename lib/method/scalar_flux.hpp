// The scalar part f of a physical flux F(u, x, t) = V(x, t) f(u).
//
// Every flux of sphconv has this form: the direction and space dependence sit
// in the velocity V (lib/method/vector_field.hpp), the nonlinearity in f.  Along a
// pair direction n the one-dimensional flux is φ(u) = s f(u) with s = V·n, so
// the E-fluxes of (29)/(30) need from f only its values, f', the divided
// difference [f](u, v) = (f(v) − f(u))/(v − u) in closed form (it is f'(u) at
// v = u, so the incremental coefficients need no division and no limit
// branch: lib/method/numerical_flux.hpp), and the points
// where f' and f'' vanish: extrema of φ over a state interval (Godunov), the
// total variation of φ (Engquist–Osher) and sup |φ'| (Lax–Friedrichs) are then
// exact, for nonconvex f as well.  A flux whose critical points are not a
// short fixed list (sine, cosine: lib/method/trigonometric_flux.hpp) gives
// the three interval quantities below itself (range, max_abs_df, variation).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <boost/container/static_vector.hpp>

#include "lib/method/polynomial_flux.hpp"
#include "lib/method/trigonometric_flux.hpp"

namespace sphconv {

// The points where f' = 0 (extrema of f) or f'' = 0 (extrema of f').
using FluxPoints = boost::container::static_vector<double, 3>;

// f(u) = u: linear advection with velocity V.
struct LinearFlux {
  static constexpr const char* name = "linear";
  double f(double u) const { return u; }
  double df(double) const { return 1.0; }
  double divided_difference(double, double) const { return 1.0; }
  FluxPoints critical_points() const { return {}; }
  FluxPoints inflection_points() const { return {}; }
};

// f(u) = u²/2: Burgers, F = V u²/2.
struct BurgersFlux {
  static constexpr const char* name = "burgers";
  double f(double u) const { return 0.5 * u * u; }
  double df(double u) const { return u; }
  double divided_difference(double u, double v) const { return 0.5 * (u + v); }
  FluxPoints critical_points() const { return {0.0}; }
  FluxPoints inflection_points() const { return {}; }
};

// f(u) = u³: convex for u > 0, concave for u < 0.
struct CubicFlux {
  static constexpr const char* name = "cubic";
  double f(double u) const { return u * u * u; }
  double df(double u) const { return 3.0 * u * u; }
  double divided_difference(double u, double v) const { return u * u + u * v + v * v; }
  FluxPoints critical_points() const { return {0.0}; }
  FluxPoints inflection_points() const { return {0.0}; }
};

// f(u) = u² / (u² + a (1 - u)²): Buckley–Leverett, nonconvex, one inflection
// point in (0, 1).  States are meaningful in [0, 1]; outside, f is still a
// smooth rational function and the points below remain exact.
struct BuckleyLeverettFlux {
  static constexpr const char* name = "buckley-leverett";
  explicit BuckleyLeverettFlux(double a);
  double a;
  double f(double u) const {
    const double v = 1.0 - u;
    return u * u / (u * u + a * v * v);
  }
  double df(double u) const {
    const double v = 1.0 - u;
    const double d = u * u + a * v * v;
    return 2.0 * a * u * v / (d * d);
  }
  // v²D(u) − u²D(v) = a (v − u)(u + v − 2uv), D(u) = u² + a (1 − u)².
  double divided_difference(double u, double v) const {
    const double du = u * u + a * (1.0 - u) * (1.0 - u), dv = v * v + a * (1.0 - v) * (1.0 - v);
    return a * (u + v - 2.0 * u * v) / (du * dv);
  }
  FluxPoints critical_points() const { return {0.0, 1.0}; }
  FluxPoints inflection_points() const { return inflections_; }

 private:
  FluxPoints inflections_;
};

enum class FluxKind { linear, burgers, cubic, buckley_leverett, polynomial, sine, cosine };

FluxKind flux_from_name(const std::string& name);  // throws std::invalid_argument
std::vector<std::string> flux_names();

// min and max of f over [lo, hi]: endpoints and interior critical points.
template <class Flux>
void flux_range(const Flux& flux, double lo, double hi, double& fmin, double& fmax) {
  if constexpr (requires { flux.range(lo, hi, fmin, fmax); }) {
    flux.range(lo, hi, fmin, fmax);
  } else {
    fmin = std::min(flux.f(lo), flux.f(hi));
    fmax = std::max(flux.f(lo), flux.f(hi));
    for (double p : flux.critical_points())
      if (p > lo && p < hi) {
        const double fp = flux.f(p);
        fmin = std::min(fmin, fp);
        fmax = std::max(fmax, fp);
      }
  }
}

// sup |f'| over [lo, hi]: endpoints and interior inflection points.
template <class Flux>
[[gnu::always_inline]] inline double max_abs_df(const Flux& flux, double lo, double hi) {
  if constexpr (requires { flux.max_abs_df(lo, hi); }) {
    return flux.max_abs_df(lo, hi);
  } else {
    double m = std::max(std::abs(flux.df(lo)), std::abs(flux.df(hi)));
    for (double p : flux.inflection_points())
      if (p > lo && p < hi) m = std::max(m, std::abs(flux.df(p)));
    return m;
  }
}

// ∫_lo^hi |f'(w)| dw for lo <= hi: the total variation of f, exact by
// splitting at the critical points where f is monotone between them.
template <class Flux>
double flux_variation(const Flux& flux, double lo, double hi) {
  if constexpr (requires { flux.variation(lo, hi); }) {
    return flux.variation(lo, hi);
  } else {
    double total = 0.0, f_left = flux.f(lo);
    for (double p : flux.critical_points())
      if (p > lo && p < hi) {
        const double fp = flux.f(p);
        total += std::abs(fp - f_left);
        f_left = fp;
      }
    return total + std::abs(flux.f(hi) - f_left);
  }
}

}  // namespace sphconv
