// u(x, t) = u0(x − V t), optionally wrapped into a periodic box: the exact
// solution of linear advection u_t + div(V u) = 0 (F = V u) and, with V = 0,
// of nothing at all.
#pragma once

#include <cmath>
#include <memory>
#include <optional>

#include "reference/period_budget.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {

template <int dim>
class Translated final : public Field<dim> {
 public:
  Translated(std::shared_ptr<const Field<dim>> u0, const Point<dim>& V,
             std::optional<Box<dim>> periodic_box)
      : u0_(std::move(u0)), V_(V), box_(periodic_box) {}

  double operator()(const Point<dim>& x, double t) const override {
    Point<dim> y;
    for (int i = 0; i < dim; ++i) y[i] = wrap(i, x[i] - V_[i] * t);
    return (*u0_)(y, 0.0);
  }

  // On the line, the section splits of u0 on the foot cell (curved
  // discontinuities add their tangency points there); in a periodic box the
  // default (corner lines) plus the seams, which breaks() lists.
  std::vector<double> section_breaks(const Point<dim>& x0, int axis,
                                     const Box<dim>& cell,
                                     double t) const override {
    if (box_) return Field<dim>::section_breaks(x0, axis, cell, t);
    Point<dim> y = x0;
    Box<dim> c = cell;
    for (int i = 0; i < dim; ++i) {
      y[i] -= V_[i] * t;
      c.lo[i] -= V_[i] * t;
      c.hi[i] -= V_[i] * t;
    }
    auto out = u0_->section_breaks(y, axis, c, 0.0);
    for (double& v : out) v += V_[axis] * t;
    return out;
  }

  // Lines, arcs and radii: those of u0 about the foot point (on the line
  // only; in a periodic box the defaults).
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d,
                                  double a, double b, double t) const override {
    if (box_) return Field<dim>::line_breaks(p, d, a, b, t);
    return u0_->line_breaks(foot(p, t), d, a, b, 0.0);
  }
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a,
                                 double b, double t) const override {
    if (box_) return {};
    return u0_->arc_breaks(foot(c, t), r, a, b, 0.0);
  }
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1,
                                    double t) const override {
    if (box_) return {};
    return u0_->radial_breaks(foot(c, t), r0, r1, 0.0);
  }

  // Breaks of u0 on the foot line, cut at the periodic seams (which are
  // listed too: u0 need not be periodic-continuous).
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a,
                             double b, double t) const override {
    Point<dim> y;
    for (int i = 0; i < dim; ++i) y[i] = wrap(i, x0[i] - V_[i] * t);
    const double sh = V_[axis] * t;  // foot coordinate = s − sh
    std::vector<double> out;
    if (!box_) {
      for (double r : u0_->breaks(y, axis, a - sh, b - sh, 0.0))
        out.push_back(r + sh);
      return clip_sorted(out, a, b);
    }
    const double lo = box_->lo[axis], L = box_->hi[axis] - lo;
    const double k0 = std::floor((a - sh - lo) / L);
    const double k1 = std::floor((b - sh - lo) / L);
    check_period_budget(k0, k1, "periodic images (V t = " + std::to_string(sh) + ")");
    for (double k = k0; k <= k1; k += 1.0) {
      const double off = sh + k * L;  // s = foot + off on this period
      out.push_back(lo + off);
      for (double r : u0_->breaks(y, axis, lo, lo + L, 0.0))
        out.push_back(r + off);
    }
    return clip_sorted(out, a, b);
  }

 private:
  Point<dim> foot(Point<dim> x, double t) const {
    for (int i = 0; i < dim; ++i) x[i] -= V_[i] * t;
    return x;
  }
  double wrap(int i, double v) const {
    if (!box_) return v;
    const double lo = box_->lo[i], L = box_->hi[i] - lo;
    double r = std::fmod(v - lo, L);
    if (r < 0) r += L;
    return lo + r;
  }
  std::shared_ptr<const Field<dim>> u0_;
  Point<dim> V_;
  std::optional<Box<dim>> box_;
};

}  // namespace sphconv::reference
