// reference/'s own scalar fluxes f(u), independent of lib/'s: F(u, x, t) =
// V f(u) with V = Problem::velocity (a constant vector) unless the problem
// names a velocity field.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "reference/catalogue.hpp"

namespace sphconv::reference {

struct ScalarFlux {
  std::string name;
  std::function<double(double)> f, df, d2f;
  // f'' >= 0 everywhere (Burgers, linear): Lax–Oleinik applies.
  bool convex = false;
  // The exact (min, max) of f'' over [a, b] where the flux knows it
  // (polynomial, sine, cosine); empty otherwise (then f'' is sampled).
  std::function<std::pair<double, double>(double, double)> d2f_range;
};

// "linear" f = u; "burgers" f = u²/2; "cubic" f = u³;
// "buckley-leverett" f = u² / (u² + a (1 − u)²), parameter a > 0 (default 1);
// "polynomial" f = Σ c_i u^i, parameter coefficients = [c0, c1, ...] (1 to 9);
// "sine" f = sin u; "cosine" f = cos u.
ScalarFlux make_flux(const Spec& flux);

// The flux along a direction: c f(u) (c = n·V), for plane waves.
ScalarFlux scaled(const ScalarFlux& f, double c);

std::vector<CatalogueEntry> flux_catalogue();

// V of F = V f(u) from Problem::velocity: length dim, or all ones if empty.
// A problem whose flux velocity is a field or a sum of terms has no such V:
// refused, so that a kind solving F = V f(u) with V constant is never
// measured against a scene whose flux it does not solve (a velocity_field
// "radial" with [exact] riemann would otherwise be compared with V = 1).
template <int dim>
std::array<double, dim> flux_velocity(const Problem& p) {
  if (!p.velocity_field.kind.empty() && p.velocity_field.kind != "none")
    throw ParameterError("kind", "an exact kind that solves the scene's flux: this one takes F = V f(u) with a constant [model] "
                                 "velocity V, not velocity_field \"" + p.velocity_field.kind + "\"");
  if (!p.terms.empty())
    throw ParameterError("kind", "an exact kind that solves the scene's flux: this one takes one term F = V f(u), V constant");
  std::array<double, dim> v;
  v.fill(1.0);
  if (p.velocity.empty()) return v;
  if (static_cast<int>(p.velocity.size()) != dim)
    throw ParameterError("velocity", std::to_string(dim) + " numbers");
  for (int i = 0; i < dim; ++i) v[i] = p.velocity[i];
  return v;
}

}  // namespace sphconv::reference
