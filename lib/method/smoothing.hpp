// Variable smoothing length ε(x) (Remark 3.1 of the paper): each particle k
// gets its own support radius ε_k, and the pair term of (35) a pair
// coefficient |A_kl| built from ε_k and ε_l that stays symmetric in (k, l),
// so that A_lk = −A_kl and conservation (27) holds to round-off.
//
// The rule for ε_k (smoothing_rule), with N = n_sph − 1 the target count of
// neighbours (the ball holds n_sph particles, k included, as the lattice rule
// ω_d ε^d = n_sph h^d of `[discretization] n_sph` does by volume):
//   neighbours  ε_k = (r_(N) + r_(N+1))/2, r_(j) the distance from x_k to its
//               j-th nearest particle, N = round(n_sph − 1): the open ball
//               holds exactly N neighbours (ties apart).  SPH practice; it
//               adapts to jittered particles as well as to compression.
//   weights     ω_d ε_k^d = n_sph w_k: the lattice rule with h^d replaced by
//               w_k (O(N), no search; it sees compression (38) but not jitter,
//               whose cells keep the weight h^d).
// Remark 3.1 asks C_1 ≤ ε(x)/ε_0 ≤ C_2: ε_k is clamped to [ε_0/b, b ε_0],
// b = smoothing_bound, ε_0 = (n_sph w̄/ω_d)^{1/d} the ε of a particle of the
// mean weight w̄ (on a lattice, the fixed rule's ε).

// The pair coefficient:
//   symmetric   |A_kl| = |∇ζ^{ε_kl}(x_k − x_l)|, ε_kl = (ε_k + ε_l)/2;
//   gather      A_kl = ∇ζ^{ε_k}(x_k − x_l) in the paper's form (31),
//   scatter     A_kl = ∇ζ^{ε_l}(x_k − x_l) in (31).
// In (31) the pair (k, l) contributes g_kl |A_kl| − g_lk |A_lk| with
// g_lk = −g_kl (a conservative flux), i.e. g_kl (|A_kl| + |A_lk|): the
// gather and the scatter form both give the mean of the two gradients,
//   |A_kl| = (|∇ζ^{ε_k}(r)| + |∇ζ^{ε_l}(r)|)/2,
// so they are one scheme (the same bits); both names are accepted.
#pragma once

#include <string>
#include <vector>

#include "lib/method/box.hpp"
#include "lib/method/kernel.hpp"

namespace sphconv {

// ω_d, the volume of the unit ball in d dimensions (n_sph, the rule above).
double unit_ball_volume(int dim);

enum class Smoothing { fixed, symmetric, gather, scatter };

Smoothing smoothing_from_name(const std::string& name);  // throws std::invalid_argument
std::string smoothing_name(Smoothing s);

enum class SmoothingRule { neighbours, weights };
SmoothingRule smoothing_rule_from_name(const std::string& name);  // throws std::invalid_argument
std::string smoothing_rule_name(SmoothingRule r);

// ε_0 = (n_sph w̄/ω_d)^{1/d}.
template <int dim>
double reference_smoothing_length(const std::vector<double>& w, double n_sph);

// ε_k by the rule above (x in the box: the neighbours rule searches within
// b ε_0, by the minimum image on periodic axes); returns how many were
// clamped by the bound.
template <int dim>
std::size_t smoothing_lengths(SmoothingRule rule, const PeriodicBox<dim>& box, const std::vector<Vec<dim>>& x,
                              const std::vector<double>& w, double n_sph, double bound, std::vector<double>& eps);

// |∇ζ^ε(r)| with the arithmetic of Kernel<dim>(kind, ε).gradient_norm(r)
// (sigma = kernel_normalisation(kind, dim)): a constant ε_k gives the fixed
// scheme's bits.
template <int dim>
[[gnu::always_inline]] inline double gradient_norm_at(KernelKind kind, double sigma, double eps, double r) {
  double p = 1.0;
  for (int i = 0; i < dim; ++i) p *= eps;
  const double scale = sigma / p;
  const double gradient_scale = -scale / eps;
  return gradient_scale * kernel_profile_derivative(kind, dim, r * (1.0 / eps));
}

// The support of a pair: |A_kl| > 0 only for r below it.
inline double pair_support(Smoothing s, double eps_k, double eps_l) {
  return s == Smoothing::symmetric ? 0.5 * (eps_k + eps_l) : std::max(eps_k, eps_l);
}

// |A_kl| of the variable forms (not fixed).
template <int dim>
inline double pair_gradient_norm(Smoothing s, KernelKind kind, double sigma, double eps_k, double eps_l, double r) {
  if (s == Smoothing::symmetric) return gradient_norm_at<dim>(kind, sigma, 0.5 * (eps_k + eps_l), r);
  return 0.5 * (gradient_norm_at<dim>(kind, sigma, eps_k, r) + gradient_norm_at<dim>(kind, sigma, eps_l, r));
}

}  // namespace sphconv
