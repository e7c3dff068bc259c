// The built-in initial data as fields: profiles of plane waves (sine, step,
// square wave) and the fields that are not plane waves (constant, Gaussian).
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "reference/box_integral.hpp"
#include "reference/profile.hpp"
#include "reference/tensor_values.hpp"

namespace sphconv::reference {

// offset + amplitude sin(2π ξ): ξ carries the wavenumber and period.
class SineProfile final : public Profile {
 public:
  SineProfile(double amplitude, double offset) : A_(amplitude), c_(offset) {}
  double value(double xi, double) const override {
    return c_ + A_ * std::sin(2.0 * std::numbers::pi * xi);
  }
  double amplitude() const { return A_; }
  double offset() const { return c_; }

 private:
  double A_, c_;
};

// u_left for ξ < 0, u_right for ξ >= 0.
class StepProfile final : public Profile {
 public:
  StepProfile(double left, double right) : l_(left), r_(right) {}
  double value(double xi, double) const override { return xi < 0 ? l_ : r_; }
  std::vector<double> breaks(double a, double b, double) const override {
    return clip_sorted({0.0}, a, b);
  }
  double left() const { return l_; }
  double right() const { return r_; }

 private:
  double l_, r_;
};

// high on [start, end), low elsewhere: one period of the square wave.
class IndicatorProfile final : public Profile {
 public:
  IndicatorProfile(double start, double end, double low, double high)
      : s_(start), e_(end), lo_(low), hi_(high) {}
  double value(double xi, double) const override {
    return xi >= s_ && xi < e_ ? hi_ : lo_;
  }
  std::vector<double> breaks(double a, double b, double) const override {
    return clip_sorted({s_, e_}, a, b);
  }

 private:
  double s_, e_, lo_, hi_;
};

// values[i] on (points[i−1], points[i]) (points sorted; values has one more
// entry), the value to the right at a point.
class PiecewiseConstantProfile final : public Profile {
 public:
  PiecewiseConstantProfile(std::vector<double> points, std::vector<double> values)
      : x_(std::move(points)), v_(std::move(values)) {}
  double value(double xi, double) const override {
    return v_[std::upper_bound(x_.begin(), x_.end(), xi) - x_.begin()];
  }
  std::vector<double> breaks(double a, double b, double) const override {
    return clip_sorted(x_, a, b);
  }

 private:
  std::vector<double> x_, v_;
};

template <int dim>
class ConstantField final : public Field<dim> {
 public:
  explicit ConstantField(double v) : v_(v) {}
  double operator()(const Point<dim>&, double) const override { return v_; }

 private:
  double v_;
};

// base + amplitude exp(−|x − center|² / width²): smooth, no breaks.
template <int dim>
class GaussianField final : public Field<dim>, public BoxIntegral<dim>, public TensorValues<dim> {
 public:
  GaussianField(const Point<dim>& c, double width, double amplitude,
                double base)
      : c_(c), w_(width), A_(amplitude), b_(base) {}
  const Point<dim>& center() const { return c_; }
  double width() const { return w_; }
  double amplitude() const { return A_; }
  double base() const { return b_; }
  double operator()(const Point<dim>& x, double) const override {
    double r2 = 0.0;
    for (int i = 0; i < dim; ++i) r2 += (x[i] - c_[i]) * (x[i] - c_[i]);
    return b_ + A_ * std::exp(-r2 / (w_ * w_));
  }
  // b |B| + A Π_i ∫_{lo_i}^{hi_i} exp(−(x − c_i)²/w²) dx, each factor
  // (√π w / 2)(erf β − erf α) with α, β the ends over w; taken as a
  // difference of erfc on the side of c where both ends lie, so that a cell
  // far in the tail keeps its relative accuracy.
  std::optional<double> box_integral(const Box<dim>& cell, double) const override {
    double volume = 1.0, product = 1.0;
    for (int i = 0; i < dim; ++i) {
      const double a = (cell.lo[i] - c_[i]) / w_, b = (cell.hi[i] - c_[i]) / w_;
      const double d = a >= 0.0 ? std::erfc(a) - std::erfc(b) : b <= 0.0 ? std::erfc(-b) - std::erfc(-a)
                                                                         : std::erf(b) - std::erf(a);
      product *= 0.5 * std::sqrt(std::numbers::pi) * w_ * d;
      volume *= cell.hi[i] - cell.lo[i];
    }
    return b_ * volume + A_ * product;
  }
  // exp(−|x − c|²/w²) = Π_i exp(−(x_i − c_i)²/w²): d·m exps for m^d values.
  void tensor_values(const std::array<std::vector<double>, dim>& nodes, double,
                     std::vector<double>& f) const override {
    std::array<std::vector<double>, dim> g;
    std::size_t size = 1;
    for (int i = 0; i < dim; ++i) {
      for (double x : nodes[i]) g[i].push_back(std::exp(-(x - c_[i]) * (x - c_[i]) / (w_ * w_)));
      size *= nodes[i].size();
    }
    f.assign(size, 0.0);
    std::size_t at = 0;
    if constexpr (dim == 1) {
      for (double g0 : g[0]) f[at++] = b_ + A_ * g0;
    } else if constexpr (dim == 2) {
      for (double g0 : g[0])
        for (double g1 : g[1]) f[at++] = b_ + A_ * (g0 * g1);
    } else {
      for (double g0 : g[0])
        for (double g1 : g[1]) {
          const double g01 = g0 * g1;
          for (double g2 : g[2]) f[at++] = b_ + A_ * (g01 * g2);
        }
    }
  }

 private:
  Point<dim> c_;
  double w_, A_, b_;
};

// offset + amplitude Π_i sin(2π k_i (x_i − lo_i) / L_i): smooth, no breaks;
// genuinely multi-dimensional (no plane wave), periodic on the box of the L_i
// (for integer k_i).
template <int dim>
class SineProductField final : public Field<dim> {
 public:
  SineProductField(double amplitude, double offset, const Point<dim>& wavenumber,
                   const Point<dim>& period, const Point<dim>& lo)
      : A_(amplitude), c_(offset), k_(wavenumber), L_(period), lo_(lo) {}
  double operator()(const Point<dim>& x, double) const override {
    double v = A_;
    for (int i = 0; i < dim; ++i) v *= std::sin(2.0 * std::numbers::pi * k_[i] * (x[i] - lo_[i]) / L_[i]);
    return c_ + v;
  }
  double amplitude() const { return A_; }
  double offset() const { return c_; }

 private:
  double A_, c_;
  Point<dim> k_, L_, lo_;
};

// intercept + slope·(x − origin): smooth, no breaks.
template <int dim>
class AffineField final : public Field<dim> {
 public:
  AffineField(const Point<dim>& slope, const Point<dim>& origin, double intercept)
      : s_(slope), o_(origin), c_(intercept) {}
  double operator()(const Point<dim>& x, double) const override {
    double v = c_;
    for (int i = 0; i < dim; ++i) v += s_[i] * (x[i] - o_[i]);
    return v;
  }

 private:
  Point<dim> s_, o_;
  double c_;
};

}  // namespace sphconv::reference
