// Exact kind "rotation" (2D, 3D): u_t + div(a u) = 0 with the rigid
// rotation about c, a = ω (−(y − c_y), x − c_x) in 2D and a = ω n × (x − c)
// in 3D about the unit axis n (div a = 0, a·n_wall = 0 on any disc or ball
// centred at c), carries the data rigidly: u(x, t) = u0(R(−ωt)(x − c) + c),
// R(θ) the rotation by θ (in 3D about n: Rodrigues' formula
// R(θ)v = v cos θ + (n × v) sin θ + n (n·v)(1 − cos θ)).  The rotation is the
// scene's: [model] advection = "rotation" with F ≡ 0 (velocity zero), or
// velocity_field = "rotation" with flux "linear" (F = V u, div V = 0: the
// same equation); ω (default 1), c (default 0) and, in 3D, n (default e_z,
// normalised) are read from that table.  Discontinuous data keep exact
// breaks: slotted discs (2D) and plane waves are rotated as such (a plane
// wave stays one, its normal turned by R(ωt)); an isotropic Gaussian stays
// the Gaussian about the rotated centre (moving_gaussian.hpp); affine data
// are rotated pointwise.  On a ball (3D) data with breaks are
// refused: the cell integrals over cube ∩ ball (ball_cell.hpp) are for
// fields smooth in each cell.
#include <cmath>
#include <string>

#include "reference/exact_kinds.hpp"
#include "reference/initial.hpp"
#include "reference/initial_fields.hpp"
#include "reference/moving_gaussian.hpp"
#include "reference/slotted_disc.hpp"

namespace sphconv::reference {
namespace {

// R(θ) v: in 2D the rotation by θ, in 3D by θ about the unit vector n
// (Rodrigues' formula; n is ignored in 2D).
template <int dim>
Point<dim> rotate(double theta, const Point<3>& n, const Point<dim>& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  if constexpr (dim == 2) {
    (void)n;
    return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
  } else {
    const double nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    const Point<3> nxv{n[1] * v[2] - n[2] * v[1], n[2] * v[0] - n[0] * v[2], n[0] * v[1] - n[1] * v[0]};
    Point<3> out{};
    for (int i = 0; i < 3; ++i) out[i] = c * v[i] + s * nxv[i] + (1.0 - c) * nv * n[i];
    return out;
  }
}

// The rigid motion of the data: ω, c and (3D) the unit axis n.
template <int dim>
struct RigidRotation {
  double omega = 1.0;
  Point<dim> center{};
  Point<3> axis{0.0, 0.0, 1.0};
  // R(−ωt)(x − c) + c: where the data at x at time t started.
  Point<dim> back(const Point<dim>& x, double t) const {
    if constexpr (dim == 2) {  // the 2D kind's own order of operations (its affine data's results stay bitwise)
      const double a = -omega * t, dx = x[0] - center[0], dy = x[1] - center[1];
      return {center[0] + std::cos(a) * dx - std::sin(a) * dy, center[1] + std::sin(a) * dx + std::cos(a) * dy};
    }
    Point<dim> d{};
    for (int i = 0; i < dim; ++i) d[i] = x[i] - center[i];
    Point<dim> y = rotate<dim>(-omega * t, axis, d);
    for (int i = 0; i < dim; ++i) y[i] += center[i];
    return y;
  }
  // R(ωt)(y − c) + c: where the data at y went by time t.
  Point<dim> forward(const Point<dim>& y, double t) const {
    Point<dim> d{};
    for (int i = 0; i < dim; ++i) d[i] = y[i] - center[i];
    Point<dim> x = rotate<dim>(omega * t, axis, d);
    for (int i = 0; i < dim; ++i) x[i] += center[i];
    return x;
  }
};

template <int dim>
class RotatedSmooth final : public Field<dim> {
 public:
  RotatedSmooth(std::shared_ptr<const Field<dim>> u0, RigidRotation<dim> rot) : u0_(std::move(u0)), rot_(rot) {}
  double operator()(const Point<dim>& x, double t) const override { return (*u0_)(rot_.back(x, t), 0.0); }

