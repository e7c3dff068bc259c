// The explicit upwind SPH scheme: (35) in the interior, forward Euler (36),
// particles and weights moved by (37)/(38), u^{n+1} = ũ^{n+1} w^n / w^{n+1}
// (36 iii), and the time step from the local form of the CFL condition (46):
//
//   τ^n = cfl / max_k [(θ_k + Σ_l Γ_kl) C_k^n],   Γ_kl = 2 w_l χ^κ_kl |A_kl|,
//
// C_k^n the largest incremental coefficient (30) of particle k's terms.  With
// cfl ≤ 1 each three-point scheme (55) is a convex combination, which is the
// decomposition (57)/(58) behind the maximum principle (75 i).
//
// The solver builds only what the scene needs: without advection the
// particles, their pairs and all pair coefficients are computed once; without
// a source there is no source term; with a flux velocity that does not depend
// on t the directions s_kl = V(x_kl)·n_kl are computed once per geometry.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/method/boundary_model.hpp"
#include "lib/method/box.hpp"
#include "lib/method/flux_kernel.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/lattice_stencil.hpp"
#include "lib/method/neighbours.hpp"
#include "lib/method/pair_geometry.hpp"
#include "lib/method/pair_storage.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/source.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {

template <int dim>
struct SolverConfig {
  PeriodicBox<dim> box;
  KernelKind kernel = KernelKind::wendland_c2;
  double eps = 0.0;          // support radius
  double cfl = 0.5;          // τ = cfl × the local bound, used when tau == 0
  double tau = 0.0;          // a fixed time step instead, if > 0
  double t0 = 0.0;
  std::shared_ptr<const VectorField<dim>> velocity;   // V of F = V f(u); required
  // F = Σ_j V_j f_j(u) with two or more terms (the flux kernel's terms()):
  // V_j here, velocity unused but for being non-null.  Empty: one term, V.
  std::vector<std::shared_ptr<const VectorField<dim>>> terms;
  std::shared_ptr<const VectorField<dim>> advection;  // a of (1); null: particles fixed
  std::shared_ptr<const Source<dim>> source;          // S of (1); null: none
  // Blow-up: a non-finite u, or |u_k| > blowup_factor × M^n, M^n the bound on
  // |u| the problem admits at step n (Solver::admissible_bound()).
  double blowup_factor = 10.0;
  // Quadrature loss (moving particles): the run stops when Σ_k w_k(t) departs
  // from Σ_k w_k(0) = |Ω| by more than this fraction (Solver::weight_stats()).
  double max_quadrature_loss = 0.01;
  // The boundary model (forces (36) or ghosts (45)); null: none (periodic
  // domains, or data that stays away from the boundary).
  std::shared_ptr<BoundaryModel<dim>> boundary;
  PairStorage pair_storage = PairStorage::stored;
  // Variable smoothing length (lib/method/smoothing.hpp, Remark 3.1): ε_k by
  // smoothing_rule with n_sph, clamped to [ε_0/b, b ε_0], b = smoothing_bound,
  // recomputed whenever the pairs are rebuilt.  eps is then the nominal ε
  // (the substep length of moving particles).  Stored pairs, no boundary model.
  Smoothing smoothing = Smoothing::fixed;
  SmoothingRule smoothing_rule = SmoothingRule::neighbours;
  double n_sph = 0.0;
  double smoothing_bound = 2.0;
  // A measurement, not a model: rebuild the cell list, the pairs, their
  // coefficients and the boundary terms after every step as moving particles
  // would, with the particles left where they are.  The results are bitwise
  // those of the static path (tests/lib/static_path_test.cpp); the time per
  // step is what the static path saves (`sphconv bench --compare-rebuild`).
  bool rebuild_every_step = false;
};

struct StepReport {
  double tau = 0.0;
  // max_k τ (θ_k + Σ_l Γ_kl) C_k: ≤ cfl for adaptive steps; > 1 voids (57).
  double cfl_number = 0.0;
  // τ was cut short to land on t_max (the last step): not a CFL step.
  bool clipped = false;
  // τ Σ_k w_k coef g(s, u_k, b): the mass the boundary terms removed this step
  // (the discrete boundary flux), so that Σ w u^{n+1} = Σ w u^n − this + τ Σ w S.
  double boundary_outflow = 0.0;
  // Moving particles only (NaN otherwise): the extremes over k of the convex
  // part ũ_k^{n+1} of (36 ii), before (36 iii) scales it by w_k^n/w_k^{n+1}.
  // (75 i) bounds ũ, not u: compression and expansion change u itself.
  double convex_lo = std::numeric_limits<double>::quiet_NaN();
  double convex_hi = std::numeric_limits<double>::quiet_NaN();
};

struct NeighbourStats {
  double mean = 0.0;
  long min = 0, max = 0;
};

// The support radii ε_k of a variable smoothing length: min / max over every
// geometry of the run (each rebuild), the mean of the last one, and how many
// ε_k the bound clamped (in total over the rebuilds).
struct SmoothingStats {
  double min = 0.0, mean = 0.0, max = 0.0;
  long clamped = 0;
};

