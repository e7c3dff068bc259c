// Initial values (36 i) and error norms of the hybrid approximation (23),
// both through reference/'s quadrature engine, so that one engine, split at
// the data's known discontinuities, serves both.
#pragma once

#include <vector>

#include "lib/method/box.hpp"
#include "lib/method/particles.hpp"
#include "reference/field.hpp"

namespace sphconv {

template <int dim>
reference::Box<dim> to_reference_box(const Vec<dim>& lo, const Vec<dim>& hi) {
  reference::Box<dim> b;
  for (int i = 0; i < dim; ++i) {
    b.lo[i] = lo[i];
    b.hi[i] = hi[i];
  }
  return b;
}

template <int dim>
reference::Point<dim> to_reference_point(const Vec<dim>& x) {
  reference::Point<dim> p;
  for (int i = 0; i < dim; ++i) p[i] = x[i];
  return p;
}

// Both run their cells on the threads of the run (OpenMP, as the pair
// loops), each cell's integrals summed in the order of the cells afterwards:
// the results are bitwise the same for any number of threads.  A cell that
// throws is reported as a serial loop would report it (the lowest k that
// fails).  The CPU seconds the other threads spend are added to
// quadrature_worker_seconds() of the calling thread (not to the pair loops'
// worker_cpu_seconds()), so that a run can count them as quadrature.
double& quadrature_worker_seconds();

// u_k = (1/|B_k|) ∫_{B_k} u0 (36 i), each cell split at the data's jumps.
template <int dim>
void set_cell_averages(ParticleSet<dim>& particles, const reference::Field<dim>& u0, double t = 0.0);

// Errors of ū_h = Σ_k u_k χ_{B_k} (23) against the exact solution at time t:
//   l1 = Σ_k ∫_{B_k} |u_k − u|,  l2 = (Σ_k ∫_{B_k} |u_k − u|²)^{1/2},
//   linf = max_k |u_k − u(x_k)| (at the particles: the sup over a cell that a
//   jump crosses is half the jump whatever the scheme does),
//   and the same L¹, L² on K_δ = {x : dist(x, ∂Ω) ≥ δ} (box domains: the box
//   shrunk by δ on non-periodic axes, each cell clipped to it exactly).
//   Ring cells (discs): K_δ = {r ≤ R − δ}, each sector clipped in r exactly.
//   lp_loc[i] = (Σ_k ∫_{B_k ∩ K_δ} |u_k − u|^{p_i})^{1/p_i} for the requested p.
struct ErrorNorms {
  double l1 = 0.0, l2 = 0.0, linf = 0.0;
  double l1_loc = 0.0, l2_loc = 0.0;
  double loc_distance = 0.0;
  std::vector<double> lp_loc;
};

template <int dim>
ErrorNorms error_norms(const ParticleSet<dim>& particles, const reference::Field<dim>& exact, double t,
                       const PeriodicBox<dim>& box, double loc_distance, const std::vector<double>& p_loc = {});

}  // namespace sphconv
