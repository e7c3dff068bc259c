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

bool SlottedDisc::in_slot(const Point<2>& x) const {
  return std::abs(x[0] - c_[0]) < half_w_ && x[1] < top_;
}

double SlottedDisc::operator()(const Point<2>& x, double) const {
  const double dx = x[0] - c_[0], dy = x[1] - c_[1];
  return dx * dx + dy * dy < R_ * R_ && !in_slot(x) ? in_ : out_;
}

std::vector<double> SlottedDisc::breaks(const Point<2>& x0, int axis, double a,
                                        double b, double) const {
  const int other = 1 - axis;
  const double q = x0[other] - c_[other];
  std::vector<double> out;
  if (std::abs(q) < R_) {
    const double h = std::sqrt(R_ * R_ - q * q);
    out = {c_[axis] - h, c_[axis] + h};
  }
  if (axis == 0 && x0[1] < top_)
    out.insert(out.end(), {c_[0] - half_w_, c_[0] + half_w_});
  if (axis == 1 && std::abs(x0[0] - c_[0]) < half_w_) out.push_back(top_);
  return clip_sorted(out, a, b);
}

std::vector<double> SlottedDisc::section_breaks(const Point<2>& x0, int axis,
                                                const Box<2>& cell,
                                                double t) const {
  auto out = Field<2>::section_breaks(x0, axis, cell, t);
  out.push_back(c_[axis] - R_);
  out.push_back(c_[axis] + R_);
  if (axis == 0) {
    out.push_back(c_[0] - half_w_);
    out.push_back(c_[0] + half_w_);
  } else {
    out.push_back(top_);
    const double h = std::sqrt(std::max(0.0, R_ * R_ - half_w_ * half_w_));
    out.push_back(c_[1] - h);  // where the slot's walls meet the circle
  }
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