// A numerical blow-up: which step, which particle (its creation id), where,
// what value, and the bound it exceeded.
class BlowUp : public std::runtime_error {
 public:
  BlowUp(long step, std::uint32_t particle, std::vector<double> x, double u, double time, double bound);
  long step;
  std::uint32_t particle;
  std::vector<double> x;
  double u;
  double time;
  double bound;  // blowup_factor × M^n (or, for QuadratureLost, the loss threshold)

 protected:
  BlowUp(const std::string& what, long step, std::uint32_t particle, std::vector<double> x, double u, double time,
         double bound);
};

// The particles no longer make a quadrature of Ω: |Σ w(t)/Σ w(0) − 1| passed
// SolverConfig::max_quadrature_loss.  An instability like a blow-up (the run is
// no result); particle is the most compressed one (smallest w(t)/w(0)), u its value.
class QuadratureLost : public BlowUp {
 public:
  QuadratureLost(long step, std::uint32_t particle, std::vector<double> x, double u, double time, double threshold,
                 double sum_ratio, double w_ratio_min, double w_ratio_max);
  double sum_ratio, w_ratio_min, w_ratio_max;
};

// The particle quadrature of moving particles: Σ_k w_k against its initial
// value (|Ω| up to the initial cells' quadrature) and the extreme ratios
// w_k(t)/w_k(0), over the run so far.
struct WeightStats {
  double sum_initial = 0.0, sum = 0.0;
  double loss_max = 0.0;  // max over steps of |Σ w(t)/Σ w(0) − 1|
  double ratio_min = 1.0, ratio_max = 1.0;  // extremes of min_k / max_k w_k(t)/w_k(0) over steps
};

template <int dim>
class Solver {
 public:
  Solver(SolverConfig<dim> config, ParticleSet<dim> particles, std::unique_ptr<FluxKernel> flux);

  // One forward Euler step (36), never past t_max.
  StepReport step(double t_max);
  // Steps until t_end; on_step is called after each step.
  void run(double t_end, const std::function<void(const Solver&, const StepReport&)>& on_step = {});

  const ParticleSet<dim>& particles() const { return particles_; }
  // The stored pair terms (empty on the fly).  Their geometry is not kept
  // once the terms are built unless V depends on t (its directions change).
  const PairTerms& pair_terms() const { return terms_; }
  const OneSidedTerms& boundary_terms() const { return one_sided_; }
  // Σ_l Γ_kl + θ_k (with ghosts: Σ_{l∈K∪G} Γ_kl), the CFL sums of (54).
  const std::vector<double>& cfl_sums() const { return gamma_; }
  const SolverConfig<dim>& config() const { return config_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  NeighbourStats neighbour_stats() const;
  // ε_k of the current geometry, in the particles' order (empty if fixed).
  const std::vector<double>& smoothing_lengths() const { return eps_; }
  const SmoothingStats& smoothing_stats() const { return eps_stats_; }
  // The state interval [lo, hi] of the data (initial values), the bounds of (75 i).
  double data_lo() const { return data_lo_; }
  double data_hi() const { return data_hi_; }
  // M^n: the bound on max_k |u_k^n| that the maximum principle (75 i) gives
  // the problem, step by step (solver.cpp, "The admissible bound").
  double admissible_bound() const { return bound_; }
  const WeightStats& weight_stats() const { return weights_; }

 private:
  void rebuild_geometry();
  void update_directions(double t);
  OnTheFlyPairs<dim> on_the_fly_pairs(double t) const;
  bool stored() const { return config_.pair_storage == PairStorage::stored; }
  bool lattice() const { return config_.pair_storage == PairStorage::lattice; }
  void move_particles(double t, double tau);
  void check_quadrature();
  bool variable() const { return config_.smoothing != Smoothing::fixed; }
  void update_smoothing_lengths();

  SolverConfig<dim> config_;
  ParticleSet<dim> particles_;
  std::unique_ptr<FluxKernel> flux_;
  Kernel<dim> kernel_;
  CellList<dim> cells_;
  SlabPasses passes_;
  PairGeometry<dim> geometry_;
  bool keep_geometry_ = false;
  double pair_s_max_ = 0.0;  // max |s_kl| over the pairs (global Lax–Friedrichs)
  // Several flux terms: the fields V_j.
  std::vector<const VectorField<dim>*> term_fields_;
  bool velocity_depends_on_t() const;
  void update_boundary(double t);  // the one-sided terms' s (all terms) and b at time t
  void update_term_directions(double t);
  PairTerms terms_;
  LatticeStencil stencil_;  // pairs = lattice
  OneSidedTerms one_sided_;
  std::vector<double> gamma_;  // Σ_l Γ_kl + θ_k
  std::vector<double> mass_rate_, c_max_, w_old_, w_initial_;
  double data_lo_ = 0.0, data_hi_ = 0.0;
  double bound_ = 0.0;
  // max_k |div V(x_k, t)| for the bound's growth (solver.cpp); < 0 until
  // computed, and kept while neither the particles nor V change.
  double max_div_velocity_ = -1.0;
  WeightStats weights_;
  std::vector<double> eps_;  // ε_k (variable smoothing only)
  SmoothingStats eps_stats_;
  double t_ = 0.0;
  long steps_ = 0;
};

}  // namespace sphconv
