// Exact kind "boundary-riemann": constant interior data u0 on [lo, hi] with
// BLN data b_left at lo and/or b_right at hi.  In 2D/3D on a box with
// V = (v, 0, ...) it is the same solution in x_0: the other walls carry no
// flux (F·n = 0), so BLN is vacuous there and nothing varies across them.  Near each end the
// solution is the restriction of the boundary Riemann problem (bln.hpp) to
// the domain; it is exact until waves from the two ends meet, and evaluating
// it later is an error (std::domain_error), not a silently wrong value.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "reference/bln.hpp"
#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"

namespace sphconv::reference {
namespace {

class BoundaryRiemannField final : public Field<1> {
 public:
  BoundaryRiemannField(double lo, double hi, double u0,
                       std::optional<RiemannSolution> left,
                       std::optional<RiemannSolution> right)
      : lo_(lo), hi_(hi), u0_(u0), left_(std::move(left)), right_(std::move(right)) {
    // Fastest wave into the domain from each end (none: 0 reach).
    for (const auto& w : left_ ? left_->waves() : std::vector<Wave>{})
      reach_left_ = std::max(reach_left_, w.speed_plus);
    for (const auto& w : right_ ? right_->waves() : std::vector<Wave>{})
      reach_right_ = std::max(reach_right_, -w.speed_minus);
    const double closing = reach_left_ + reach_right_;
    t_meet_ = closing > 0 ? (hi_ - lo_) / closing : INFINITY;
  }

  double operator()(const Point<1>& x, double t) const override {
    check(t);
    if (t <= 0) return u0_;
    if (left_ && x[0] - lo_ < reach_left_ * t) return left_->value((x[0] - lo_) / t);
    if (right_ && hi_ - x[0] < reach_right_ * t) return right_->value((x[0] - hi_) / t);
    return u0_;
  }

  std::vector<double> breaks(const Point<1>&, int, double a, double b,
                             double t) const override {
    check(t);
    std::vector<double> out;
    if (t <= 0) return out;
    if (left_)
      for (double s : left_->breaks())
        if (s > 0) out.push_back(lo_ + s * t);
    if (right_)
      for (double s : right_->breaks())
        if (s < 0) out.push_back(hi_ + s * t);
    std::sort(out.begin(), out.end());
    std::vector<double> in;
    for (double v : out)
      if (v > a && v < b) in.push_back(v);
    return in;
  }

  double valid_until() const { return t_meet_; }

 private:
  void check(double t) const {
    if (t > t_meet_ * (1 + 1e-12))
      throw std::domain_error("boundary-riemann: waves from the two ends meet at t = " +
                              std::to_string(t_meet_));
  }
  double lo_, hi_, u0_;
  std::optional<RiemannSolution> left_, right_;
  double reach_left_ = 0.0, reach_right_ = 0.0, t_meet_ = INFINITY;
};

// A 1D field read along x_0 (constant across the other axes).
template <int dim>
class AlongAxis0 final : public Field<dim> {
 public:
  explicit AlongAxis0(std::shared_ptr<const Field<1>> u) : u_(std::move(u)) {}
  double operator()(const Point<dim>& x, double t) const override { return (*u_)({x[0]}, t); }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b,
                             double t) const override {
    if (axis != 0) return {};
    return u_->breaks({x0[0]}, 0, a, b, t);
  }

 private:
  std::shared_ptr<const Field<1>> u_;
};

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_boundary_riemann_exact(const ParamReader& r,
                                                        const Problem& problem) {
  if (problem.initial.kind != "constant")
    throw ParameterError("kind", "[initial] kind = \"constant\" for boundary-riemann");
  ParamReader ir(problem.initial.params);
  const double u0 = ir.number("value");
  ir.finish();
  const auto d = read_domain(problem.domain, dim);
  if (d.shape != "interval" && d.shape != "box") throw ParameterError("shape", "an interval or a box");
  const auto V = flux_velocity<dim>(problem);
  for (int i = 1; i < dim; ++i)
    if (V[i] != 0.0)
      throw ParameterError("velocity", "[v, 0, ...] for boundary-riemann in 2D/3D (data on the x_0 faces only)");
  const auto f = scaled(make_flux(problem.flux), V[0]);
  std::optional<RiemannSolution> left, right;
  if (r.has("b_left")) left = boundary_riemann(f, r.number("b_left"), u0, Side::left);
  if (r.has("b_right")) right = boundary_riemann(f, r.number("b_right"), u0, Side::right);
  if (!left && !right) throw ParameterError("b_left", "b_left and/or b_right");
  auto one = std::make_shared<BoundaryRiemannField>(d.lo[0], d.hi[0], u0, left, right);
  if constexpr (dim == 1) {
    return std::make_unique<BoundaryRiemannField>(*one);
  } else {
    return std::make_unique<AlongAxis0<dim>>(one);
  }
}

SPHCONV_INSTANTIATE_MAKER(make_boundary_riemann_exact)

}  // namespace sphconv::reference
