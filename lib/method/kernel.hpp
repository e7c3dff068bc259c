// SPH kernels ζ with compact support in the unit ball, ∫ζ = 1 (8), and their
// scaled forms ζ^ε(x) = ε^-d ζ(x/ε) (7): ε is the SUPPORT RADIUS.
//
// Each kernel is a radial profile w(q), q = |x|/ε ∈ [0, 1], times a
// normalisation σ_d that makes ∫_{R^d} ζ = 1; docs/scheme.md lists w and σ_d.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lib/method/vector.hpp"

namespace sphconv {

enum class KernelKind { cubic_spline, quintic_spline, wendland_c2, wendland_c4 };

KernelKind kernel_from_name(const std::string& name);  // throws std::invalid_argument
std::string kernel_name(KernelKind kind);
std::vector<std::string> kernel_names();

// The unnormalised radial profile w(q) and dw/dq for q >= 0 (0 for q >= 1).
// Wendland's profiles depend on the dimension (they are positive definite in
// R^d only for the d they are built for); the splines do not.
double kernel_profile(KernelKind kind, int dim, double q);

// dw/dq inline: the pair loops evaluate it for every pair (the switch on a
// loop-invariant kind costs a predicted branch, an out-of-line call did not).
[[gnu::always_inline]] inline double kernel_profile_derivative(KernelKind kind, int dim, double q) {
  const auto cube = [](double x) { return x * x * x; };
  const auto pow4 = [](double x) { return x * x * x * x; };
  const auto pow5 = [](double x) { return x * x * x * x * x; };
  if (q >= 1.0) return 0.0;
  switch (kind) {
    case KernelKind::cubic_spline: {
      const double s = 2.0 * q;
      const double dw_ds = s < 1.0 ? -3.0 * s + 2.25 * s * s : -0.75 * (2.0 - s) * (2.0 - s);
      return 2.0 * dw_ds;
    }
    case KernelKind::quintic_spline: {
      const double s = 3.0 * q;
      double dw_ds = -5.0 * pow4(3.0 - s);
      if (s < 2.0) dw_ds += 30.0 * pow4(2.0 - s);
      if (s < 1.0) dw_ds -= 75.0 * pow4(1.0 - s);
      return 3.0 * dw_ds;
    }
    case KernelKind::wendland_c2:
      // d/dq (1-q)^3 (1+3q) = -12 q (1-q)^2;  d/dq (1-q)^4 (1+4q) = -20 q (1-q)^3
      return dim == 1 ? -12.0 * q * (1.0 - q) * (1.0 - q) : -20.0 * q * cube(1.0 - q);
    case KernelKind::wendland_c4:
      // d/dq (1-q)^5 (1+5q+8q²) = -14 q (1+4q) (1-q)^4
      // d/dq (1-q)^6 (1+6q+35q²/3) = -(56/3) q (1+5q) (1-q)^5
      return dim == 1 ? -14.0 * q * (1.0 + 4.0 * q) * pow4(1.0 - q)
                      : -56.0 / 3.0 * q * (1.0 + 5.0 * q) * pow5(1.0 - q);
  }
  return 0.0;
}

// σ_d: ζ(x) = σ_d w(|x|) integrates to 1 over R^d.
double kernel_normalisation(KernelKind kind, int dim);

template <int dim>
class Kernel {
 public:
  Kernel(KernelKind kind, double eps)
      : kind_(kind),
        eps_(eps),
        scale_(kernel_normalisation(kind, dim) / pow_dim(eps)),
        inv_eps_(1.0 / eps),
        gradient_scale_(-scale_ / eps) {}

  KernelKind kind() const { return kind_; }
  double support_radius() const { return eps_; }

  // ζ^ε(x)
  double value(const Vec<dim>& x) const { return scale_ * kernel_profile(kind_, dim, x.norm() / eps_); }

  // ∇ζ^ε(x) = ε^-d σ_d w'(q) x / (|x| ε); zero at x = 0 (w'(0) = 0 for all profiles).
  Vec<dim> gradient(const Vec<dim>& x) const {
    const double r = x.norm();
    if (r == 0.0) return Vec<dim>::Zero();
    return (scale_ * kernel_profile_derivative(kind_, dim, r / eps_) / (eps_ * r)) * x;
  }

  // |∇ζ^ε| at distance r, the magnitude |A_kl| of the pair terms of (35).
  // out[j] = gradient_norm(r[j]): the same arithmetic, the switch on the
  // kind outside the loop so that the loop vectorises.
  [[gnu::always_inline]] void gradient_norms(const double* __restrict r, double* __restrict out, std::size_t n) const {
    const auto run = [&](KernelKind kind) {
#pragma omp simd
      for (std::size_t j = 0; j < n; ++j)
        out[j] = gradient_scale_ * kernel_profile_derivative(kind, dim, r[j] * inv_eps_);
    };
    switch (kind_) {
      case KernelKind::cubic_spline: return run(KernelKind::cubic_spline);
      case KernelKind::quintic_spline: return run(KernelKind::quintic_spline);
      case KernelKind::wendland_c2: return run(KernelKind::wendland_c2);
      case KernelKind::wendland_c4: return run(KernelKind::wendland_c4);
    }
  }
  // (Multiplications by 1/ε precomputed: the pair loops call this per pair.)
  double gradient_norm(double r) const { return gradient_scale_ * kernel_profile_derivative(kind_, dim, r * inv_eps_); }

 private:
  static double pow_dim(double e) {
    double p = 1.0;
    for (int i = 0; i < dim; ++i) p *= e;
    return p;
  }
  KernelKind kind_;
  double eps_;
  double scale_;
  double inv_eps_;
  double gradient_scale_;  // −σ_d ε^-d / ε
};

}  // namespace sphconv
