// The hot loop of the scheme: the E-flux g of every pair and one-sided term,
// accumulated into mass rates, with the incremental coefficients C of (30)
// that the time step needs.  It is written once, templated on the numerical
// flux and the scalar flux, and hidden behind a small interface so that the
// rest of the solver is instantiated once per dimension, not once per
// (dimension × flux × numerical flux).
//
// Two forms of the pair loop compute the same sums:
//  - stored: over PairTerms built once per geometry (24 bytes per pair);
//  - on the fly: over the cell list, the geometry of each pair (|A_kl|, n_kl,
//    s_kl) recomputed every evaluation and nothing stored per pair — for
//    moving particles (the pairs change every step anyway) and for pair
//    counts beyond the memory budget.
// Both visit the pairs in rows of equal k and slab after slab
// (lib/method/slab_schedule.hpp): OpenMP threads, and results bitwise independent of
// their number.  A third form, for a lattice on a periodic box, needs no
// pairs at all: one stencil of offsets (lib/method/lattice_stencil.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/method/flux_terms.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/lattice_stencil.hpp"
#include "lib/method/neighbours.hpp"
#include "lib/method/numerical_flux.hpp"
#include "lib/method/scalar_flux.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {

// One term f_j of a flux with several terms (lib/method/terms_kernel.hpp).
struct TermFluxChoice {
  FluxKind flux = FluxKind::linear;
  std::vector<double> polynomial_coefficients{};  // c0, c1, ... for FluxKind::polynomial
};

struct FluxChoice {
  FluxKind flux = FluxKind::burgers;
  double buckley_leverett_a = 1.0;
  NumericalFluxKind numerical_flux = NumericalFluxKind::godunov;
  std::vector<double> polynomial_coefficients{};  // c0, c1, ... for FluxKind::polynomial
  // Two or more: F = Σ_j V_j f_j, the kernel of lib/method/terms_kernel.hpp
  // (flux and its parameters above are then unused).  Empty: F = V f.
  std::vector<TermFluxChoice> terms{};
};

// The pairs of a cell list binned on x (CellList::bin), their geometry from
// the kernel, s_kl = V(x_kl, t)·n_kl (29).
template <int dim>
struct OnTheFlyPairs {
  const CellList<dim>* cells = nullptr;
  const std::vector<Vec<dim>>* x = nullptr;
  const Kernel<dim>* kernel = nullptr;
  const VectorField<dim>* velocity = nullptr;
  double t = 0.0;
  SlabPasses passes;
};

class FluxKernel {
 public:
  virtual ~FluxKernel() = default;

  // mass_rate[k] += Σ_l w_k w_l coef g(s, u_k, u_l) (and −that for l);
  // c_max[k] = max(c_max[k], C(s, u_k, u_l)) and likewise for l with C(−s, u_l, u_k).
  virtual void pairs(const PairTerms& terms, const double* w, const double* u, double* mass_rate,
                     double* c_max) const = 0;

  // The same with coef = 2|A_kl| and s computed per pair; also
  // gamma[k] += Σ_l w_l coef (the CFL sums of (54)).
  virtual void pairs(const OnTheFlyPairs<1>& p, const double* w, const double* u, double* mass_rate, double* c_max,
                     double* gamma) const = 0;
  virtual void pairs(const OnTheFlyPairs<2>& p, const double* w, const double* u, double* mass_rate, double* c_max,
                     double* gamma) const = 0;
  virtual void pairs(const OnTheFlyPairs<3>& p, const double* w, const double* u, double* mass_rate, double* c_max,
                     double* gamma) const = 0;

  // The lattice's pairs (lattice_stencil.hpp): for every site k, over the
  // stencil's offsets in their order, mass_rate[k] = Σ_o w_k w_l coef g(s,
  // u_k, u_l) and c_max[k] = max(0, C(s, u_k, u_l) over o), l = k + o:
  // written, not added to (each row of sites is zeroed by the thread that
  // sums it, so that the step has no serial pass to clear them).  Sites in
  // row-major order.  The CFL sums gamma are fixed (the solver adds them
  // once); returns max(0, gamma[k] c_max[k] over k), the bound of (54), each
  // thread taking it over its rows as they are completed.
  virtual double pairs(const LatticeStencil& p, const double* w, const double* u, const double* gamma,
                       double* mass_rate, double* c_max) const;

  // mass_rate[k] += w_k coef g(s, u_k, b); c_max[k] = max(c_max[k], C(s, u_k, b)).
  // Returns Σ w_k coef g, the total rate of mass the boundary terms remove.
  virtual double one_sided(const OneSidedTerms& terms, const double* w, const double* u,
                         double* mass_rate, double* c_max) const = 0;

  // The face loop of the finite-volume scheme (lib/method/finite_volume.hpp), n
  // faces at once: g[i] = g(s[i], left[i], right[i]), the flux from the left
  // state into the right one along s = V·n, n pointing from left to right,
  // and the incremental coefficients (30) of both sides, c_left[i] =
  // C(s, left, right) and c_right[i] = C(−s, right, left).
  virtual void faces(std::size_t n, const double* s, const double* left, const double* right, double* g,
                     double* c_left, double* c_right) const = 0;

  // s f(u), the physical flux along a direction.
  virtual double physical(double s, double u) const = 0;
  // sup |f'| over [lo, hi] (several terms: Σ_j sup |f_j'|).
  virtual double max_abs_df(double lo, double hi) const = 0;
  // The number J of flux terms (the stride of PairTerms::s and
  // OneSidedTerms::s) and sup |f_j'| over [lo, hi] of term j.
  virtual std::size_t terms() const { return 1; }
  virtual double term_max_abs_df(std::size_t, double lo, double hi) const { return max_abs_df(lo, hi); }
  // The viscosity of global Lax–Friedrichs (ignored by the other fluxes).
  virtual void set_global_viscosity(double alpha) = 0;
  virtual bool needs_global_viscosity() const = 0;
};

std::unique_ptr<FluxKernel> make_flux_kernel(const FluxChoice& choice);

// gamma[k] += Σ_l w_l coef_kl over the stored terms (the CFL sums of (54)),
// in the order of the loops above.
void add_cfl_sums(const PairTerms& terms, const double* w, double* gamma);

}  // namespace sphconv
