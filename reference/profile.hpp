// One-dimensional piecewise-smooth profiles ξ -> P(ξ, t), and the plane waves
// u(x, t) = P(w·x − c, t) built from them.  Plane waves are how 1D solutions
// (Riemann problems, Lax–Oleinik, linear advection of 1D data) serve 2D and 3D:
// data depending on n·x reduce to 1D with flux n·F (issue 3).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/angles.hpp"
#include "reference/period_budget.hpp"
#include "reference/field.hpp"

namespace sphconv::reference {

class Profile {
 public:
  virtual ~Profile() = default;
  virtual double value(double xi, double t) const = 0;
  // The ξ in the open interval (a, b), sorted, where P(·, t) jumps or has a
  // kink.
  virtual std::vector<double> breaks(double a, double b, double t) const {
    (void)a, (void)b, (void)t;
    return {};
  }
  // Field::prepare for a profile.
  virtual void prepare(double t) const { (void)t; }
};

// Keeps the points of v inside the open interval (a, b), sorted and unique.
inline std::vector<double> clip_sorted(std::vector<double> v, double a,
                                       double b) {
  v.erase(std::remove_if(v.begin(), v.end(),
                         [&](double s) { return !(s > a && s < b); }),
          v.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// The periodic extension of a profile given on one period [p0, p0 + L).  The
// seams p0 + kL are listed as breaks (harmless when the data is continuous
// there, necessary when it is not).
class PeriodicProfile final : public Profile {
 public:
  PeriodicProfile(std::shared_ptr<const Profile> base, double p0, double L)
      : base_(std::move(base)), p0_(p0), L_(L) {}
  double value(double xi, double t) const override {
    return base_->value(wrap(xi), t);
  }
  std::vector<double> breaks(double a, double b, double t) const override {
    std::vector<double> out;
    const double k0 = std::floor((a - p0_) / L_), k1 = std::floor((b - p0_) / L_);
    check_period_budget(k0, k1, "a periodic profile (period " + std::to_string(L_) + ")");
    for (double k = k0; k <= k1; k += 1.0) {
      const double s = p0_ + k * L_;
      out.push_back(s);
      for (double r : base_->breaks(p0_, p0_ + L_, t)) out.push_back(r + k * L_);
    }
    return clip_sorted(out, a, b);
  }
  void prepare(double t) const override { base_->prepare(t); }
  double period() const { return L_; }
  double origin() const { return p0_; }
  const Profile& base() const { return *base_; }
  double wrap(double xi) const {
    double r = std::fmod(xi - p0_, L_);
    if (r < 0) r += L_;
    return p0_ + r;
  }

 private:
  std::shared_ptr<const Profile> base_;
  double p0_, L_;
};

// u(x, t) = P(w·x − c, t).
template <int dim>
class PlaneWave final : public Field<dim> {
 public:
  PlaneWave(std::shared_ptr<const Profile> p, const Point<dim>& w, double c)
      : p_(std::move(p)), w_(w), c_(c) {}
  double operator()(const Point<dim>& x, double t) const override {
    return p_->value(xi(x), t);
  }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a,
                             double b, double t) const override {
    const double wa = w_[axis];
    if (wa == 0.0) return {};
    Point<dim> y = x0;
    y[axis] = 0.0;
    const double base = xi(y);
    const double xa = base + wa * a, xb = base + wa * b;
    std::vector<double> out;
    for (double r : p_->breaks(std::min(xa, xb), std::max(xa, xb), t))
      out.push_back((r - base) / wa);
    return clip_sorted(out, a, b);
  }
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d,
                                  double a, double b, double t) const override {
    double slope = 0.0;
    for (int i = 0; i < dim; ++i) slope += w_[i] * d[i];
    if (slope == 0.0) return {};
    const double base = xi(p), xa = base + slope * a, xb = base + slope * b;
    std::vector<double> out;
    for (double r : p_->breaks(std::min(xa, xb), std::max(xa, xb), t))
      out.push_back((r - base) / slope);
    return clip_sorted(out, a, b);
  }
  // On the arc, ξ(θ) = ξ(c) + r A cos(θ − φ), A = |(w0, w1)|: each profile
  // break ξ_j is crossed at θ = φ ± acos((ξ_j − ξ(c)) / (r A)).
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a,
                                 double b, double t) const override {
    if constexpr (dim < 2) {
      return {};
    } else {
      const double A = std::hypot(w_[0], w_[1]), phi = std::atan2(w_[1], w_[0]);
      if (A == 0.0 || r <= 0.0) return {};
      const double xc = xi(c);
      std::vector<double> out;
      for (double r_j : p_->breaks(xc - r * A, xc + r * A, t)) {
        const double al = std::acos(std::clamp((r_j - xc) / (r * A), -1.0, 1.0));
        push_angle(phi + al, a, b, out);
        push_angle(phi - al, a, b, out);
      }
      return clip_sorted(out, a, b);
    }
  }
  // Tangency radii |ξ_j − ξ(c)| / A.
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1,
                                    double t) const override {
    if constexpr (dim < 2) {
      return {};
    } else {
      const double A = std::hypot(w_[0], w_[1]);
      if (A == 0.0) return {};
      const double xc = xi(c);
      std::vector<double> out;
      for (double r_j : p_->breaks(xc - r1 * A, xc + r1 * A, t))
        out.push_back(std::abs(r_j - xc) / A);
      return clip_sorted(out, r0, r1);
    }
  }
  void prepare(double t) const override { p_->prepare(t); }
  double xi(const Point<dim>& x) const {
    double s = -c_;
    for (int i = 0; i < dim; ++i) s += w_[i] * x[i];
    return s;
  }
  const Profile& profile() const { return *p_; }
  std::shared_ptr<const Profile> profile_ptr() const { return p_; }
  const Point<dim>& w() const { return w_; }
  double shift() const { return c_; }

 private:
  std::shared_ptr<const Profile> p_;
  Point<dim> w_;
  double c_;
};

}  // namespace sphconv::reference
