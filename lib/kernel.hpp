// SPH kernels ζ with compact support in the unit ball, ∫ζ = 1 (8), and their
// scaled forms ζ^ε(x) = ε^-d ζ(x/ε) (7): ε is the SUPPORT RADIUS.
//
// Each kernel is a radial profile w(q), q = |x|/ε ∈ [0, 1], times a
// normalisation σ_d that makes ∫_{R^d} ζ = 1; README.md lists w and σ_d.
#pragma once

#include <string>
#include <vector>

#include "lib/vector.hpp"

namespace sphconv {

enum class KernelKind { cubic_spline, quintic_spline, wendland_c2, wendland_c4 };

KernelKind kernel_from_name(const std::string& name);  // throws std::invalid_argument
std::string kernel_name(KernelKind kind);
std::vector<std::string> kernel_names();

// The unnormalised radial profile w(q) and dw/dq for q >= 0 (0 for q >= 1).
// Wendland's profiles depend on the dimension (they are positive definite in
// R^d only for the d they are built for); the splines do not.
double kernel_profile(KernelKind kind, int dim, double q);
double kernel_profile_derivative(KernelKind kind, int dim, double q);

// σ_d: ζ(x) = σ_d w(|x|) integrates to 1 over R^d.
double kernel_normalisation(KernelKind kind, int dim);

template <int dim>
class Kernel {
 public:
  Kernel(KernelKind kind, double eps)
      : kind_(kind), eps_(eps), scale_(kernel_normalisation(kind, dim) / pow_dim(eps)) {}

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
  double gradient_norm(double r) const {
    return -scale_ * kernel_profile_derivative(kind_, dim, r / eps_) / eps_;
  }

 private:
  static double pow_dim(double e) {
    double p = 1.0;
    for (int i = 0; i < dim; ++i) p *= e;
    return p;
  }
  KernelKind kind_;
  double eps_;
  double scale_;
};

}  // namespace sphconv
