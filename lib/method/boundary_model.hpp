// The two boundary models of the paper, for BLN data b(x̄, t):
//
// * BoundaryForces, scheme (36): pair terms cut off by χ^κ at the midpoint
//   (35), and for every particle whose neighbourhood meets the cut-off zone
//   (y_k < κ' + ε) the boundary Riemann problem g(ñ_k, u_k, b_k) weighted by
//   θ_k, with θ_k ñ_k = −Σ_l w_l 2χ^κ_kl A_kl — the equilibrium condition (32)
//   adapted to the midpoint form (35) — and b_k = b(x̄_k).
// * GhostParticles, scheme (45): χ ≡ 1; every particle within ε of ∂Ω has
//   images M(x) (19) with weights w̃ = w |det DM| (20) carrying b(x̄) (39);
//   each real–ghost pair is the one-sided term 2 w̃_l |A_kl| g(n_kl, u_k, b_l).
//
// Both produce one-sided terms for the flux kernel and their share of the CFL
// sums θ_k + Σ_{l∈G} Γ_kl of (54)/(46).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/method/domain.hpp"
#include "lib/method/flux_terms.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/pair_geometry.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {

template <int dim>
using BoundaryData = std::function<double(const Vec<dim>& xbar, double t)>;

template <int dim>
class BoundaryModel {
 public:
  virtual ~BoundaryModel() = default;
  virtual std::string name() const = 0;
  // After the pairs are (re)built: set the pair coefficients 2 χ_kl |A_kl|
  // and list the one-sided terms with their coefficients (the solver adds
  // both to the CFL sums of (54)).
  virtual void build(const ParticleSet<dim>& p, const PairGeometry<dim>& pairs, PairTerms& terms,
                     OneSidedTerms& one_sided) = 0;
  // Directions s and data b of the one-sided terms at time t.
  virtual void update(const VectorField<dim>& V, double t, OneSidedTerms& one_sided) const = 0;
  // max_k |Σ_l w_l 2χ_kl A_kl + θ_k ñ_k| (forces) or max_k |Σ_{l∈K∪G} w̃_l A_kl|
  // (ghosts): the defect that keeps a uniform state from staying at rest.
  virtual double equilibrium_defect() const = 0;
};

// θ_k ≤ this × Σ_l w_l 2χ_kl |A_kl| is round-off of (32), not a boundary
// term (BoundaryForces::build): 1e4 ulps of the sum, far above the cancellation
// of a lattice (≲ 1e-14) and far below a real cut (≳ 1e-7 measured).
inline constexpr double kThetaRoundOff = 1e-12;

template <int dim>
class BoundaryForces final : public BoundaryModel<dim> {
 public:
  BoundaryForces(std::shared_ptr<const Domain<dim>> domain, Kernel<dim> kernel, double kappa_prime,
                 BoundaryData<dim> data);
  std::string name() const override { return "forces"; }
  void build(const ParticleSet<dim>& p, const PairGeometry<dim>& pairs, PairTerms& terms,
             OneSidedTerms& one_sided) override;
  void update(const VectorField<dim>& V, double t, OneSidedTerms& one_sided) const override;
  double equilibrium_defect() const override { return defect_; }
  // θ_k and ñ_k of the particles with a boundary term (in one_sided order).
  const std::vector<double>& theta() const { return theta_; }

 private:
  std::shared_ptr<const Domain<dim>> domain_;
  Kernel<dim> kernel_;
  double kappa_prime_;
  BoundaryData<dim> data_;
  std::vector<Vec<dim>> x_, xbar_, normal_;
  std::vector<double> theta_;
  double defect_ = 0.0;
};

template <int dim>
class GhostParticles final : public BoundaryModel<dim> {
 public:
  GhostParticles(std::shared_ptr<const Domain<dim>> domain, Kernel<dim> kernel, BoundaryData<dim> data);
  std::string name() const override { return "ghost"; }
  void build(const ParticleSet<dim>& p, const PairGeometry<dim>& pairs, PairTerms& terms,
             OneSidedTerms& one_sided) override;
  void update(const VectorField<dim>& V, double t, OneSidedTerms& one_sided) const override;
  double equilibrium_defect() const override { return defect_; }
  std::size_t ghost_count() const { return ghost_x_.size(); }
  const std::vector<Vec<dim>>& ghost_positions() const { return ghost_x_; }
  const std::vector<double>& ghost_weights() const { return ghost_w_; }

 private:
  std::shared_ptr<const Domain<dim>> domain_;
  Kernel<dim> kernel_;
  BoundaryData<dim> data_;
  std::vector<Vec<dim>> ghost_x_, ghost_xbar_;
  std::vector<double> ghost_w_;
  std::vector<Vec<dim>> mid_, n_;          // per one-sided term
  std::vector<std::uint32_t> ghost_of_;    // per one-sided term: which ghost
  double defect_ = 0.0;
};

}  // namespace sphconv
