// Exact kinds "radial-linear" and "radial": F = V f(u) with a radial field.
//
// radial-linear: the linear radial field
// V = s (x − c) ([model] velocity_field = "radial-linear", parameters
// center = c, scale = s), div V = s d.
//
// Flux "linear": u_t + s (x − c)·∇u = −s d u.  The characteristics are
// x − c = (x₀ − c) e^{s t} and u decays as e^{−s d t} along them, so
//     u(x, t) = e^{−s d t} u0(c + (x − c) e^{−s t})            (the foot inside)
// (a homothety about c of the data, rescaled: exact for any u0, its
// discontinuities moved with it).  s > 0: on a domain star-shaped about c
// every wall point has V·n > 0 (outflow), every foot is inside, and the BLN
// datum is lost.  s < 0 (inflow everywhere): the foot leaves the domain for
// |x − c| > R(x̂) e^{s t}, R(x̂) the distance from c to the wall along
// x̂ = (x − c)/|x − c|; that characteristic entered at the wall at
// t_e = t − log(R/|x − c|)/|s| carrying the datum b (attained), so
//     u(x, t) = b (R(x̂)/|x − c|)^d.
// The front |x − c| = R(x̂) e^{s t} is the image of the wall under the
// homothety (a circle for a disc, two points for an interval); u jumps there
// unless u0 = b on the wall.  Inflow: interval or disc with c inside, b
// constant (the [boundary] value, or the parameter b).
//
// Flux "burgers", [initial] constant u0: u stays constant in space and
// u' = −s d u²/2, u(t) = u0/(1 + s d u0 t/2).  With s u0 > 0 every wall is
// outflow (φ(u) = (V·n) u²/2, φ'(u) = (V·n) u of the sign of s u0 > 0 out);
// BLN ignores b as long as sgn(u0) b ≥ −|u(t)| (the boundary Riemann problem
// (u, b) sends no wave in: a shock of speed (V·n)(u + b)/2 ≥ 0 or a fan
// leaving), which is checked for a constant b up to t_end.
//
// radial (2D): the unit field V = s (x − c)/|x − c|, flux linear, s > 0.
// With r = |x − c|, u_t + s u_r + s u/r = 0, i.e. (r u)_t + s (r u)_r = 0:
// r u is carried outward at speed s, so u(x, t) = (ρ/r) u0(c + ρ x̂) with
// ρ = r − s t where ρ > 0, and u = 0 in the disc r < s t that the
// characteristics leaving c sweep (a bounded solution has no mass coming
// out of c).  u is continuous with a kink on the circle r = s t.  Smooth
// [initial] data only (gaussian, constant, affine: a jump of u0 would move
// along curves that are not images of u0's under one map).  s < 0 is
// refused: the characteristics meet at c and u ~ |s| t u0(c)/r there.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "reference/circle_front.hpp"
#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial.hpp"
#include "reference/initial_fields.hpp"
#include "reference/moving_gaussian.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {
namespace {

template <int dim>
double norm(const Point<dim>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

// The wall of the inflow case: an interval (1D) or a disc (2D) about cd
// with c inside, and its image under the homothety by k about c.
template <int dim>
struct Wall {
  Point<dim> c{}, cd{};  // field centre, wall (disc) centre
  double lo = 0.0, hi = 0.0, radius = 0.0;

  // Distance from c to the wall along the unit vector e.
  double reach(const Point<dim>& e) const {
    if constexpr (dim == 1) {
      return e[0] > 0 ? hi - c[0] : c[0] - lo;
    } else {
      double pe = 0.0, pp = 0.0;
      for (int i = 0; i < dim; ++i) pe += (c[i] - cd[i]) * e[i], pp += (c[i] - cd[i]) * (c[i] - cd[i]);
      return -pe + std::sqrt(pe * pe - pp + radius * radius);
    }
  }
  // The front, the wall's image under x ↦ c + (x − c) m (2D: a circle).
  CircleFront front(double m) const {
    CircleFront f;
    if constexpr (dim == 2) {
      for (int i = 0; i < 2; ++i) f.q[i] = c[i] + (cd[i] - c[i]) * m;
      f.rho = radius * m;
    }
    return f;
  }
};

template <int dim>
class RadialLinear final : public Field<dim> {
 public:
  RadialLinear(std::shared_ptr<const Field<dim>> u0, Point<dim> c, double s, std::optional<Wall<dim>> wall, double b)
      : u0_(std::move(u0)), c_(c), s_(s), wall_(wall), b_(b) {}

  double operator()(const Point<dim>& x, double t) const override {
    const double k = std::exp(-s_ * t);  // foot = c + (x − c) k
    if (wall_) {
      Point<dim> e{};
      const double r = dist(x, e);
      const double R = r > 0 ? wall_->reach(e) : 1.0;
      if (r * k >= R) return b_ * std::pow(R / r, dim);
    }
    return std::exp(-s_ * dim * t) * (*u0_)(foot(x, k), 0.0);
  }

  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b, double t) const override {
    const double k = std::exp(-s_ * t), ca = c_[axis];
    Point<dim> y = foot(x0, k);
    std::vector<double> out;
    for (double v : u0_->breaks(y, axis, ca + (a - ca) * k, ca + (b - ca) * k, 0.0)) out.push_back(ca + (v - ca) / k);
    if (wall_) {
      if constexpr (dim == 1) {
        for (double v : {ca + (wall_->lo - ca) / k, ca + (wall_->hi - ca) / k})
          if (v > a && v < b) out.push_back(v);
      } else if constexpr (dim == 2) {
        wall_->front(1 / k).axis_line(x0, axis, a, b, out);
      }
    }
    return clip_sorted(out, a, b);
  }

  std::vector<double> section_breaks(const Point<dim>& x0, int axis, const Box<dim>& cell, double t) const override {
    const double k = std::exp(-s_ * t), ca = c_[axis];
    Box<dim> fc;
    for (int i = 0; i < dim; ++i) fc.lo[i] = c_[i] + (cell.lo[i] - c_[i]) * k, fc.hi[i] = c_[i] + (cell.hi[i] - c_[i]) * k;
    std::vector<double> out;
    for (double v : u0_->section_breaks(foot(x0, k), axis, fc, 0.0)) out.push_back(ca + (v - ca) / k);
    // The front's own crossings of the corner lines, and in 2D its
    // tangencies to the sections x_axis = const.
    if (wall_) {
      const auto own = Field<dim>::section_breaks(x0, axis, cell, t);
      out.insert(out.end(), own.begin(), own.end());
      if constexpr (dim == 2) wall_->front(1 / k).tangencies(axis, cell.lo[0], cell.hi[0], out);
    }
    return out;
  }

  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d, double a, double b, double t) const override {
    const double k = std::exp(-s_ * t);
    std::vector<double> out;
    for (double v : u0_->line_breaks(foot(p, k), d, a * k, b * k, 0.0)) out.push_back(v / k);
    if (wall_) {
      if constexpr (dim == 1) {
        const auto own = Field<1>::line_breaks(p, d, a, b, t);
        out.insert(out.end(), own.begin(), own.end());
      } else if constexpr (dim == 2) {
        wall_->front(1 / k).line(p, d, a, b, out);
      }
    }
    return clip_sorted(out, a, b);
  }

