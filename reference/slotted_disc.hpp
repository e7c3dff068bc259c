// Zalesak's slotted disc (2D), optionally rotated by an angle about a pivot:
// the rotation test's discontinuous data, with curved and flat
// discontinuities and corners.
#pragma once

#include <memory>

#include "reference/field.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {

class SlottedDisc final : public Field<2> {
 public:
  SlottedDisc(Point<2> center, double radius, double slot_width,
              double slot_depth, double inside, double outside);
  // The same disc rotated by `angle` (counter-clockwise) about `pivot`.
  SlottedDisc rotated(double angle, Point<2> pivot) const;

  double operator()(const Point<2>& x, double t) const override;
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override;
  // Adds the circle's tangency points and the slot's corners, where the
  // section integral is singular or kinked although no corner line sees it.
  std::vector<double> section_breaks(const Point<2>& x0, int axis,
                                     const Box<2>& cell,
                                     double t) const override;
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d,
                                  double a, double b, double t) const override;
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a,
                                 double b, double t) const override;
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override;

 private:
  Point<2> to_body(const Point<2>& x) const;     // undo the rotation
  Point<2> from_body(const Point<2>& y) const;   // apply it
  bool inside_body(const Point<2>& y) const;
  // Crossings of the body-frame line p + s d with the disc's boundary.
  std::vector<double> body_line(const Point<2>& p, double d0, double d1) const;
  double wall_bottom() const;
  Point<2> c_;
  double R_, half_w_, top_, in_, out_;
  double angle_ = 0.0, cos_ = 1.0, sin_ = 0.0;
  Point<2> pivot_{};
};

std::unique_ptr<Field<2>> make_slotted_disc(const ParamReader& r);

}  // namespace sphconv::reference
