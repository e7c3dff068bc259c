#include "reference/polar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference/chebyshev_cell.hpp"
#include "reference/level_tangency.hpp"
#include "reference/piece_integral.hpp"
#include "reference/quadrature.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

constexpr PieceRule kRule{0.1 * kCellTolerance, 8, 1e-14};

std::vector<double> with_ends(std::vector<double> s, double a, double b) {
  s.push_back(a);
  s.push_back(b);
  std::sort(s.begin(), s.end());
  s.erase(std::remove_if(s.begin(), s.end(), [&](double v) { return !(v >= a && v <= b); }),
          s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

// The level searches below (roots of u − c, tangencies of u = c) sample each
// piece between the field's breaks on [a + m, b − m], m = kInset × the
// cell's width in that coordinate, not on [a, b].  A break's computed
// position and the jump the field evaluates there differ by round-off (the
// acos of arc_breaks amplifies it, cos/sin of the point add to it), so a
// sample at a piece's end can take the value across the jump; when c lies
// between the two states, u − c then changes sign between that sample and
// the next and bisection "finds" the jump itself a few ulps inside the
// piece.  The resulting piece is wider than the sliver threshold yet holds
// the jump: Gauss–Kronrod cannot converge on it, tanh–sinh grinds through
// ~10^5 evaluations, and the outer integrand, noisy from it, falls back too
// (10^7–10^9 evaluations for one cell a shock crosses, against ~10^3).  The
// same end samples fake extrema that level_tangencies follows into spurious
// outer splits.  A true crossing within m of a break is harmless to miss:
// |c − u|^p then has its kink at relative distance ≤ kInset from the piece's
// end, where Gauss–Kronrod's error from it is O(m²) (and round-off of the
// break's position is far below m except within ~1e-11 of a tangency).
constexpr double kInset = 1e-9;

// Adds the roots of h on each piece of s (the kinks of |c − u|^p), root pairs
// closer than the sampling step included (level_tangency.hpp), searched on
// the pieces inset by `margin` (above).
template <class H>
std::vector<double> add_roots(std::vector<double> s, const H& h, double noise, double margin) {
  std::vector<double> extra;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (!(s[i + 1] - s[i] > 2 * margin)) continue;
    const auto r = extremum_roots(h, s[i] + margin, s[i + 1] - margin, kLevelSamples, noise);
    extra.insert(extra.end(), r.begin(), r.end());
  }
  s.insert(s.end(), extra.begin(), extra.end());
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

double polar_run(const Field<2>& u, const PolarCell& cell, double t,
                 const std::function<double(double)>& g, const double* level) {
  if (!(cell.r1 > cell.r0 && cell.r0 >= 0 && cell.theta1 > cell.theta0))
    throw std::invalid_argument("polar cell: need 0 <= r0 < r1, θ0 < θ1");
  const auto& c = cell.center;
  auto at = [&](double r, double th) {
    return Point<2>{c[0] + r * std::cos(th), c[1] + r * std::sin(th)};
  };
  // Absolute accuracy per piece, kRule.rel_tol per unit of the cell's area
  // it stands for (quadrature.cpp): it ends the bisection of integrands ≡ 0
  // up to round-off.  The arc integral at r is ∫ g dθ (times r).
  const double noise = level ? kLevelNoise * std::abs(*level) : 0.0;
  const double dr = cell.r1 - cell.r0;
  const double th_margin = kInset * (cell.theta1 - cell.theta0), r_margin = kInset * dr;
  auto arc_pieces = [&](double r) {
    return with_ends(u.arc_breaks(c, r, cell.theta0, cell.theta1, t), cell.theta0, cell.theta1);
  };
  auto inner = [&](double r) {
    auto s = arc_pieces(r);
    if (level)
      s = add_roots(s, [&](double th) { return u(at(r, th), t) - *level; }, noise, th_margin);
    double sum = 0.0, err = 0.0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i)
      sum += piece_integral([&](double th) { return g(u(at(r, th), t)); }, s[i], s[i + 1],
                            cell.theta1 - cell.theta0, kRule, &err,
                            kRule.rel_tol * (s[i + 1] - s[i]) * dr);
    return r * sum;
  };
  std::vector<double> s = u.radial_breaks(c, cell.r0, cell.r1, t);
  for (double th : {cell.theta0, cell.theta1}) {
    const Point<2> d{std::cos(th), std::sin(th)};
    const auto b = u.line_breaks(c, d, cell.r0, cell.r1, t);
    s.insert(s.end(), b.begin(), b.end());
  }
  s = with_ends(s, cell.r0, cell.r1);
  if (level) {
    for (double th : {cell.theta0, cell.theta1})
      s = add_roots(s, [&](double r) { return u(at(r, th), t) - *level; }, noise, r_margin);
    // Radii where the level curve u = c is tangent to an arc: the outer
    // integrand has a square-root-type singularity there (level_tangency.hpp).
    // Followed on each arc piece separately, inset as above: between the
    // outer splits (the rays' breaks, the tangency radii of the field's
    // breaks) the number of arc pieces is constant and piece k moves
    // continuously with r.
    std::vector<double> extra;
    auto h = [&](double r, double th) { return u(at(r, th), t) - *level; };
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const std::size_t pieces = arc_pieces(0.5 * (s[i] + s[i + 1])).size() - 1;
      for (std::size_t k = 0; k < pieces; ++k) {
        auto piece_k = [&](double r) -> std::vector<double> {
          const auto a = arc_pieces(r);
          if (a.size() != pieces + 1 || !(a[k + 1] - a[k] > 2 * th_margin)) return {};
          return {a[k] + th_margin, a[k + 1] - th_margin};
        };
        const auto tg = level_tangencies(h, piece_k, s[i], s[i + 1], kLevelSamples, kLevelSamples, noise);
        extra.insert(extra.end(), tg.begin(), tg.end());
      }
    }
    s.insert(s.end(), extra.begin(), extra.end());
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
  double sum = 0.0, error = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    double err = 0.0;
    const double mid = 0.5 * (s[i] + s[i + 1]);
    sum += piece_integral(inner, s[i], s[i + 1], cell.r1 - cell.r0, kRule, &err,
                          kRule.rel_tol * (s[i + 1] - s[i]) * mid *
                              (cell.theta1 - cell.theta0));
    error += err;
  }
  const double bound = 1e3 * kCellTolerance * std::max(std::abs(sum), polar_area(cell));
  if (!(error <= bound))
  {
    char msg[160];
    std::snprintf(msg, sizeof msg,
                  "polar cell quadrature did not converge: error estimate %g > bound %g "
                  "(integral %g; a field without arc breaks?)",
                  error, bound, sum);
    throw std::runtime_error(msg);
  }
  return sum;
}