  std::vector<double> arc_breaks(const Point<dim>& q, double r, double a, double b, double t) const override {
    const double k = std::exp(-s_ * t);
    auto out = u0_->arc_breaks(foot(q, k), r * k, a, b, 0.0);
    if constexpr (dim == 2)
      if (wall_) wall_->front(1 / k).arc(q, r, a, b, out);
    std::sort(out.begin(), out.end());
    return out;
  }

  std::vector<double> radial_breaks(const Point<dim>& q, double r0, double r1, double t) const override {
    const double k = std::exp(-s_ * t);
    std::vector<double> out;
    for (double v : u0_->radial_breaks(foot(q, k), r0 * k, r1 * k, 0.0)) out.push_back(v / k);
    if constexpr (dim == 2)
      if (wall_) wall_->front(1 / k).radial(q, r0, r1, out);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  Point<dim> foot(const Point<dim>& x, double k) const {
    Point<dim> y;
    for (int i = 0; i < dim; ++i) y[i] = c_[i] + (x[i] - c_[i]) * k;
    return y;
  }
  // |x − c| and the unit vector e along x − c (e untouched at c).
  double dist(const Point<dim>& x, Point<dim>& e) const {
    Point<dim> d;
    for (int i = 0; i < dim; ++i) d[i] = x[i] - c_[i];
    const double r = norm<dim>(d);
    if (r > 0)
      for (int i = 0; i < dim; ++i) e[i] = d[i] / r;
    return r;
  }
  std::shared_ptr<const Field<dim>> u0_;
  Point<dim> c_;
  double s_;
  std::optional<Wall<dim>> wall_;
  double b_;
};

// The unit radial field's outflow solution (2D).
class RadialUnit final : public Field<2> {
 public:
  RadialUnit(std::shared_ptr<const Field<2>> u0, Point<2> c, double s) : u0_(std::move(u0)), c_(c), s_(s) {}
  double operator()(const Point<2>& x, double t) const override {
    const double dx = x[0] - c_[0], dy = x[1] - c_[1], r = std::hypot(dx, dy), rho = r - s_ * t;
    if (!(rho > 0)) return 0.0;
    return rho / r * (*u0_)({c_[0] + rho * dx / r, c_[1] + rho * dy / r}, 0.0);
  }
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b, double t) const override {
    std::vector<double> out;
    front(t).axis_line(x0, axis, a, b, out);
    return clip_sorted(out, a, b);
  }
  std::vector<double> section_breaks(const Point<2>& x0, int axis, const Box<2>& cell, double t) const override {
    auto out = Field<2>::section_breaks(x0, axis, cell, t);
    front(t).tangencies(axis, cell.lo[0], cell.hi[0], out);
    return out;
  }
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a, double b, double t) const override {
    std::vector<double> out;
    front(t).line(p, d, a, b, out);
    return clip_sorted(out, a, b);
  }
  std::vector<double> arc_breaks(const Point<2>& q, double r, double a, double b, double t) const override {
    std::vector<double> out;
    front(t).arc(q, r, a, b, out);
    std::sort(out.begin(), out.end());
    return out;
  }
  std::vector<double> radial_breaks(const Point<2>& q, double r0, double r1, double t) const override {
    std::vector<double> out;
    front(t).radial(q, r0, r1, out);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  CircleFront front(double t) const { return {c_, s_ * t}; }
  std::shared_ptr<const Field<2>> u0_;
  Point<2> c_;
  double s_;
};

