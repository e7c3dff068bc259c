// Source terms S(u, x, t) of (1).  A scene without a source builds none, and
// the stepper then skips the source term altogether.
#pragma once

#include <functional>

#include "lib/method/vector.hpp"

namespace sphconv {

// Every source here is affine in u with a constant slope ∂S/∂u: then
// S(0, x, t) = S(u, x, t) − slope u, and sup_{|u| ≤ M} |S| = |S(0)| + |slope| M
// is known from one evaluation (the solver's admissible bound uses it).
template <int dim>
class Source {
 public:
  virtual ~Source() = default;
  virtual double operator()(double u, const Vec<dim>& x, double t) const = 0;
  virtual double slope() const = 0;  // ∂S/∂u
};

// S = −λ u + s0: linear relaxation with a constant production.
template <int dim>
class LinearSource final : public Source<dim> {
 public:
  LinearSource(double rate, double production) : rate_(rate), production_(production) {}
  double operator()(double u, const Vec<dim>&, double) const override {
    return -rate_ * u + production_;
  }
  double slope() const override { return -rate_; }

 private:
  double rate_, production_;
};

// S given by a function, affine in u with the given slope (the manufactured
// source of reference/, slope −λ).
template <int dim>
class FunctionSource final : public Source<dim> {
 public:
  using Function = std::function<double(double, const Vec<dim>&, double)>;
  FunctionSource(Function f, double slope) : f_(std::move(f)), slope_(slope) {}
  double operator()(double u, const Vec<dim>& x, double t) const override { return f_(u, x, t); }
  double slope() const override { return slope_; }

 private:
  Function f_;
  double slope_;
};

}  // namespace sphconv
