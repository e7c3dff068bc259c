#include "reference/quadrants.hpp"

#include <cmath>

#include "reference/angles.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {

double QuadrantsField::operator()(const Point<2>& x, double) const {
  const bool east = x[0] >= q_.center[0], north = x[1] >= q_.center[1];
  return north ? (east ? q_.ne : q_.nw) : (east ? q_.se : q_.sw);
}

std::vector<double> QuadrantsField::breaks(const Point<2>&, int axis, double a,
                                           double b, double) const {
  // Along either axis the only jump is the line of that axis' coordinate.
  return clip_sorted({q_.center[axis]}, a, b);
}

std::vector<double> QuadrantsField::line_breaks(const Point<2>& p, const Point<2>& d,
                                                double a, double b, double) const {
  std::vector<double> out;
  for (int axis = 0; axis < 2; ++axis)
    if (d[axis] != 0.0) out.push_back((q_.center[axis] - p[axis]) / d[axis]);
  return clip_sorted(out, a, b);
}

std::vector<double> QuadrantsField::arc_breaks(const Point<2>& c, double r, double a,
                                               double b, double) const {
  std::vector<double> out;
  if (!(r > 0.0)) return out;
  // c0 + r cos θ = cx and c1 + r sin θ = cy.
  const double qx = (q_.center[0] - c[0]) / r, qy = (q_.center[1] - c[1]) / r;
  if (std::abs(qx) <= 1.0) {
    const double al = std::acos(qx);
    push_angle(al, a, b, out);
    push_angle(-al, a, b, out);
  }
  if (std::abs(qy) <= 1.0) {
    const double al = std::asin(qy);
    push_angle(al, a, b, out);
    push_angle(std::numbers::pi - al, a, b, out);
  }
  return clip_sorted(out, a, b);
}

std::vector<double> QuadrantsField::radial_breaks(const Point<2>& c, double r0,
                                                  double r1, double) const {
  const double dx = q_.center[0] - c[0], dy = q_.center[1] - c[1];
  return clip_sorted({std::abs(dx), std::abs(dy), std::hypot(dx, dy)}, r0, r1);
}

QuadrantStates read_quadrants(const ParamReader& r) {
  QuadrantStates q;
  q.ne = r.number("ne"), q.nw = r.number("nw"), q.sw = r.number("sw"), q.se = r.number("se");
  if (!r.has("center")) throw ParameterError("center", "the point [cx, cy] where the quadrants meet");
  q.center = r.point<2>("center", Point<2>{});
  return q;
}

}  // namespace sphconv::reference