// Burgers with constant data: u(t) = u0/(1 + s d u0 t/2), s u0 >= 0.
template <int dim>
class RadialBurgersConstant final : public Field<dim> {
 public:
  RadialBurgersConstant(double u0, double s, double b_valid_until) : u0_(u0), s_(s), until_(b_valid_until) {}
  double operator()(const Point<dim>&, double t) const override {
    if (t > until_) throw std::domain_error("radial-linear: the boundary datum enters the domain after t = " + std::to_string(until_));
    return u0_ / (1 + s_ * dim * u0_ * t / 2);
  }

 private:
  double u0_, s_, until_;
};

// The datum b: the [exact] parameter b, else the constant [boundary] value.
std::optional<double> boundary_datum(const ParamReader& r, const Problem& problem) {
  std::optional<double> b;
  if (problem.boundary.kind == "constant") {
    ParamReader q(problem.boundary.params);
    b = q.number("value");
  }
  if (r.has("b")) {
    const double v = r.number("b");
    if (b && *b != v)
      throw ParameterError("b", "the [boundary] value " + std::to_string(*b) + " (or no b: it is read from there)");
    b = v;
  }
  return b;
}

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_radial_linear_exact(const ParamReader& r, const Problem& problem) {
  if (problem.velocity_field.kind != "radial-linear" || !problem.terms.empty())
    throw ParameterError("velocity_field", "\"radial-linear\" (one term) for exact kind radial-linear");
  ParamReader q(problem.velocity_field.params);
  const auto c = q.point<dim>("center", Point<dim>{});
  const double s = q.number("scale", 1.0);
  q.finish();
  const auto b = boundary_datum(r, problem);
  const auto dom = read_domain(problem.domain, dim);
  if (problem.flux.kind == "burgers") {
    if (problem.initial.kind != "constant")
      throw ParameterError("kind", "[initial] kind = \"constant\" for radial-linear with flux burgers");
    const double u0 = (*make_initial<dim>(problem.initial))(Point<dim>{}, 0.0);
    if (s * u0 < 0)
      throw ParameterError("scale", "the sign of u0 for flux burgers (s u0 > 0: outflow everywhere; with s u0 < 0 the "
                                    "datum enters and u is no longer constant in space)");
    // sgn(u0) b >= −|u(t)|; |u(t)| decreases, so the bound is the first t
    // where |u0|/(1 + s d u0 t/2) = −sgn(u0) b.
    double until = std::numeric_limits<double>::infinity();
    if (b && u0 != 0.0) {
      const double sb = u0 > 0 ? *b : -*b;
      if (sb < 0) {
        if (-sb > std::abs(u0))
          throw ParameterError("kind", "a boundary datum with sgn(u0) b >= −|u0| for radial-linear with flux burgers (b = " +
                                           std::to_string(*b) + " enters at once, and u is not constant in space)");
        until = (std::abs(u0) / -sb - 1) * 2 / (s * dim * u0);
      }
    }
    if (problem.t_end > until)
      throw ParameterError("kind", "a boundary datum that stays lost up to t_end for radial-linear with flux burgers (b = " +
                                       std::to_string(*b) + ": sgn(u0) b >= −|u(t)| holds only up to t = " +
                                       std::to_string(until) + ")");
    return std::make_unique<RadialBurgersConstant<dim>>(u0, s, until);
  }
  if (problem.flux.kind != "linear")
    throw ParameterError("flux", "\"linear\" or \"burgers\" for exact kind radial-linear");
  if (problem.periodic) throw ParameterError("periodic", "false for radial-linear");
  std::optional<Wall<dim>> wall;
  if (s < 0) {
    Wall<dim> w;
    w.c = c;
    if constexpr (dim == 1) {
      if (dom.shape != "interval" || !(c[0] > dom.lo[0] && c[0] < dom.hi[0]))
        throw ParameterError("center", "a point inside the [domain] interval for inflow (scale < 0)");
      w.lo = dom.lo[0], w.hi = dom.hi[0];
    } else if constexpr (dim == 2) {
      if (dom.shape != "disc")
        throw ParameterError("shape", "\"disc\" for radial-linear inflow (scale < 0) in 2D");
      w.cd = {dom.center[0], dom.center[1]}, w.radius = dom.radius;
      if (!(std::hypot(c[0] - w.cd[0], c[1] - w.cd[1]) < w.radius))
        throw ParameterError("center", "a point inside the disc for inflow (scale < 0)");
    } else {
      throw ParameterError("scale", "> 0 in 3D (inflow is posed on an interval or a disc)");
    }
    if (!b)
      throw ParameterError("b", "a number (the inflow datum) or [boundary] data = \"constant\" for inflow (scale < 0)");
    wall = w;
  }
  auto u0 = make_initial<dim>(problem.initial);
  // Outflow of an isotropic Gaussian: e^{−d s t} u0(c + (x − c) k), k = e^{−s t},
  // is the Gaussian about c + (p − c)/k of width w/k, amplitude and base
  // times e^{−d s t} (moving_gaussian.hpp): one exp a point instead of three.
  // For scenes that end by s t = 300 (1/k stays far from overflow; past
  // s t ≈ 700 the moved centre and width would be infinite).
  if (!wall && problem.t_end > 0.0 && s * problem.t_end <= 300.0)
    if (const auto* g = dynamic_cast<const GaussianField<dim>*>(u0.get()))
      return std::make_unique<MovingGaussian<dim>>([c, s, g0 = *g](double t) {
        const double k = std::exp(-s * t), decay = std::exp(-s * dim * t);
        Point<dim> center;
        for (int i = 0; i < dim; ++i) center[i] = c[i] + (g0.center()[i] - c[i]) / k;
        return GaussianField<dim>(center, g0.width() / k, g0.amplitude() * decay, g0.base() * decay);
      });
  return std::make_unique<RadialLinear<dim>>(std::move(u0), c, s, wall, b.value_or(0.0));
}