 private:
  std::shared_ptr<const Field<dim>> u0_;
  RigidRotation<dim> rot_;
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
// w(t) = R(ωt) w (w·R(−ωt)v = (R(ωt)w)·v).
template <int dim>
class RotatingPlane final : public Field<dim> {
 public:
  RotatingPlane(std::shared_ptr<const PlaneWave<dim>> p, RigidRotation<dim> rot) : p_(std::move(p)), rot_(rot) {}
  double operator()(const Point<dim>& x, double t) const override { return at(t)(x, 0.0); }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b,
                             double t) const override {
    return at(t).breaks(x0, axis, a, b, 0.0);
  }
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d, double a, double b,
                                  double t) const override {
    return at(t).line_breaks(p, d, a, b, 0.0);
  }
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a, double b,
                                 double t) const override {
    return at(t).arc_breaks(c, r, a, b, 0.0);
  }
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1,
                                    double t) const override {
    return at(t).radial_breaks(c, r0, r1, 0.0);
  }

 private:
  PlaneWave<dim> at(double t) const {
    const Point<dim>& w0 = p_->w();
    const Point<dim> w = rotate<dim>(rot_.omega * t, rot_.axis, w0);
    double w0c = 0.0, wc = 0.0;
    for (int i = 0; i < dim; ++i) w0c += w0[i] * rot_.center[i], wc += w[i] * rot_.center[i];
    return PlaneWave<dim>(p_->profile_ptr(), w, p_->shift() - w0c + wc);
  }
  std::shared_ptr<const PlaneWave<dim>> p_;
  RigidRotation<dim> rot_;
};

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_rotation_exact(const ParamReader& r,
                                                const Problem& problem) {
  if constexpr (dim == 1) {
    throw ParameterError("kind", "rotation is 2D or 3D only");
  } else {
    (void)r;
    const std::string zero = dim == 2 ? "[0, 0]" : "[0, 0, 0]";
    const Spec* spec = nullptr;
    if (problem.advection.kind == "rotation") {
      for (double v : problem.velocity)
        if (v != 0.0) throw ParameterError("velocity", zero + " (F = 0) with advection rotation");
      if (!problem.velocity_field.kind.empty() && problem.velocity_field.kind != "none")
        throw ParameterError("velocity_field", "none with advection rotation");
      spec = &problem.advection;
    } else if (problem.velocity_field.kind == "rotation") {
      if (problem.flux.kind != "linear")
        throw ParameterError("flux", "\"linear\" with velocity_field rotation");
      spec = &problem.velocity_field;
    } else {
      throw ParameterError("advection", "\"rotation\" (or velocity_field rotation) for exact kind rotation");
    }
    ParamReader q(spec->params);
    RigidRotation<dim> rot;
    rot.omega = q.number("omega", 1.0);
    rot.center = q.point<dim>("center", Point<dim>{});
    if constexpr (dim == 3) rot.axis = q.direction<3>("axis", {0.0, 0.0, 1.0});
    q.finish();
    const std::string& kind = problem.initial.kind;
    if constexpr (dim == 2) {
      if (kind == "slotted-disc") {
        auto u0 = make_initial<2>(problem.initial);
        return std::make_unique<RotatingDisc>(dynamic_cast<const SlottedDisc&>(*u0), rot.omega, rot.center);
      }
    } else {
      if (problem.domain.kind == "ball" && kind != "gaussian" && kind != "affine" && kind != "constant" &&
          kind != "sine")
        throw ParameterError("kind", "[initial] gaussian, affine, constant or sine for rotation on a ball (data "
                                     "smooth in each cell: the integrals over cells clipped to a ball do not "
                                     "split at breaks), not '" + kind + "'");
    }
    if (auto p = make_plane_initial<dim>(problem.initial))
      return std::make_unique<RotatingPlane<dim>>(p, rot);
    if (kind != "gaussian" && kind != "affine")
      throw ParameterError("kind", std::string("[initial] ") + (dim == 2 ? "slotted-disc, " : "") +
                                       "a plane wave, gaussian or affine for rotation");
    auto u0 = make_initial<dim>(problem.initial);
    // An isotropic Gaussian rotates into the Gaussian about the rotated
    // centre (moving_gaussian.hpp): one exp a point instead of a rotation.
    if (const auto* g = dynamic_cast<const GaussianField<dim>*>(u0.get()))
      return std::make_unique<MovingGaussian<dim>>([rot, g0 = *g](double t) {
        return GaussianField<dim>(rot.forward(g0.center(), t), g0.width(), g0.amplitude(), g0.base());
      });
    return std::make_unique<RotatedSmooth<dim>>(std::move(u0), rot);
  }
}

SPHCONV_INSTANTIATE_MAKER(make_rotation_exact)

}  // namespace sphconv::reference
