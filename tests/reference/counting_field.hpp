// A Field that forwards everything to another and counts its point
// evaluations: the deterministic measure of quadrature cost the cost tests
// bound (run times would depend on the machine and its load).
#pragma once

#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference::test_support {

template <int dim>
class Counting final : public Field<dim> {
 public:
  explicit Counting(const Field<dim>& u) : u_(u) {}
  double operator()(const Point<dim>& x, double t) const override {
    ++count;
    return u_(x, t);
  }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b,
                             double t) const override {
    return u_.breaks(x0, axis, a, b, t);
  }
  std::vector<double> section_breaks(const Point<dim>& x0, int axis,
                                     const Box<dim>& cell, double t) const override {
    return u_.section_breaks(x0, axis, cell, t);
  }
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d, double a,
                                  double b, double t) const override {
    return u_.line_breaks(p, d, a, b, t);
  }
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a, double b,
                                 double t) const override {
    return u_.arc_breaks(c, r, a, b, t);
  }
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1,
                                    double t) const override {
    return u_.radial_breaks(c, r0, r1, t);
  }
  mutable long count = 0;

 private:
  const Field<dim>& u_;
};

}  // namespace sphconv::reference::test_support
