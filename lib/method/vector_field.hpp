// Vector fields V(x, t): the velocity of a flux F = V f(u) and the advection
// field a of (1).  Runtime-polymorphic: they are evaluated once per pair
// (only when they change) or once per particle, never in the flux kernel.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/method/vector.hpp"

namespace sphconv {

template <int dim>
class VectorField {
 public:
  virtual ~VectorField() = default;
  virtual Vec<dim> operator()(const Vec<dim>& x, double t) const = 0;
  virtual double divergence(const Vec<dim>& x, double t) const = 0;
  virtual bool depends_on_x() const { return true; }
  virtual bool depends_on_t() const { return false; }
};

// V = c, constant.
template <int dim>
class ConstantField final : public VectorField<dim> {
 public:
  explicit ConstantField(const Vec<dim>& c) : c_(c) {}
  Vec<dim> operator()(const Vec<dim>&, double) const override { return c_; }
  double divergence(const Vec<dim>&, double) const override { return 0.0; }
  bool depends_on_x() const override { return false; }
  const Vec<dim>& value() const { return c_; }

 private:
  Vec<dim> c_;
};

// a = A sin(2π (x_0 − x0) / L) e_0: a compressible periodic flow along the
// first axis whose flow map is known in closed form (tests of (38)).
template <int dim>
class SineField final : public VectorField<dim> {
 public:
  SineField(double amplitude, double origin, double period)
      : amplitude_(amplitude), origin_(origin), period_(period) {}
  Vec<dim> operator()(const Vec<dim>& x, double) const override;
  double divergence(const Vec<dim>& x, double) const override;

 private:
  double amplitude_, origin_, period_;
};

// Rigid rotation about c at angular velocity ω: in 2D a = ω (−(y − c_y),
// x − c_x); in 3D a = ω n × (x − c) about the axis through c along the unit
// vector n (default e_z, which is the 2D field in the first two components).
// Divergence free (the matrix of x ↦ n × x is skew), and a·(x − c) = 0:
// tangent to every circle (2D) or sphere (3D) about c.  In 1D the field is 0.
template <int dim>
class RotationField final : public VectorField<dim> {
 public:
  // `axis` is used in 3D only; it must be nonzero and is normalised here.
  RotationField(double omega, const Vec<dim>& center, const Vec<3>& axis = Vec<3>::UnitZ());
  Vec<dim> operator()(const Vec<dim>& x, double) const override;
  double divergence(const Vec<dim>&, double) const override { return 0.0; }
  const Vec<3>& axis() const { return axis_; }

 private:
  double omega_;
  Vec<dim> center_;
  Vec<3> axis_;
};

// V = s (x − c)/|x − c| (0 at c): a unit field along the radius about c,
// outward for s > 0 and inward for s < 0, so that on a ball about c the
// wall is outflow (s > 0) or inflow (s < 0) everywhere.  div V =
// s (d − 1)/|x − c| away from c (singular at c, where 0 is returned).
template <int dim>
class RadialField final : public VectorField<dim> {
 public:
  RadialField(double scale, const Vec<dim>& center) : scale_(scale), center_(center) {}
  Vec<dim> operator()(const Vec<dim>& x, double) const override;
  double divergence(const Vec<dim>& x, double) const override;

 private:
  double scale_;
  Vec<dim> center_;
};

// V = s (x − c): the linear radial field (a uniform dilation for s > 0, a
// contraction for s < 0), div V = s d.
template <int dim>
class RadialLinearField final : public VectorField<dim> {
 public:
  RadialLinearField(double scale, const Vec<dim>& center) : scale_(scale), center_(center) {}
  Vec<dim> operator()(const Vec<dim>& x, double) const override { return scale_ * (x - center_); }
  double divergence(const Vec<dim>&, double) const override { return scale_ * dim; }

 private:
  double scale_;
  Vec<dim> center_;
};

// V(t) = R(ωt) V₀: a constant vector turning at angular velocity ω (2D; in
// 3D about the z axis, V₀'s z part kept).  The rotating frame of a flux
// F = R(ωt) G(u) = Σ_j R(ωt) e_j g_j(u), one such field per term.
template <int dim>
class RotatingField final : public VectorField<dim> {
 public:
  RotatingField(double omega, const Vec<dim>& v0) : omega_(omega), v0_(v0) {}
  Vec<dim> operator()(const Vec<dim>&, double t) const override;
  double divergence(const Vec<dim>&, double) const override { return 0.0; }
  bool depends_on_x() const override { return false; }
  bool depends_on_t() const override { return true; }

 private:
  double omega_;
  Vec<dim> v0_;
};

}  // namespace sphconv
