// Exact kind "lax-oleinik": the [initial] data (sine, square, riemann, piecewise-constant,
// constant; in 1D also gaussian) evolved by Lax–Oleinik (lax_oleinik.hpp) for
// a flux convex on the data's range, as a plane wave along the data's
// direction in 2D/3D with flux (w·V) f.
#include <cmath>

#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial.hpp"
#include "reference/initial_fields.hpp"
#include "reference/lax_oleinik.hpp"

namespace sphconv::reference {
namespace {

// A 1D field read as a profile (1D data that is not a plane wave).
class FieldProfile final : public Profile {
 public:
  explicit FieldProfile(std::shared_ptr<const Field<1>> u) : u_(std::move(u)) {}
  double value(double xi, double) const override { return (*u_)({xi}, 0.0); }
  std::vector<double> breaks(double a, double b, double) const override {
    return u_->breaks({0.0}, 0, a, b, 0.0);
  }

 private:
  std::shared_ptr<const Field<1>> u_;
};

// Bounds of data without closed-form ones, by sampling.  Piecewise-constant
// data are hit exactly; a smooth extremum between samples is underestimated
// by about |u''| h²/2, so the range is widened by 5% (a wider range only
// widens the search for feet, which costs time, not accuracy).
std::pair<double, double> bounds(const Profile& p, double lo, double hi) {
  // The sample lo + (hi − lo) s / n.  For a period above DBL_MAX / n,
  // (hi − lo) s overflows: every sample was ∞ and PeriodicProfile::breaks
  // looped for ever on (∞, ∞) (a square wave of period 1e308, found by
  // tests/fuzz); there the fraction s / n is taken first.
  const auto sample = [lo, hi](double s, double n) {
    const double d = (hi - lo) * s;
    return std::isfinite(d) ? lo + d / n : lo + (hi - lo) * (s / n);
  };
  double a = INFINITY, b = -INFINITY;
  for (int i = 0; i <= 20000; ++i) {
    const double v = p.value(sample(i, 20000), 0.0);
    a = std::min(a, v), b = std::max(b, v);
  }
  bool constant_pieces = true;
  for (int i = 0; i < 200 && constant_pieces; ++i) {
    const double x = sample(i + 0.5, 200), dx = 1e-3 * (hi - lo) / 200;
    if (p.breaks(x - dx, x + dx, 0.0).empty() && p.value(x - dx, 0.0) != p.value(x + dx, 0.0))
      constant_pieces = false;
  }
  if (!constant_pieces) {
    const double pad = 0.05 * (b - a);
    a -= pad, b += pad;
  }
  return {a, b};
}

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_lax_oleinik_exact(const ParamReader&,
                                                   const Problem& problem) {
  auto plane = make_plane_initial<dim>(problem.initial);
  std::shared_ptr<const Profile> u0;
  Point<dim> w{};
  double shift = 0.0;
  if (plane) {
    u0 = plane->profile_ptr(), w = plane->w(), shift = plane->shift();
  } else if constexpr (dim == 1) {
    u0 = std::make_shared<FieldProfile>(make_initial<1>(problem.initial));
    w[0] = 1.0;
  } else {
    throw ParameterError("kind", "plane-wave [initial] data (sine, square, riemann, piecewise-constant, constant) "
                                 "for lax-oleinik in 2D/3D");
  }
  double period = 0.0, p0 = 0.0, umin, umax;
  if (auto s = dynamic_cast<const SineProfile*>(u0.get())) {
    period = 1.0;
    umin = s->offset() - std::abs(s->amplitude());
    umax = s->offset() + std::abs(s->amplitude());
  } else if (auto q = dynamic_cast<const PeriodicProfile*>(u0.get())) {
    period = q->period(), p0 = q->origin();
    std::tie(umin, umax) = bounds(*u0, p0, p0 + period);
  } else if (auto r = dynamic_cast<const StepProfile*>(u0.get())) {
    umin = std::min(r->left(), r->right()), umax = std::max(r->left(), r->right());
  } else {
    std::tie(umin, umax) = bounds(*u0, -100.0, 100.0);
  }
  if (problem.periodic && period == 0.0)
    throw ParameterError("kind", "periodic [initial] data for a periodic lax-oleinik problem");
  const auto V = flux_velocity<dim>(problem);
  double c = 0.0;
  for (int i = 0; i < dim; ++i) c += w[i] * V[i];
  const auto f = make_flux(problem.flux);
  if (c == 0.0) return std::make_unique<PlaneWave<dim>>(u0, w, shift);
  std::shared_ptr<const Profile> sol;
  try {
    if (c > 0) {
      sol = std::make_shared<LaxOleinikProfile>(u0, scaled(f, c), umin, umax, period, p0);
    } else {
      // ξ -> −ξ turns flux c f into |c| f (lax_oleinik.hpp).
      auto refl = std::make_shared<ReflectedProfile>(u0);
      sol = std::make_shared<ReflectedProfile>(std::make_shared<LaxOleinikProfile>(
          refl, scaled(f, -c), umin, umax, period, -p0 - period));
    }
  } catch (const std::invalid_argument&) {
    throw ParameterError("flux", "a flux convex on the data's range [" +
                                     std::to_string(umin) + ", " + std::to_string(umax) +
                                     "] for lax-oleinik (burgers; cubic for data in u > 0; a polynomial with f'' > 0 on it)");
  }
  // On a ball the cells cut by the sphere integrate solutions smooth in each
  // cell (ball_cell.hpp).  The flux is convex, so a shock once formed stays
  // (characteristics run into it), and periodic data grow one in every
  // period: the solution is smooth at every time up to t_end exactly when
  // two periods of the profile hold no break at t_end.  (Data without a
  // period reach here on a ball only as constants, which keep none.)
  if (problem.domain.kind == "ball" && period > 0.0 && problem.t_end > 0.0 &&
      !sol->breaks(p0 - period, p0 + period, problem.t_end).empty())
    throw ParameterError("kind", "a t_end before the first shock for lax-oleinik on a ball (the cells clipped to a "
                                 "ball integrate solutions smooth in each cell; these data have shocks by t_end = " +
                                     std::to_string(problem.t_end) + ")");
  return std::make_unique<PlaneWave<dim>>(sol, w, shift);
}

SPHCONV_INSTANTIATE_MAKER(make_lax_oleinik_exact)

}  // namespace sphconv::reference