// u in the coordinates (r, θ) of a polar cell (axis 0 = r, axis 1 = θ),
// with its breaks in those coordinates: on arcs (θ at fixed r) the field's
// arc_breaks, on rays (r at fixed θ) its line_breaks, and as the outer
// splits of an iterated ∫ dr ∫ dθ its radial_breaks and the breaks along
// the cell's rays — the questions polar_run asks.
class PolarView final : public Field<2> {
 public:
  PolarView(const Field<2>& u, const Point<2>& c) : u_(u), c_(c) {}
  double operator()(const Point<2>& x, double t) const override {
    return u_(Point<2>{c_[0] + x[0] * std::cos(x[1]), c_[1] + x[0] * std::sin(x[1])}, t);
  }
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override {
    if (axis == 1) return u_.arc_breaks(c_, x0[0], a, b, t);
    return u_.line_breaks(c_, Point<2>{std::cos(x0[1]), std::sin(x0[1])}, a, b, t);
  }
  std::vector<double> section_breaks(const Point<2>& x0, int axis, const Box<2>& cell,
                                     double t) const override {
    if (axis == 1) return breaks(x0, 1, cell.lo[1], cell.hi[1], t);
    std::vector<double> s = u_.radial_breaks(c_, cell.lo[0], cell.hi[0], t);
    for (double th : {cell.lo[1], cell.hi[1]}) {
      const auto b = breaks(Point<2>{0.0, th}, 0, cell.lo[0], cell.hi[0], t);
      s.insert(s.end(), b.begin(), b.end());
    }
    return s;
  }

 private:
  const Field<2>& u_;
  Point<2> c_;
};

Box<2> polar_box(const PolarCell& cell) { return Box<2>{{cell.r0, cell.theta0}, {cell.r1, cell.theta1}}; }

void check_polar(const PolarCell& cell) {
  if (!(cell.r1 > cell.r0 && cell.r0 >= 0 && cell.theta1 > cell.theta0))
    throw std::invalid_argument("polar cell: need 0 <= r0 < r1, θ0 < θ1");
}

}  // namespace

double polar_area(const PolarCell& cell) {
  return 0.5 * (cell.r1 * cell.r1 - cell.r0 * cell.r0) * (cell.theta1 - cell.theta0);
}

double cell_integral_polar_adaptive(const Field<2>& u, const PolarCell& cell, double t) {
  return polar_run(u, cell, t, [](double v) { return v; }, nullptr);
}

double cell_integral_polar(const Field<2>& u, const PolarCell& cell, double t) {
  check_polar(cell);
  const PolarView view(u, cell.center);
  const ChebyshevCell<2> fixed(view, polar_box(cell), t, Measure::radial);
  return fixed.ok() ? fixed.integral() : cell_integral_polar_adaptive(u, cell, t);
}

double cell_average_polar(const Field<2>& u, const PolarCell& cell, double t) {
  return cell_integral_polar(u, cell, t) / polar_area(cell);
}

double cell_deviation_polar_adaptive(const Field<2>& u, const PolarCell& cell, double t,
                                     double c, double p) {
  if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation_polar: p >= 1");
  return polar_run(u, cell, t, [c, p](double v) { return std::pow(std::abs(c - v), p); }, &c);
}

std::vector<double> cell_deviations_polar(const Field<2>& u, const PolarCell& cell, double t,
                                          double c, const std::vector<double>& ps) {
  for (double p : ps)
    if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation_polar: p >= 1");
  check_polar(cell);
  const PolarView view(u, cell.center);
  const ChebyshevCell<2> fixed(view, polar_box(cell), t, Measure::radial);
  std::vector<double> out;
  for (double p : ps) {
    const auto v = fixed.deviation(c, p);
    out.push_back(v ? *v : cell_deviation_polar_adaptive(u, cell, t, c, p));
  }
  return out;
}

double cell_deviation_polar(const Field<2>& u, const PolarCell& cell, double t,
                            double c, double p) {
  return cell_deviations_polar(u, cell, t, c, {p}).front();
}

}  // namespace sphconv::reference
