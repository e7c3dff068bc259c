// Exact kind "rotation" (2D): u_t + div(a u) = 0 with the rigid rotation
// a = ω (−(y − c_y), x − c_x) (div a = 0, a·n = 0 on any disc centred at c)
// carries the data rigidly: u(x, t) = u0(R(−ωt)(x − c) + c).  The rotation
// is the scene's: [model] advection = "rotation" with F ≡ 0 (velocity
// [0, 0]), or velocity_field = "rotation" with flux "linear" (F = V u,
// div V = 0: the same equation); ω (default 1) and c (default 0) are read
// from that table.  Discontinuous data keep exact
// breaks: slotted discs and plane waves are rotated as such; smooth data
// (gaussian, affine, constant) are rotated pointwise.
#include <cmath>

#include "reference/exact_kinds.hpp"
#include "reference/initial.hpp"
#include "reference/slotted_disc.hpp"

namespace sphconv::reference {
namespace {

class RotatedSmooth final : public Field<2> {
 public:
  RotatedSmooth(std::shared_ptr<const Field<2>> u0, double omega, Point<2> c)
      : u0_(std::move(u0)), w_(omega), c_(c) {}
  double operator()(const Point<2>& x, double t) const override {
    const double a = -w_ * t, dx = x[0] - c_[0], dy = x[1] - c_[1];
    return (*u0_)({c_[0] + std::cos(a) * dx - std::sin(a) * dy,
                   c_[1] + std::sin(a) * dx + std::cos(a) * dy}, 0.0);
  }

 private:
  std::shared_ptr<const Field<2>> u0_;
  double w_;
  Point<2> c_;
};

// A slotted disc rotated by ωt at every t.
class RotatingDisc final : public Field<2> {
 public:
  RotatingDisc(SlottedDisc d, double omega, Point<2> c) : d_(std::move(d)), w_(omega), c_(c) {}
  double operator()(const Point<2>& x, double t) const override { return at(t)(x, t); }
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override {
    return at(t).breaks(x0, axis, a, b, t);
  }
  std::vector<double> section_breaks(const Point<2>& x0, int axis, const Box<2>& cell,
                                     double t) const override {
    return at(t).section_breaks(x0, axis, cell, t);
  }
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a, double b,
                                  double t) const override {
    return at(t).line_breaks(p, d, a, b, t);
  }
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a, double b,
                                 double t) const override {
    return at(t).arc_breaks(c, r, a, b, t);
  }
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override {
    return at(t).radial_breaks(c, r0, r1, t);
  }

 private:
  SlottedDisc at(double t) const { return d_.rotated(w_ * t, c_); }
  SlottedDisc d_;
  double w_;
  Point<2> c_;
};

// A plane wave P(w·x − s) rotated by ωt about c: P(w(t)·(x − c) + w·c − s),
// w(t) = R(ωt) w.
class RotatingPlane final : public Field<2> {
 public:
  RotatingPlane(std::shared_ptr<const PlaneWave<2>> p, double omega, Point<2> c)
      : p_(std::move(p)), w_(omega), c_(c) {}
  double operator()(const Point<2>& x, double t) const override { return at(t)(x, 0.0); }
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override {
    return at(t).breaks(x0, axis, a, b, 0.0);
  }
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a, double b,
                                  double t) const override {
    return at(t).line_breaks(p, d, a, b, 0.0);
  }
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a, double b,
                                 double t) const override {
    return at(t).arc_breaks(c, r, a, b, 0.0);
  }
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override {
    return at(t).radial_breaks(c, r0, r1, 0.0);
  }

 private:
  PlaneWave<2> at(double t) const {
    const double a = w_ * t, w0 = p_->w()[0], w1 = p_->w()[1];
    const Point<2> w{std::cos(a) * w0 - std::sin(a) * w1, std::sin(a) * w0 + std::cos(a) * w1};
    const double shift = p_->shift() - (w0 * c_[0] + w1 * c_[1]) + (w[0] * c_[0] + w[1] * c_[1]);
    return PlaneWave<2>(p_->profile_ptr(), w, shift);
  }
  std::shared_ptr<const PlaneWave<2>> p_;
  double w_;
  Point<2> c_;
};

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_rotation_exact(const ParamReader& r,
                                                const Problem& problem) {
  if constexpr (dim != 2) {
    throw ParameterError("kind", "rotation is 2D only");
  } else {
    (void)r;
    const Spec* rot = nullptr;
    if (problem.advection.kind == "rotation") {
      for (double v : problem.velocity)
        if (v != 0.0) throw ParameterError("velocity", "[0, 0] (F = 0) with advection rotation");
      if (!problem.velocity_field.kind.empty() && problem.velocity_field.kind != "none")
        throw ParameterError("velocity_field", "none with advection rotation");
      rot = &problem.advection;
    } else if (problem.velocity_field.kind == "rotation") {
      if (problem.flux.kind != "linear")
        throw ParameterError("flux", "\"linear\" with velocity_field rotation");
      rot = &problem.velocity_field;
    } else {
      throw ParameterError("advection", "\"rotation\" (or velocity_field rotation) for exact kind rotation");
    }
    ParamReader q(rot->params);
    const double omega = q.number("omega", 1.0);
    const auto c = q.point<2>("center", {0.0, 0.0});
    q.finish();
    if (problem.initial.kind == "slotted-disc") {
      auto u0 = make_initial<2>(problem.initial);
      return std::make_unique<RotatingDisc>(dynamic_cast<const SlottedDisc&>(*u0), omega, c);
    }
    if (auto p = make_plane_initial<2>(problem.initial))
      return std::make_unique<RotatingPlane>(p, omega, c);
    if (problem.initial.kind != "gaussian" && problem.initial.kind != "affine")
      throw ParameterError("kind", "[initial] slotted-disc, a plane wave, gaussian or affine for rotation");
    return std::make_unique<RotatedSmooth>(make_initial<2>(problem.initial), omega, c);
  }
}

SPHCONV_INSTANTIATE_MAKER(make_rotation_exact)

}  // namespace sphconv::reference
