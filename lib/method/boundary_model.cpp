#include "lib/method/boundary_model.hpp"

#include <algorithm>

#include "lib/method/cutoff.hpp"

namespace sphconv {

template <int dim>
BoundaryForces<dim>::BoundaryForces(std::shared_ptr<const Domain<dim>> domain, Kernel<dim> kernel,
                                    double kappa_prime, BoundaryData<dim> data)
    : domain_(std::move(domain)), kernel_(kernel), kappa_prime_(kappa_prime), data_(std::move(data)) {}

template <int dim>
void BoundaryForces<dim>::build(const ParticleSet<dim>& p, const PairGeometry<dim>& pairs, PairTerms& terms,
                                OneSidedTerms& one_sided) {
  const std::size_t n = p.size();
  // (35): χ^κ_kl at the midpoint x_kl; the pair coefficient is 2 χ_kl |A_kl|.
  std::vector<Vec<dim>> sum(n, Vec<dim>::Zero());  // Σ_l w_l 2χ_kl A_kl
  std::vector<double> scale(n, 0.0);               // Σ_l w_l 2χ_kl |A_kl|: the size of its terms
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const double chi = boundary_cutoff(domain_->nearest_boundary(pairs.mid[q]).y, kappa_prime_);
    terms.coef[q] = 2.0 * chi * pairs.abs_a[q];
    const auto k = terms.k[q], l = terms.l[q];
    const Vec<dim> a_kl = pairs.abs_a[q] * pairs.n[q];
    sum[k] += (p.w[l] * 2.0 * chi) * a_kl;
    sum[l] -= (p.w[k] * 2.0 * chi) * a_kl;
    scale[k] += p.w[l] * terms.coef[q];
    scale[l] += p.w[k] * terms.coef[q];
  }
  one_sided.k.clear();
  one_sided.coef.clear();
  x_.clear(), xbar_.clear(), normal_.clear(), theta_.clear();
  defect_ = 0.0;
  const double reach = kappa_prime_ + kernel_.support_radius();
  for (std::size_t k = 0; k < n; ++k) {
    const BoundaryPoint<dim> b = domain_->nearest_boundary(p.x[k]);
    if (b.y < reach) {
      // (32) adapted to (35): θ_k ñ_k = −Σ_l w_l 2χ_kl A_kl.
      const double theta = sum[k].norm();
      // θ_k is kept only if it is more than round-off of the sum that makes
      // it.  Where every pair of k is uncut (y_k ≳ κ' + ε/2 on a lattice) the
      // sum cancels to ~1e-15 of its terms, and ñ_k = −sum/θ_k is noise: such
      // a term moved no mass (θ_k g ~ 1e-13) but its incremental coefficient
      // entered the CFL bound (46) at full weight, with a random direction and
      // the datum b — so τ, and with it the whole run, depended on a datum the
      // solution never sees (u0 = 1, Burgers, b(0) = −1 or −3: 118 or 151
      // steps).  Measured on that lattice: round-off 4e-16 to 3e-15 of the
      // sum, the smallest real θ_k 1.7e-7 of it (a pair just inside the cut).
      if (theta > kThetaRoundOff * scale[k]) {
        one_sided.k.push_back(static_cast<std::uint32_t>(k));
        one_sided.coef.push_back(theta);
        x_.push_back(p.x[k]);
        xbar_.push_back(b.xbar);
        normal_.push_back(-sum[k] / theta);
        theta_.push_back(theta);
      } else {
        defect_ = std::max(defect_, theta);  // the particle set's own defect, as outside the zone
      }
    } else {
      // Outside the cut-off zone θ_k = 0: what remains of Σ_l w_l 2 A_kl is the
      // particle set's own defect (zero on regular lattices).
      defect_ = std::max(defect_, sum[k].norm());
    }
  }
  one_sided.s.resize(one_sided.k.size());
  one_sided.b.resize(one_sided.k.size());
}

template <int dim>
void BoundaryForces<dim>::update(const VectorField<dim>& V, double t, OneSidedTerms& one_sided) const {
  for (std::size_t i = 0; i < one_sided.k.size(); ++i) {
    // (31): the boundary Riemann problem at x_k along ñ_k, against b(x̄_k).
    one_sided.s[i] = V(x_[i], t).dot(normal_[i]);
    one_sided.b[i] = data_(xbar_[i], t);
  }
}

