#include "reference/slotted_disc.hpp"

#include <cmath>

#include "reference/angles.hpp"
#include "reference/profile.hpp"

#include <algorithm>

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
  d.angle_ = angle, d.cos_ = std::cos(angle), d.sin_ = std::sin(angle), d.pivot_ = pivot;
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

double SlottedDisc::wall_bottom() const {
  return c_[1] - std::sqrt(std::max(0.0, R_ * R_ - half_w_ * half_w_));
}

// The boundary of the body-frame region: the circle, the slot's two walls
// (inside the disc) and its top.  A crossing where the value does not change
// would be a harmless extra split.
std::vector<double> SlottedDisc::body_line(const Point<2>& p, double d0,
                                           double d1) const {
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
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_}) {  // walls x = wx
    if (d0 == 0.0) continue;
    const double s = (wx - p[0]) / d0, y = p[1] + s * d1;
    if (y > wall_bottom() && y < top_) out.push_back(s);
  }
  if (d1 != 0.0) {  // top y = top_
    const double s = (top_ - p[1]) / d1, x = p[0] + s * d0;
    if (std::abs(x - c_[0]) < half_w_) out.push_back(s);
  }
  return out;
}

std::vector<double> SlottedDisc::line_breaks(const Point<2>& p, const Point<2>& d,
                                             double a, double b, double) const {
  const Point<2> pb = to_body(p);
  // Directions rotate by −angle.
  const double d0 = cos_ * d[0] + sin_ * d[1], d1 = -sin_ * d[0] + cos_ * d[1];
  return clip_sorted(body_line(pb, d0, d1), a, b);
}

std::vector<double> SlottedDisc::breaks(const Point<2>& x0, int axis, double a,
                                        double b, double t) const {
  return axis_breaks_from_lines<2>(*this, x0, axis, a, b, t);
}

// The circle about c of radius r, in the body frame (rotations keep circles;
// body angles are world angles minus the rotation angle).
std::vector<double> SlottedDisc::arc_breaks(const Point<2>& c, double r, double a,
                                            double b, double) const {
  const Point<2> q = to_body(c);
  std::vector<double> body;  // body-frame angles
  const double dx = c_[0] - q[0], dy = c_[1] - q[1], dist = std::hypot(dx, dy);
  if (dist > std::abs(R_ - r) && dist < R_ + r) {  // circle–circle
    const double al = std::acos(std::clamp((r * r + dist * dist - R_ * R_) / (2 * r * dist), -1.0, 1.0));
    const double psi = std::atan2(dy, dx);
    body.push_back(psi + al);
    body.push_back(psi - al);
  }
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_}) {  // walls
    const double h2 = r * r - (wx - q[0]) * (wx - q[0]);
    if (h2 <= 0) continue;
    for (double y : {q[1] - std::sqrt(h2), q[1] + std::sqrt(h2)})
      if (y > wall_bottom() && y < top_) body.push_back(std::atan2(y - q[1], wx - q[0]));
  }
  const double h2 = r * r - (top_ - q[1]) * (top_ - q[1]);  // top
  if (h2 > 0)
    for (double x : {q[0] - std::sqrt(h2), q[0] + std::sqrt(h2)})
      if (std::abs(x - c_[0]) < half_w_) body.push_back(std::atan2(top_ - q[1], x - q[0]));
  std::vector<double> out;
  for (double th : body) push_angle(th + angle_, a, b, out);
  return clip_sorted(out, a, b);
}

// Tangency radii of the circle (|d ± R|) and of the slot's sides (the
// distance to a side where its foot lies on it), and the corners' distances.
std::vector<double> SlottedDisc::radial_breaks(const Point<2>& c, double r0, double r1,
                                               double) const {
  const Point<2> q = to_body(c);
  const double dist = std::hypot(c_[0] - q[0], c_[1] - q[1]);
  std::vector<double> out = {std::abs(dist - R_), dist + R_};
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_}) {
    if (q[1] > wall_bottom() && q[1] < top_) out.push_back(std::abs(wx - q[0]));
    for (double wy : {wall_bottom(), top_}) out.push_back(std::hypot(wx - q[0], wy - q[1]));
  }
  if (std::abs(q[0] - c_[0]) < half_w_) out.push_back(std::abs(top_ - q[1]));
  return clip_sorted(out, r0, r1);
}

std::vector<double> SlottedDisc::section_breaks(const Point<2>& x0, int axis,
                                                const Box<2>& cell,
                                                double t) const {
  auto out = Field<2>::section_breaks(x0, axis, cell, t);
  const Point<2> c = from_body(c_);
  out.push_back(c[axis] - R_);  // tangency of the circle to the section
  out.push_back(c[axis] + R_);
  for (double wx : {c_[0] - half_w_, c_[0] + half_w_})
    for (double wy : {wall_bottom(), top_}) out.push_back(from_body({wx, wy})[axis]);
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
