#include "reference/slotted_disc.hpp"

#include <cmath>

#include "reference/profile.hpp"

namespace sphconv::reference {

SlottedDisc::SlottedDisc(Point<2> center, double radius, double slot_width,
                         double slot_depth, double inside, double outside)
    : c_(center),
      R_(radius),
      half_w_(0.5 * slot_width),
      top_(center[1] - radius + slot_depth),
      in_(inside),
      out_(outside) {}

SlottedDisc SlottedDisc::rotated(double angle, Point<2> pivot) const {
  SlottedDisc d = *this;
  // Compose with the existing rotation (only used from the unrotated disc).
  d.cos_ = std::cos(angle), d.sin_ = std::sin(angle), d.pivot_ = pivot;
  return d;
}

Point<2> SlottedDisc::to_body(const Point<2>& x) const {
  const double dx = x[0] - pivot_[0], dy = x[1] - pivot_[1];
  return {pivot_[0] + cos_ * dx + sin_ * dy, pivot_[1] - sin_ * dx + cos_ * dy};
}

Point<2> SlottedDisc::from_body(const Point<2>& y) const {
  const double dx = y[0] - pivot_[0], dy = y[1] - pivot_[1];
  return {pivot_[0] + cos_ * dx - sin_ * dy, pivot_[1] + sin_ * dx + cos_ * dy};
}

bool SlottedDisc::inside_body(const Point<2>& y) const {
  const double dx = y[0] - c_[0], dy = y[1] - c_[1];
  const bool slot = std::abs(dx) < half_w_ && y[1] < top_;
  return dx * dx + dy * dy < R_ * R_ && !slot;
}

double SlottedDisc::operator()(const Point<2>& x, double) const {
  return inside_body(to_body(x)) ? in_ : out_;
}

// The line x0 + s e_axis in the body frame is p + s d; its crossings with the
// circle and with the slot's three sides (the walls inside the disc and the
// top) are the breaks.  Crossings where the value does not change (a wall
// below the disc) would be harmless extra splits, but the walls are clipped
// to the disc anyway.
std::vector<double> SlottedDisc::breaks(const Point<2>& x0, int axis, double a,
                                        double b, double) const {
  Point<2> start = x0;
  start[axis] = 0.0;
  Point<2> e{};
  e[axis] = 1.0;
  const Point<2> p = to_body(start);
  const Point<2> q = to_body({start[0] + e[0], start[1] + e[1]});
  const double d0 = q[0] - p[0], d1 = q[1] - p[1];
  std::vector<double> out;
  // Circle: |p + s d − c|² = R², |d| = 1.
  const double px = p[0] - c_[0], py = p[1] - c_[1];
  const double B = px * d0 + py * d1, C = px * px + py * py - R_ * R_;
  const double disc = B * B - C;
  if (disc > 0) {
    const double r = std::sqrt(disc);
    out.push_back(-B - r);
    out.push_back(-B + r);
  }
  const double wall_bottom = c_[1] - std::sqrt(std::max(0.0, R_ * R_ - half_w_ * half_w_));
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_}) {  // walls x = wx
    if (d0 == 0.0) continue;
    const double s = (wx - p[0]) / d0, y = p[1] + s * d1;
    if (y > wall_bottom && y < top_) out.push_back(s);
  }
  if (d1 != 0.0) {  // top y = top_
    const double s = (top_ - p[1]) / d1, x = p[0] + s * d0;
    if (std::abs(x - c_[0]) < half_w_) out.push_back(s);
  }
  return clip_sorted(out, a, b);
}

std::vector<double> SlottedDisc::section_breaks(const Point<2>& x0, int axis,
                                                const Box<2>& cell,
                                                double t) const {
  auto out = Field<2>::section_breaks(x0, axis, cell, t);
  const Point<2> c = from_body(c_);
  out.push_back(c[axis] - R_);  // tangency of the circle to the section
  out.push_back(c[axis] + R_);
  const double wall_bottom = c_[1] - std::sqrt(std::max(0.0, R_ * R_ - half_w_ * half_w_));
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_})
    for (double wy : {wall_bottom, top_}) out.push_back(from_body({wx, wy})[axis]);
  return out;
}

std::unique_ptr<Field<2>> make_slotted_disc(const ParamReader& r) {
  const auto c = r.point<2>("center", {0.0, 0.5});
  const double R = r.positive("radius", 0.3);
  const double w = r.positive("slot_width", 0.1);
  const double d = r.positive("slot_depth", 0.5);
  if (!(w < 2 * R)) throw ParameterError("slot_width", "< 2 radius");
  if (!(d < 2 * R)) throw ParameterError("slot_depth", "< 2 radius");
  return std::make_unique<SlottedDisc>(c, R, w, d, r.number("inside", 1.0),
                                       r.number("outside", 0.0));
}

}  // namespace sphconv::reference
