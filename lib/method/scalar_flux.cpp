#include "lib/method/scalar_flux.hpp"

#include <stdexcept>

#include <gsl/gsl_poly.h>

namespace sphconv {

BuckleyLeverettFlux::BuckleyLeverettFlux(double a_) : a(a_) {
  if (!(a > 0.0)) throw std::invalid_argument("buckley-leverett: a must be > 0");
  // f'' = 2a N(u) / D³ with N(u) = 2(1+a)u³ − 3(1+a)u² + a: the real roots of
  // the cubic N are the inflection points (GSL's closed-form cubic solver).
  double r[3];
  const int n = gsl_poly_solve_cubic(-1.5, 0.0, a / (2.0 * (1.0 + a)), &r[0], &r[1], &r[2]);
  for (int i = 0; i < n; ++i) inflections_.push_back(r[i]);
}

FluxKind flux_from_name(const std::string& name) {
  if (name == LinearFlux::name) return FluxKind::linear;
  if (name == BurgersFlux::name) return FluxKind::burgers;
  if (name == CubicFlux::name) return FluxKind::cubic;
  if (name == BuckleyLeverettFlux::name) return FluxKind::buckley_leverett;
  if (name == PolynomialFlux::name) return FluxKind::polynomial;
  if (name == SineFlux::name) return FluxKind::sine;
  if (name == CosineFlux::name) return FluxKind::cosine;
  throw std::invalid_argument("unknown flux '" + name + "'");
}

std::vector<std::string> flux_names() {
  return {LinearFlux::name,     BurgersFlux::name, CubicFlux::name, BuckleyLeverettFlux::name,
          PolynomialFlux::name, SineFlux::name,    CosineFlux::name};
}

}  // namespace sphconv
