// Zalesak's slotted disc (2D): the rotation test's discontinuous data, with
// curved and flat discontinuities and corners.
#pragma once

#include <memory>

#include "reference/field.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {

class SlottedDisc final : public Field<2> {
 public:
  SlottedDisc(Point<2> center, double radius, double slot_width,
              double slot_depth, double inside, double outside);
  double operator()(const Point<2>& x, double t) const override;
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override;
  // Adds the circle's tangency points and the slot's corners, where the
  // section integral is singular or kinked although no corner line sees it.
  std::vector<double> section_breaks(const Point<2>& x0, int axis,
                                     const Box<2>& cell,
                                     double t) const override;

 private:
  bool in_slot(const Point<2>& x) const;
  Point<2> c_;
  double R_, half_w_, top_, in_, out_;
};

std::unique_ptr<Field<2>> make_slotted_disc(const ParamReader& r);

}  // namespace sphconv::reference
