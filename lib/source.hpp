// Source terms S(u, x, t) of (1).  A scene without a source builds none, and
// the stepper then skips the source term altogether.
#pragma once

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

}  // namespace sphconv