template <int dim>
GhostParticles<dim>::GhostParticles(std::shared_ptr<const Domain<dim>> domain, Kernel<dim> kernel,
                                    BoundaryData<dim> data)
    : domain_(std::move(domain)), kernel_(kernel), data_(std::move(data)) {}

template <int dim>
void GhostParticles<dim>::build(const ParticleSet<dim>& p, const PairGeometry<dim>& pairs, PairTerms& terms,
                                OneSidedTerms& one_sided) {
  const std::size_t n = p.size();
  const double eps = kernel_.support_radius();
  // χ ≡ 1 in (45): the pair coefficients stay 2 |A_kl|.
  std::vector<Vec<dim>> sum(n, Vec<dim>::Zero());  // Σ_{l∈K∪G} w̃_l A_kl
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    terms.coef[q] = 2.0 * pairs.abs_a[q];
    const auto k = terms.k[q], l = terms.l[q];
    const Vec<dim> a_kl = pairs.abs_a[q] * pairs.n[q];
    sum[k] += p.w[l] * a_kl;
    sum[l] -= p.w[k] * a_kl;
  }
  // The ghost layer (19)/(20): images of the particles within ε of ∂Ω.
  ghost_x_.clear(), ghost_xbar_.clear(), ghost_w_.clear();
  std::vector<MirrorImage<dim>> images;
  for (std::size_t k = 0; k < n; ++k) {
    images.clear();
    domain_->mirror_images(p.x[k], eps, images);
    for (const auto& m : images) {
      ghost_x_.push_back(m.x);
      ghost_xbar_.push_back(m.xbar);
      ghost_w_.push_back(p.w[k] * m.jacobian);
    }
  }
  // Real–ghost pairs by one cell list over the box grown by ε.
  PeriodicBox<dim> grown = domain_->bounding_box();
  for (int i = 0; i < dim; ++i)
    if (!grown.periodic[i]) grown.lo[i] -= eps, grown.hi[i] += eps;
  std::vector<Vec<dim>> all(p.x);
  all.insert(all.end(), ghost_x_.begin(), ghost_x_.end());
  const CellList<dim> cells(grown, eps);
  PairList<dim> list;
  cells.find_pairs(all, list);
  one_sided.k.clear();
  one_sided.coef.clear();
  mid_.clear(), n_.clear(), ghost_of_.clear();
  for (std::size_t q = 0; q < list.size(); ++q) {
    // Real–ghost pairs only, seen from the real particle k (d = x_ghost − x_k).
    auto k = list.k[q], l = list.l[q];
    Vec<dim> d = list.d[q];
    if (k >= n) std::swap(k, l), d = -d;
    if (k >= n || l < n || list.r[q] == 0.0) continue;
    const std::uint32_t g = l - static_cast<std::uint32_t>(n);
    const double abs_a = kernel_.gradient_norm(list.r[q]);
    if (abs_a == 0.0) continue;
    one_sided.k.push_back(k);
    one_sided.coef.push_back(2.0 * ghost_w_[g] * abs_a);  // (45): 2 w̃_l |A_kl|
    ghost_of_.push_back(g);
    n_.push_back(d / list.r[q]);
    // (39): the flux outside Ω is F(u, M^-1(x)); the pair's midpoint, folded back.
    mid_.push_back(domain_->fold_back(p.x[k] + 0.5 * d));
    sum[k] += ghost_w_[g] * abs_a * n_.back();
  }
  one_sided.s.resize(one_sided.k.size());
  one_sided.b.resize(one_sided.k.size());
  defect_ = 0.0;
  for (const auto& s : sum) defect_ = std::max(defect_, s.norm());
}

template <int dim>
void GhostParticles<dim>::update(const VectorField<dim>& V, double t, OneSidedTerms& one_sided) const {
  for (std::size_t i = 0; i < one_sided.k.size(); ++i) {
    one_sided.s[i] = V(mid_[i], t).dot(n_[i]);
    one_sided.b[i] = data_(ghost_xbar_[ghost_of_[i]], t);  // ghost value b(x̄) (39)
  }
}

template class BoundaryForces<1>;
template class BoundaryForces<2>;
template class BoundaryForces<3>;
template class GhostParticles<1>;
template class GhostParticles<2>;
template class GhostParticles<3>;

}  // namespace sphconv
