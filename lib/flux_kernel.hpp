// The hot loop of the scheme: the E-flux g of every pair and one-sided term,
// accumulated into mass rates, with the incremental coefficients C of (30)
// that the time step needs.  It is written once, templated on the numerical
// flux and the scalar flux, and hidden behind a small interface so that the
// rest of the solver is instantiated once per dimension, not once per
// (dimension × flux × numerical flux).
#pragma once

#include <memory>
#include <string>

#include "lib/flux_terms.hpp"
#include "lib/numerical_flux.hpp"
#include "lib/scalar_flux.hpp"

namespace sphconv {

struct FluxChoice {
  FluxKind flux = FluxKind::burgers;
  double buckley_leverett_a = 1.0;
  NumericalFluxKind numerical_flux = NumericalFluxKind::godunov;
};

class FluxKernel {
 public:
  virtual ~FluxKernel() = default;

  // mass_rate[k] += Σ_l w_k w_l coef g(s, u_k, u_l) (and −that for l);
  // c_max[k] = max(c_max[k], C(s, u_k, u_l)) and likewise for l with C(−s, u_l, u_k).
  virtual void pairs(const PairTerms& terms, const double* w, const double* u, double* mass_rate,
                     double* c_max) const = 0;

  // mass_rate[k] += w_k coef g(s, u_k, b); c_max[k] = max(c_max[k], C(s, u_k, b)).
  // Returns Σ w_k coef g, the total rate of mass the boundary terms remove.
  virtual double one_sided(const OneSidedTerms& terms, const double* w, const double* u,
                         double* mass_rate, double* c_max) const = 0;

  // s f(u), the physical flux along a direction.
  virtual double physical(double s, double u) const = 0;
  // sup |f'| over [lo, hi].
  virtual double max_abs_df(double lo, double hi) const = 0;
  // The viscosity of global Lax–Friedrichs (ignored by the other fluxes).
  virtual void set_global_viscosity(double alpha) = 0;
};

std::unique_ptr<FluxKernel> make_flux_kernel(const FluxChoice& choice);

}  // namespace sphconv
