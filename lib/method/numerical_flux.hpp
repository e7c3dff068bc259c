// E-fluxes g(n, u, v) for the one-dimensional Riemann problems (29) and (31).
//
// Along a direction n the physical flux is φ(u) = F(u, x, t)·n = s f(u), s = V·n,
// so each numerical flux is a pure function of (s, u, v) — a Riemann solver in
// the sense of Clawpack, stateless but for the global viscosity of
// Lax–Friedrichs.  Every one is consistent, g(s, u, u) = s f(u), conservative,
// g(s, u, v) = −g(−s, v, u), and an E-flux, Q ≥ Q_Godunov (tests/lib).
//
// (30): Q(u, v) = (φ(u) − 2g + φ(v)) / (v − u),  C(u, v) = (φ(u) − g) / (v − u).
// At v = u the quotients are replaced by their limits (below), and for
// |v − u| tiny by the limit at the midpoint, to avoid cancellation.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "lib/method/scalar_flux.hpp"

namespace sphconv {

enum class NumericalFluxKind { godunov, rusanov, lax_friedrichs, engquist_osher };

NumericalFluxKind numerical_flux_from_name(const std::string& name);  // throws std::invalid_argument
std::string numerical_flux_name(NumericalFluxKind kind);
std::vector<std::string> numerical_flux_names();

// |v − u| below this (relative to 1 + |u| + |v|) uses the limits of (30).
inline constexpr double kIncrementLimitThreshold = 1e-9;

// Godunov: the exact flux of the Riemann problem at ξ = 0, for any f (Osher):
// min of φ over [u, v] if u ≤ v, max over [v, u] otherwise.
template <class Flux>
struct Godunov {
  static constexpr const char* name = "godunov";
  Flux flux;
  [[gnu::always_inline]] double operator()(double s, double u, double v) const {
    if constexpr (std::is_same_v<Flux, BurgersFlux>) {
      // Convex with its minimum at 0: g(s, u, v) = s max(f(max(a, 0)), f(min(b, 0)))
      // with (a, b) = (u, v) for s ≥ 0 and (v, u) for s < 0 — the same value
      // as the min/max below (the same f of the same argument), without branches.
      const double a = s >= 0.0 ? u : v, b = s >= 0.0 ? v : u;
      return s * std::max(flux.f(std::max(a, 0.0)), flux.f(std::min(b, 0.0)));
    }
    double fmin, fmax;
    if (u <= v) {
      flux_range(flux, u, v, fmin, fmax);
      return s >= 0.0 ? s * fmin : s * fmax;
    }
    flux_range(flux, v, u, fmin, fmax);
    return s >= 0.0 ? s * fmax : s * fmin;
  }
  // Limits at v = u of C and Q: C → max(0, −φ'(u)), Q → |φ'(u)|.
  double C_limit(double s, double u) const { return std::max(0.0, -s * flux.df(u)); }
  double Q_limit(double s, double u) const { return std::abs(s * flux.df(u)); }
};

// Local Lax–Friedrichs (Rusanov): viscosity sup |φ'| over the states between u
// and v (the sup over the interval, not only at its ends, keeps it an E-flux
// for nonconvex f).
template <class Flux>
struct Rusanov {
  static constexpr const char* name = "rusanov";
  static constexpr bool viscous_form = true;  // g = ½(φ(u) + φ(v)) − ½ viscosity(s, u, v) (v − u)
  Flux flux;
  [[gnu::always_inline]] double viscosity(double s, double u, double v) const {
    return std::abs(s) * max_abs_df(flux, std::min(u, v), std::max(u, v));
  }
  double operator()(double s, double u, double v) const {
    return 0.5 * (s * flux.f(u) + s * flux.f(v)) - 0.5 * viscosity(s, u, v) * (v - u);
  }
  double C_limit(double s, double u) const {
    return 0.5 * (std::abs(s * flux.df(u)) - s * flux.df(u));
  }
  double Q_limit(double s, double u) const { return std::abs(s * flux.df(u)); }
};

// Global Lax–Friedrichs: one viscosity α ≥ sup |∂F/∂u·n| over the state
// interval of the data and over all directions, set once by the solver.
template <class Flux>
struct LaxFriedrichs {
  static constexpr const char* name = "lax-friedrichs";
  static constexpr bool viscous_form = true;
  Flux flux;
  double global_viscosity = 0.0;
  double viscosity(double, double, double) const { return global_viscosity; }
  double operator()(double s, double u, double v) const {
    return 0.5 * (s * flux.f(u) + s * flux.f(v)) - 0.5 * global_viscosity * (v - u);
  }
  double C_limit(double s, double u) const { return 0.5 * (global_viscosity - s * flux.df(u)); }
  double Q_limit(double, double) const { return global_viscosity; }
};

// Engquist–Osher: g = ½(φ(u) + φ(v)) − ½ ∫_u^v |φ'(w)| dw, the integral exact
// by splitting at the critical points of f.
template <class Flux>
struct EngquistOsher {
  static constexpr const char* name = "engquist-osher";
  Flux flux;
  double operator()(double s, double u, double v) const {
    const double tv = std::abs(s) * (u <= v ? flux_variation(flux, u, v) : -flux_variation(flux, v, u));
    return 0.5 * (s * flux.f(u) + s * flux.f(v)) - 0.5 * tv;
  }
  double C_limit(double s, double u) const { return std::max(0.0, -s * flux.df(u)); }
  double Q_limit(double s, double u) const { return std::abs(s * flux.df(u)); }
};

// The incremental coefficient C(n, u, v) of (30), given g = g(s, u, v).
template <class G>
double incremental_coefficient(const G& g, double s, double u, double v, double g_uv) {
  const double du = v - u;
  if (std::abs(du) <= kIncrementLimitThreshold * (1.0 + std::abs(u) + std::abs(v)))
    return g.C_limit(s, 0.5 * (u + v));
  return (s * g.flux.f(u) - g_uv) / du;
}

// The numerical viscosity Q(n, u, v) of (30).
template <class G>
double numerical_viscosity(const G& g, double s, double u, double v) {
  const double du = v - u;
  if (std::abs(du) <= kIncrementLimitThreshold * (1.0 + std::abs(u) + std::abs(v)))
    return g.Q_limit(s, 0.5 * (u + v));
  return (s * g.flux.f(u) - 2.0 * g(s, u, v) + s * g.flux.f(v)) / du;
}

// A pair's Riemann problem from both sides at once: g = g(s, u, v), and the
// incremental coefficients (30) of k, C(s, u, v), and of l, C(−s, v, u)
// (conservation: the flux seen from l is −g).  The hot loop of (35) needs all
// three for every pair.
struct PairFlux {
  double g, c_kl, c_lk;
};

// Always inlined: an out-of-line call per pair cost more than the flux (g++ -O2
// would not inline it into the pair loops on its own).
template <class G>
[[gnu::always_inline]] inline PairFlux pair_flux(const G& nf, double s, double u, double v) {
  if constexpr (requires { G::viscous_form; }) {
    // g = ½ s (f(u) + f(v)) − ½ Q (v − u) gives C(s, u, v) = ½ (Q − s [f](u, v))
    // and C(−s, v, u) = ½ (Q + s [f](u, v)) in closed form: no division, and
    // at v = u they are the limits C_limit of the branch in
    // incremental_coefficient ([f](u, u) = f'(u)).
    const double q = nf.viscosity(s, u, v);
    const double sd = s * nf.flux.divided_difference(u, v);
    return {0.5 * (s * nf.flux.f(u) + s * nf.flux.f(v)) - 0.5 * q * (v - u), 0.5 * (q - sd), 0.5 * (q + sd)};
  } else if constexpr (std::is_same_v<G, Godunov<BurgersFlux>>) {
    // Closed forms, seen with σ = |s| ≥ 0 and states (a, b) = (u, v) for
    // s ≥ 0, (v, u) for s < 0 (g(s, u, v) = −g(−s, v, u) swaps the two C's):
    // g = s max(f(a⁺), f(b⁻)), and
    //   g = s f(a), a ≥ 0 (k upwind):       C_kl = 0,               C_lk = σ (a + b)/2
    //   a < 0 < b (transonic rarefaction):  C_kl = σ a²/(2(b − a)), C_lk = σ b²/(2(b − a))
    //   otherwise, g = s f(b), b ≤ 0:       C_kl = −σ (a + b)/2,    C_lk = 0
    // (the quotients of (30) with the divided difference (a + b)/2; no
    // division but in the rarefaction, where b − a > max(|a|, |b|)).
    const bool forward = s >= 0.0;
    const double a = forward ? u : v, b = forward ? v : u, sigma = std::abs(s);
    const double fa = 0.5 * std::max(a, 0.0) * std::max(a, 0.0), fb = 0.5 * std::min(b, 0.0) * std::min(b, 0.0);
    const double m = 0.5 * sigma * (a + b);
    // k upwind when a ≥ 0 and f(a) ≥ f(b⁻), i.e. a + b ≥ 0: decided on a + b,
    // not on fa ≥ fb, which ties when b² underflows and would give C_lk = m < 0.
    const bool upwind_a = a >= 0.0 && a + b >= 0.0, transonic = a < 0.0 && b > 0.0;
    // In the rarefaction r = a/(b − a) ∈ (−1, 0) and b/(b − a) = 1 + r: the
    // quotient of two numbers of one size, so that states of subnormal size
    // (which diffusion towards u = 0 makes) cannot overflow 1/(b − a) into
    // C = ∞ and a zero time step.
    const double r = transonic ? a / (b - a) : 0.0;
    const double ca = upwind_a ? 0.0 : transonic ? 0.5 * sigma * a * r : -m;
    const double cb = upwind_a ? m : transonic ? 0.5 * sigma * b * (1.0 + r) : 0.0;
    return {s * std::max(fa, fb), forward ? ca : cb, forward ? cb : ca};
  } else {
    // C(s, u, v) = (φ(u) − g)/(v − u) and C(−s, v, u) = (φ(v) − g)/(v − u):
    // one division for both, the limits of (30) where v − u is round-off.
    // Both branches are computed and one selected, so that a loop over pairs
    // vectorises (1/du may be ∞ on the branch not taken).
    const double g = nf(s, u, v);
    const double du = v - u;
    const bool at_limit = std::abs(du) <= kIncrementLimitThreshold * (1.0 + std::abs(u) + std::abs(v));
    const double m = 0.5 * (u + v);
    const double inv = 1.0 / du;
    const double c_kl = at_limit ? nf.C_limit(s, m) : (s * nf.flux.f(u) - g) * inv;
    const double c_lk = at_limit ? nf.C_limit(-s, m) : (s * nf.flux.f(v) - g) * inv;
    return {g, c_kl, c_lk};
  }
}

}  // namespace sphconv
