// A piecewise-smooth function of (x, t) whose discontinuities are known exactly.
//
// This is the yardstick the studies measure lib/ against, so reference/ depends
// on nothing in lib/: a defect in the scheme cannot hide in its own reference.
#pragma once

#include <array>
#include <vector>

namespace sphconv::reference {

template <int dim>
using Point = std::array<double, dim>;

// The axis-aligned cell [lo, hi] (an interval in 1D, a box in 2D and 3D).
template <int dim>
struct Box {
  Point<dim> lo{};
  Point<dim> hi{};
};

template <int dim>
class Field {
 public:
  virtual ~Field() = default;

  virtual double operator()(const Point<dim>& x, double t) const = 0;

  // The parameters s in the open interval (a, b), sorted, at which the
  // restriction s -> u(x0 + s e_axis, t) is discontinuous or has a kink (the
  // points where quadrature must split).  x0[axis] is ignored.  A smooth field
  // returns none.
  virtual std::vector<double> breaks(const Point<dim>& x0, int axis, double a,
                                     double b, double t) const {
    (void)x0, (void)axis, (void)a, (void)b, (void)t;
    return {};
  }
};

}  // namespace sphconv::reference
