// Source terms S(u, x, t) of (1).  A scene without a source builds none, and
// the stepper then skips the source term altogether.
#pragma once

#include <functional>

#include "lib/vector.hpp"

namespace sphconv {

template <int dim>
class Source {
 public:
  virtual ~Source() = default;
  virtual double operator()(double u, const Vec<dim>& x, double t) const = 0;
};

// S = −λ u + s0: linear relaxation with a constant production.
template <int dim>
class LinearSource final : public Source<dim> {
 public:
  LinearSource(double rate, double production) : rate_(rate), production_(production) {}
  double operator()(double u, const Vec<dim>&, double) const override {
    return -rate_ * u + production_;
  }

 private:
  double rate_, production_;
};

// S given by a function (the manufactured source of reference/).
template <int dim>
class FunctionSource final : public Source<dim> {
 public:
  using Function = std::function<double(double, const Vec<dim>&, double)>;
  explicit FunctionSource(Function f) : f_(std::move(f)) {}
  double operator()(double u, const Vec<dim>& x, double t) const override { return f_(u, x, t); }

 private:
  Function f_;
};

}  // namespace sphconv
