// Particle sets that are quadrature rules (5): Σ_k w_k g(x_k) ≈ ∫_Ω g.
//
// Structure of arrays: positions, weights, values and each particle's cell
// B_k (needed for the cell averages (36 i) and the error norms of (23)) are
// separate contiguous arrays.  `id` is the particle's index at creation, so
// that output keeps a stable order after the solver sorts particles into
// cell order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lib/method/box.hpp"
#include "lib/method/vector.hpp"

namespace sphconv {

template <int dim>
struct ParticleSet {
  std::vector<Vec<dim>> x;
  std::vector<double> w;
  std::vector<double> u;
  std::vector<Vec<dim>> cell_lo, cell_hi;  // B_k = [cell_lo, cell_hi] (lattice cells)
  std::vector<std::uint32_t> id;
  // Ring sets on discs: B_k is the annular sector {c + r(cos θ, sin θ) :
  // r0 < r < r1, θ0 < θ < θ1}, stored as (r0, r1, θ0, θ1); empty otherwise.
  std::vector<std::array<double, 4>> polar_cell;
  Vec<dim> disc_center = Vec<dim>::Zero();  // ring sets and disc-clipped lattices
  // Lattice cells clipped to the disc of radius clip_disc_radius about
  // disc_center: B_k = [cell_lo, cell_hi] ∩ Ω; 0 otherwise.
  double clip_disc_radius = 0.0;
  // Lattice cells clipped to a convex polygon: B_k = [cell_lo, cell_hi] ∩ Ω,
  // Ω given by these vertices (x0, y0, x1, y1, ...); empty otherwise.
  std::vector<double> clip_polygon;

  std::size_t size() const { return x.size(); }
  double total_weight() const;
  double mass() const;  // Σ_k w_k u_k

  // Reorders every array by `order` (new index i holds old order[i]).
  void permute(const std::vector<std::uint32_t>& order);
};

// The lattice of cells of spacing L_i / n_i, n_i = round(L_i / h) (≥ 1), with
// the particle at each cell's centre and w_k = |B_k|.  The spacing actually
// used is returned in `spacing`.  Weights sum to |Ω| to round-off.
template <int dim>
ParticleSet<dim> make_lattice(const PeriodicBox<dim>& box, double h, Vec<dim>* spacing = nullptr);

// The same cells, each particle moved uniformly at random within
// ±jitter/2 of a cell width from its centre (jitter ∈ [0, 1]); the weights
// stay |B_k|, so the rule still integrates constants exactly.
template <int dim>
ParticleSet<dim> make_jittered_lattice(const PeriodicBox<dim>& box, double h, double jitter,
                                       std::uint64_t seed, Vec<dim>* spacing = nullptr);

// The lattice of spacing h over the polygon's bounding box, each cell clipped
// to the convex polygon (vertices counter-clockwise): w_k = |B_k ∩ Ω| and
// x_k its centroid, both exact (Sutherland–Hodgman clipping, shoelace
// formulas); cells that miss Ω are dropped.  Σ w_k = |Ω| to round-off.
template <int dim>
ParticleSet<dim> make_clipped_lattice(const std::vector<std::vector<double>>& vertices, double h);

// The lattice of spacing 2R/n, n = round(2R/h), over the disc's bounding box,
// each cell clipped to the disc of radius R about c (2D): w_k = |B_k ∩ Ω| and
// x_k its centroid, both in closed form (lib/method/box_disc_intersection.hpp);
// cells inside the disc keep their centre, so the interior of the set is a
// regular lattice.  Cells that meet Ω in less than 1e-14 h² are dropped.
// Σ w_k = π R² to round-off.  In 3D the same over the ball of radius R
// (lib/method/box_ball_intersection.hpp: the volume and centroid of each
// cube ∩ ball), Σ w_k = (4/3) π R³ to round-off.
template <int dim>
ParticleSet<dim> make_disc_lattice(const Vec<dim>& center, double radius, double h, Vec<dim>* spacing = nullptr);

// Rings of cells of exact area on the disc of radius R about c (2D): m =
// round(R/h) rings of width Δr = R/m; the innermost is one cell (the disc of
// radius Δr, particle at c); ring j ≥ 1 has n_j = round(2π r_mid/Δr) sectors
// of area (r_{j+1}² − r_j²) π/n_j, each particle at its sector's centroid.
// The rings' areas telescope, so Σ w_k = π R² to round-off.
template <int dim>
ParticleSet<dim> make_rings(const Vec<dim>& center, double radius, double h);

}  // namespace sphconv
