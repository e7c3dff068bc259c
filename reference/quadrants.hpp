// Four-quadrant data (2D Riemann problems): four constant states meeting at a
// point, u0 = ne (x ≥ cx, y ≥ cy), nw (x < cx, y ≥ cy), sw (x < cx, y < cy),
// se (x ≥ cx, y < cy).  The jumps are the two lines x = cx and y = cy.
#pragma once

#include <memory>

#include "reference/field.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {

struct QuadrantStates {
  double ne = 0.0, nw = 0.0, sw = 0.0, se = 0.0;
  Point<2> center{};
};

class QuadrantsField final : public Field<2> {
 public:
  explicit QuadrantsField(const QuadrantStates& q) : q_(q) {}
  double operator()(const Point<2>& x, double t) const override;
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override;
  // The jump lines are flat, so the default section_breaks is exact.
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a,
                                  double b, double t) const override;
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a, double b,
                                 double t) const override;
  // Tangency radii |cx − c0|, |cy − c1| and the distance to the centre (the
  // corner of the jump set).
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override;
  const QuadrantStates& states() const { return q_; }

 private:
  QuadrantStates q_;
};

// Reads ne, nw, sw, se (required) and center (required here: the scene
// reader fills in the domain's centre when the scene gives none).
QuadrantStates read_quadrants(const ParamReader& r);

}  // namespace sphconv::reference
