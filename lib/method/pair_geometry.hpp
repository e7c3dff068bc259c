// The geometry of the interacting pairs: A_kl = ∇ζ^ε(x_k − x_l), its norm,
// the direction n_kl = A_kl / |A_kl| (from x_k towards x_l) and the midpoint
// x_kl where (29) evaluates a space-dependent flux.
#pragma once

#include <vector>

#include "lib/method/kernel.hpp"
#include "lib/method/neighbours.hpp"
#include "lib/method/smoothing.hpp"

namespace sphconv {

// n_kl of a pair at distance r > 0 (zero for coincident points); the one
// definition of the stored and the on-the-fly pair loops, so that both give
// the same bits.
template <int dim>
inline Vec<dim> pair_direction(const Vec<dim>& d, double r) {
  return r > 0.0 ? Vec<dim>(d * (1.0 / r)) : Vec<dim>::Zero();
}

template <int dim>
struct PairGeometry {
  PairList<dim> list;          // each pair once, d = x_l − x_k
  std::vector<double> abs_a;   // |A_kl|
  std::vector<Vec<dim>> n;     // n_kl
  std::vector<Vec<dim>> mid;   // x_kl (wrapped into the box)
  std::size_t size() const { return list.size(); }
};

// Finds the pairs and fills their geometry; `out` keeps its capacity.
template <int dim>
void build_pair_geometry(const CellList<dim>& cells, const Kernel<dim>& kernel,
                         const std::vector<Vec<dim>>& x, PairGeometry<dim>& out);

// The same with a support radius per particle (lib/method/smoothing.hpp): the
// cells' radius must be ≥ max_k ε_k; the pairs beyond their support
// pair_support(s, ε_k, ε_l) are dropped (slab grouping kept), |A_kl| is
// pair_gradient_norm.  With ε_k ≡ cells.radius() the fixed geometry, bitwise.
template <int dim>
void build_pair_geometry(const CellList<dim>& cells, KernelKind kind, Smoothing smoothing,
                         const std::vector<double>& eps, const std::vector<Vec<dim>>& x, PairGeometry<dim>& out);

// D_ε 1 (7) at every particle: Σ_l w_l A_kl, summed over the half list with
// A_lk = −A_kl.  Zero to round-off on a regular periodic lattice.
template <int dim>
std::vector<Vec<dim>> kernel_gradient_sums(const PairGeometry<dim>& pairs, const std::vector<double>& w);

}  // namespace sphconv