template <int dim>
std::unique_ptr<Field<dim>> make_radial_exact(const ParamReader&, const Problem& problem) {
  if constexpr (dim != 2) {
    throw ParameterError("kind", "radial is 2D only");
  } else {
    if (problem.velocity_field.kind != "radial" || !problem.terms.empty())
      throw ParameterError("velocity_field", "\"radial\" (one term) for exact kind radial");
    if (problem.flux.kind != "linear") throw ParameterError("flux", "\"linear\" for exact kind radial");
    if (problem.periodic) throw ParameterError("periodic", "false for radial");
    ParamReader q(problem.velocity_field.params);
    const auto c = q.point<2>("center", Point<2>{});
    const double s = q.number("scale", 1.0);
    q.finish();
    if (!(s > 0))
      throw ParameterError("scale", "> 0 for exact kind radial (inflow gathers the data at the centre, where u ~ 1/|x − c|)");
    const auto& k = problem.initial.kind;
    if (k != "gaussian" && k != "constant" && k != "affine")
      throw ParameterError("kind", "smooth [initial] data (gaussian, constant, affine) for exact kind radial");
    return std::make_unique<RadialUnit>(make_initial<2>(problem.initial), c, s);
  }
}

SPHCONV_INSTANTIATE_MAKER(make_radial_linear_exact)
SPHCONV_INSTANTIATE_MAKER(make_radial_exact)

}  // namespace sphconv::reference
