// The finite-volume baseline ([scheme] method = "fv"): a conservative scheme
// on the Cartesian grid of a lattice particle set's cells (an interval or a
// box, 1-3 D), for the same problem as the SPH scheme, F(u, x, t) = V(x, t) f(u)
// with source S, and the same E-fluxes g (lib/method/numerical_flux.hpp, evaluated
// by FluxKernel::faces):
//
//   d/dt u_k = −(1/|B_k|) Σ_{f ∈ ∂B_k} |A_f| g(s_f, u_k^f, u_f^out) + S(u_k, x_k, t),
//
// s_f = V(x_f, t)·n_f at the face's midpoint x_f, n_f the outward normal,
// u_k^f the cell's state at the face and u_f^out the neighbour's (the
// periodic image on a periodic axis).  At a wall face the neighbour is a
// ghost cell holding the BLN datum b(x_f, t) ([boundary] data): the wall
// flux is g(s_f, u_k^f, b), the discrete form of the BLN condition, and
// Σ τ |A_f| g over the wall faces is the mass that left through the walls.
//
// order 1: u_k^f = u_k, forward Euler.  order 2: MUSCL, u_k^f = u_k ± σ_k/2
// with σ_k the limited slope along the face's axis (lib/method/slope_limiter.hpp;
// a ghost's state is b, unreconstructed), and SSP-RK2 (Heun):
// u¹ = uⁿ + τ L(uⁿ, tⁿ), uⁿ⁺¹ = ½ uⁿ + ½ (u¹ + τ L(u¹, tⁿ + τ)).
//
// The time step (unless a fixed τ is given) is the local CFL bound
//
//   τ = cfl · c_order / max_k (1/|B_k|) Σ_{f ∈ ∂B_k} |A_f| C(s_f, u_k^f, u_f^out),
//
// C the incremental coefficient (30) of the face's Riemann problem seen from
// k (≥ 0 for an E-flux), c_1 = 1, c_2 = 1/2, all from the step's first
// stage.  At order 1 with cfl ≤ 1 this makes u_k^{n+1} a convex combination
// of u_k^n and its neighbours' values (the same argument as (57)), hence the
// maximum principle; it is the sharp one-dimensional bound τ max|f'| ≤ h for
// the upwind flux (C vanishes on the downwind face).  At order 2 the limited
// face states differ from the averages by at most twice the differences of
// the averages (slope_limiter.hpp), which costs the factor 1/2, and SSP-RK2
// is a convex combination of two Euler steps.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "lib/method/boundary_model.hpp"
#include "lib/method/box.hpp"
#include "lib/method/flux_kernel.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/slope_limiter.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/source.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {

template <int dim>
struct FiniteVolumeConfig {
  PeriodicBox<dim> box;  // the grid's extent; periodic axes wrap, the others have walls
  int order = 1;         // 1 | 2
  SlopeLimiter limiter = SlopeLimiter::minmod;  // order 2
  double cfl = 0.9;      // τ = cfl × the bound above, used when tau == 0
  double tau = 0.0;      // a fixed time step instead, if > 0
  double t0 = 0.0;
  std::shared_ptr<const VectorField<dim>> velocity;  // V of F = V f(u); required
  std::shared_ptr<const Source<dim>> source;         // S; null: none
  BoundaryData<dim> boundary;  // b at the wall faces; required if an axis is not periodic
  // Blow-up: a non-finite u, or |u_k| > blowup_factor × M^n, M^n the bound on
  // |u| of the maximum principle (data, wall values, source), as the SPH solver's.
  double blowup_factor = 10.0;
};

// A numerical blow-up of the finite-volume scheme: BlowUp with the cell (its
// index in the lattice's creation order) named as such.
class CellBlowUp : public BlowUp {
 public:
  CellBlowUp(long step, std::uint32_t cell, std::vector<double> x, double u, double time, double bound);
};

template <int dim>
class FiniteVolume {
 public:
  // `cells`: a lattice of config.box (make_lattice), values u_k the initial
  // cell averages.  Throws std::invalid_argument if they are not a grid.
  FiniteVolume(FiniteVolumeConfig<dim> config, ParticleSet<dim> cells, std::unique_ptr<FluxKernel> flux);

  // One step (both stages at order 2), never past t_max.
  StepReport step(double t_max);
  void run(double t_end, const std::function<void(const FiniteVolume&, const StepReport&)>& on_step = {});

  // The cells in grid order (axis 0 fastest), u the cell averages.
  const ParticleSet<dim>& cells() const { return cells_; }
  const std::array<long, dim>& shape() const { return n_; }
  // The wall values b the last step used (every stage's), for the bounds of a step.
  const std::vector<double>& step_wall_values() const { return step_b_; }
  std::size_t wall_faces() const { return wall_cell_.size(); }
  std::size_t interior_faces() const;
  double time() const { return t_; }
  long steps() const { return steps_; }
  // The state interval of the data, u⁰ and b at t0: the bounds of (75 i).
  double data_lo() const { return data_lo_; }
  double data_hi() const { return data_hi_; }
  double admissible_bound() const { return bound_; }

 private:
  struct Rates {
    std::vector<double> mass;  // Σ_f |A_f| g − |B_k| S: the rate at which cell k loses mass
    double bound = 0.0;        // max_k (1/|B_k|) Σ_f |A_f| C
    double wall_rate = 0.0;    // Σ over wall faces of |A_f| g
    double source_growth = 0.0;  // sup_{|u| ≤ M} |S| over the cells (admissible bound)
  };
  void evaluate(const std::vector<double>& u, double t, Rates& r);
  void update_directions(double t);

  FiniteVolumeConfig<dim> config_;
  ParticleSet<dim> cells_;
  std::unique_ptr<FluxKernel> flux_;
  std::array<long, dim> n_{};
  std::array<long, dim> stride_{};
  Vec<dim> spacing_;
  std::array<double, dim> area_{};  // |A_f| of a face normal to each axis
  // Per axis: interior faces (left cell, right cell along +e_a, midpoint, s).
  std::array<std::vector<std::uint32_t>, dim> face_left_, face_right_;
  std::array<std::vector<Vec<dim>>, dim> face_x_;
  std::array<std::vector<double>, dim> face_s_;
  // Per cell and axis: the wall behind its lower / upper face, or −1.
  std::array<std::vector<std::int64_t>, dim> lower_wall_, upper_wall_;
  // Wall faces: the cell, the axis, the outward side (±1), midpoint, s = V·n_out.
  std::vector<std::uint32_t> wall_cell_;
  std::vector<int> wall_axis_, wall_side_;
  std::vector<Vec<dim>> wall_x_;
  std::vector<double> wall_s_;
  std::vector<double> wall_b_, step_b_;
  // Work arrays.
  std::vector<double> slope_, left_, right_, g_, c_left_, c_right_, csum_, u1_;
  Rates rates1_, rates2_;
  double data_lo_ = 0.0, data_hi_ = 0.0, bound_ = 0.0;
  double t_ = 0.0;
  long steps_ = 0;
};

}  // namespace sphconv
