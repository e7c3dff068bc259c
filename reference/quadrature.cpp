// Iterated adaptive Gauss–Kronrod over a box, split at the field's known
// breaks: the quadrature engine of (36 i) and of the error norms of (23).
//
// The cell integral is written as nested 1D integrals, axis 0 outermost.  Each
// 1D integral is split at the points where its integrand is not smooth
// (Field::breaks on the innermost axis, Field::section_breaks on the outer
// ones) so that every piece is integrated by Gauss–Kronrod at its spectral
// rate; for ∫|c − u|^p the pieces are also split at the roots of u = c (not
// inside runs where u = c: a piece on which u ≡ c is no root, and costs one
// Gauss–Kronrod rule per level, whose absolute tolerance it meets at once).
#include "reference/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/box_integral.hpp"
#include "reference/chebyshev_cell.hpp"
#include "reference/level_tangency.hpp"
#include "reference/own_cells.hpp"
#include "reference/piece_integral.hpp"
#include "reference/plane_wave_cell.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

// Relative tolerance of each 1D integral: one decade below kCellTolerance so
// that the nested errors (at most dim levels) stay below it.
constexpr double kRelTol = 0.1 * kCellTolerance;
// Gauss–Kronrod bisection depth before falling back to tanh–sinh
// (piece_integral.hpp): a smooth piece converges in a few levels.
constexpr unsigned kMaxDepth = 8;
// Pieces shorter than this fraction of the cell are sliver artefacts of
// splitting points that agree to round-off (a root of u = c refined onto a
// jump, say): Gauss–Kronrod on them would only chase the jump at their end.
constexpr double kSliver = 1e-14;

// The section x_0 = x0 of a 3D field as a 2D field of (x_1, x_2): what the
// fixed rule of chebyshev_cell.hpp samples for a slice of a 3D cell.  Its
// breaks are the 3D field's, along axes 1 and 2 at x_0 = x0.
class SliceField final : public Field<2> {
 public:
  SliceField(const Field<3>& u, double x0, const Box<3>& cell) : u_(u), x0_(x0), cell_(cell) {}
  double operator()(const Point<2>& q, double t) const override { return u_({x0_, q[0], q[1]}, t); }
  std::vector<double> breaks(const Point<2>& q, int axis, double a, double b, double t) const override {
    return u_.breaks({x0_, q[0], q[1]}, axis + 1, a, b, t);
  }
  std::vector<double> section_breaks(const Point<2>& q, int axis, const Box<2>& cell,
                                     double t) const override {
    if (axis == 1) return breaks(q, 1, cell.lo[1], cell.hi[1], t);
    Box<3> c = cell_;
    c.lo[1] = cell.lo[0], c.hi[1] = cell.hi[0], c.lo[2] = cell.lo[1], c.hi[2] = cell.hi[1];
    return u_.section_breaks({x0_, q[0], q[1]}, 1, c, t);
  }

 private:
  const Field<3>& u_;
  double x0_;
  const Box<3>& cell_;
};

template <int dim>
class Integrator {
 public:
  // p: the exponent of ∫|c − u|^p (level = &c), 0 for ∫u.  slices: whether a
  // 3D cell's sections x_0 = const take the 2D fixed rule where it applies
  // (chebyshev_cell.hpp) instead of the nested Gauss–Kronrod below; the
  // outer axis stays adaptive, split as before.
  Integrator(const Field<dim>& u, const Box<dim>& cell, double t,
             std::function<double(double)> g, const double* level, double p = 0.0, bool slices = false)
      : u_(u), cell_(cell), t_(t), g_(std::move(g)), level_(level), p_(p), slices_(slices) {}

  double run(double* error) {
    Point<dim> x = cell_.lo;
    error_ = 0.0;
    const double v = integrate_axis(0, x);
    *error = error_;
    return v;
  }

 private:
  // The sorted splitting points of the 1D integral along `axis` at x.
  std::vector<double> splits(const Point<dim>& x, int axis) const {
    const double a = cell_.lo[axis], b = cell_.hi[axis];
    std::vector<double> s = axis == dim - 1
                                ? u_.breaks(x, axis, a, b, t_)
                                : u_.section_breaks(x, axis, cell_, t_);
    s.push_back(a);
    s.push_back(b);
    std::sort(s.begin(), s.end());
    s.erase(std::remove_if(s.begin(), s.end(),
                           [&](double v) { return !(v >= a && v <= b); }),
            s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    if (level_) s = add_level_crossings(x, axis, s);
    return s;
  }

  // Roots of u = c on each smooth piece, on the line itself (innermost axis)
  // or on the corner lines of the section (outer axes), where |c − u|^p has
  // kinks.
  std::vector<double> add_level_crossings(const Point<dim>& x, int axis,
                                          std::vector<double> s) const {
    const int free_axes = dim - 1 - axis;
    std::vector<double> extra;
    for (int corner = 0; corner < (1 << free_axes); ++corner) {
      Point<dim> line = x;
      for (int j = 0; j < free_axes; ++j) {
        const int ax = axis + 1 + j;
        line[ax] = (corner >> j) & 1 ? cell_.hi[ax] : cell_.lo[ax];
      }
      for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        auto h = [&](double v) {
          Point<dim> p = line;
          p[axis] = v;
          return u_(p, t_) - *level_;
        };
        const auto r = extremum_roots(h, s[i], s[i + 1], kLevelSamples,
                                      kLevelNoise * std::abs(*level_));
        extra.insert(extra.end(), r.begin(), r.end());
      }
    }
    // On the axis just outside the innermost: where the level curve u = c
    // (in the plane of the last two axes at x) is tangent to the inner
    // lines, the integrand of this axis has a square-root-type singularity
    // (level_tangency.hpp).  (In 3D, tangencies of the level surface to the
    // planes of axis 0 are not searched.)
    if (axis == dim - 2) {
      const int in = dim - 1;
      const double lo = cell_.lo[in], hi = cell_.hi[in];
      auto h = [&](double o, double v) {
        Point<dim> p = x;
        p[axis] = o;
        p[in] = v;
        return u_(p, t_) - *level_;
      };
      auto pieces = [&](double o) {
        Point<dim> p = x;
        p[axis] = o;
        std::vector<double> b = u_.breaks(p, in, lo, hi, t_);
        b.push_back(lo);
        b.push_back(hi);
        std::sort(b.begin(), b.end());
        b.erase(std::remove_if(b.begin(), b.end(),
                               [&](double v) { return !(v >= lo && v <= hi); }),
                b.end());
        b.erase(std::unique(b.begin(), b.end()), b.end());
        return b;
      };
      for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        const auto r = level_tangencies(h, pieces, s[i], s[i + 1], kLevelSamples, kLevelSamples,
                                        kLevelNoise * std::abs(*level_));
        extra.insert(extra.end(), r.begin(), r.end());
      }
    }
    s.insert(s.end(), extra.begin(), extra.end());
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
  }

  // The 2D fixed rule on the section at x[0] of a 3D cell, or nullopt where
  // it does not apply (a break listed on the section, coefficients not
  // converged, or |c − P| with a level curve the rule cannot split).  1D and
  // 2D cells never get here: their whole cell had the fixed rule first
  // (quadrature.hpp), and these are the cells it did not take.
  std::optional<double> slice_rule(const Point<dim>& x) const {
    if constexpr (dim != 3) {
      (void)x;
      return std::nullopt;
    } else {
      const SliceField slice(u_, x[0], cell_);
      const Box<2> b{{cell_.lo[1], cell_.lo[2]}, {cell_.hi[1], cell_.hi[2]}};
      const ChebyshevCell<2> fixed(slice, b, t_);
      if (!fixed.ok()) return std::nullopt;
      if (!level_) return fixed.integral();
      return fixed.deviation(*level_, p_);
    }
  }

  double integrate_axis(int axis, Point<dim>& x) {
    if (slices_ && dim == 3 && axis == 1)
      if (const auto v = slice_rule(x)) return *v;
    const auto s = splits(x, axis);
    double sum = 0.0;
    const double width = cell_.hi[axis] - cell_.lo[axis];
    // The absolute accuracy asked of a piece: kRelTol per unit of the cell's
    // measure it stands for (the piece times the inner axes' widths), so that
    // the pieces of all levels add up to kCellTolerance·|B| at most.  It is
    // what ends the bisection of an integrand ≡ 0 up to round-off (|c − u|
    // where u = c on a constant piece), which no relative tolerance can.
    double inner = 1.0;
    for (int j = axis + 1; j < dim; ++j) inner *= cell_.hi[j] - cell_.lo[j];
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      auto f = [&, axis](double v) {
        Point<dim> p = x;
        p[axis] = v;
        if (axis == dim - 1) return g_(u_(p, t_));
        return integrate_axis(axis + 1, p);
      };
      double err = 0.0;
      const double v =
          piece_integral(f, s[i], s[i + 1], width, {kRelTol, kMaxDepth, kSliver},
                         &err, kRelTol * (s[i + 1] - s[i]) * inner);
      sum += v;
      // Only the outermost estimate is accumulated: inner errors are already
      // part of the outer integrand's noise, which the outer estimate sees.
      if (axis == 0) error_ += err;
    }
    return sum;
  }

  const Field<dim>& u_;
  const Box<dim>& cell_;
  double t_;
  std::function<double(double)> g_;
  const double* level_;
  double p_;
  bool slices_;
  double error_ = 0.0;
};

template <int dim>
double volume(const Box<dim>& cell) {
  double v = 1.0;
  for (int i = 0; i < dim; ++i) v *= cell.hi[i] - cell.lo[i];
  return v;
}

// Errors are reported, not swallowed: a cell integral whose estimated error is
// a thousand times the requested accuracy is an error of the caller's field
// (unknown breaks) or of its cell.
template <int dim>
double checked(double value, double error, double scale,
               const Box<dim>& cell) {
  const double bound = 1e3 * kCellTolerance * std::max(scale, volume(cell));
  if (!(error <= bound)) {
    char msg[160];
    std::snprintf(msg, sizeof msg,
                  "cell quadrature did not converge: error estimate %g > bound %g "
                  "(integral %g; a field with unlisted breaks?)",
                  error, bound, value);
    throw std::runtime_error(msg);
  }
  return value;
}

// The plane-wave path's cache of this thread for u at t (plane_wave_cell.hpp),
// or null if u is no plane wave or dim < 2.  It holds the profile, so a new
// field is never mistaken for the cached one.
template <int dim>
PlaneWaveCells<dim>* plane_wave_cells(const Field<dim>& u, double t) {
  if constexpr (dim < 2) {
    (void)u, (void)t;
    return nullptr;
  } else {
    const PlaneWave<dim>* pw = PlaneWaveCells<dim>::of(u);
    if (!pw) return nullptr;
    thread_local std::unique_ptr<PlaneWaveCells<dim>> cells;
    if (!cells || !cells->serves(*pw, t)) cells = std::make_unique<PlaneWaveCells<dim>>(*pw, t);
    return cells.get();
  }
}

}  // namespace

namespace {

// The nested Gauss–Kronrod of Integrator; `slices` as there.
template <int dim>
double nested_integral(const Field<dim>& u, const Box<dim>& cell, double t, bool slices) {
  Integrator<dim> in(u, cell, t, [](double v) { return v; }, nullptr, 0.0, slices);
  double err = 0.0;
  const double v = in.run(&err);
  return checked(v, err, std::abs(v), cell);
}

template <int dim>
double nested_deviation(const Field<dim>& u, const Box<dim>& cell, double t, double c, double p,
                        bool slices) {
  if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation: p >= 1");
  std::function<double(double)> g;
  if (p == 1.0)
    g = [c](double v) { return std::abs(c - v); };
  else if (p == 2.0)
    g = [c](double v) { return (c - v) * (c - v); };
  else
    g = [c, p](double v) { return std::pow(std::abs(c - v), p); };
  Integrator<dim> in(u, cell, t, g, &c, p, slices);
  double err = 0.0;
  const double v = in.run(&err);
  return checked(v, err, v, cell);
}

// 3D cells take the fixed rule section by section (Integrator::slice_rule).
template <int dim>
constexpr bool kSlices = dim == 3;

}  // namespace

template <int dim>
double cell_integral_adaptive(const Field<dim>& u, const Box<dim>& cell, double t) {
  return nested_integral(u, cell, t, false);
}

template <int dim>
double cell_integral(const Field<dim>& u, const Box<dim>& cell, double t) {
  if (auto* own = dynamic_cast<const OwnCells<dim>*>(&u)) return own->own_cell_integral(cell, t);
  if (auto* closed = dynamic_cast<const BoxIntegral<dim>*>(&u))
    if (const auto v = closed->box_integral(cell, t)) return *v;
  if (auto* plane = plane_wave_cells(u, t))
    if (const auto v = plane->integral(cell)) return *v;
  const ChebyshevCell<dim> fixed(u, cell, t);
  return fixed.ok() ? fixed.integral() : nested_integral(u, cell, t, kSlices<dim>);
}

template <int dim>
double cell_average(const Field<dim>& u, const Box<dim>& cell, double t) {
  return cell_integral(u, cell, t) / volume(cell);
}

template <int dim>
double cell_deviation_adaptive(const Field<dim>& u, const Box<dim>& cell, double t,
                               double c, double p) {
  return nested_deviation(u, cell, t, c, p, false);
}

template <int dim>
std::vector<double> cell_deviations(const Field<dim>& u, const Box<dim>& cell, double t,
                                    double c, const std::vector<double>& ps) {
  for (double p : ps)
    if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation: p >= 1");
  if (auto* own = dynamic_cast<const OwnCells<dim>*>(&u)) return own->own_cell_deviations(cell, t, c, ps);
  if (auto* plane = plane_wave_cells(u, t))
    if (auto v = plane->deviations(cell, c, ps)) return std::move(*v);
  const ChebyshevCell<dim> fixed(u, cell, t);
  std::vector<double> out;
  for (double p : ps) {
    const auto v = fixed.deviation(c, p);
    out.push_back(v ? *v : nested_deviation(u, cell, t, c, p, kSlices<dim>));
  }
  return out;
}

template <int dim>
double cell_deviation(const Field<dim>& u, const Box<dim>& cell, double t,
                      double c, double p) {
  return cell_deviations(u, cell, t, c, {p}).front();
}

#define SPHCONV_INSTANTIATE(d)                                              \
  template double cell_integral<d>(const Field<d>&, const Box<d>&, double); \
  template double cell_average<d>(const Field<d>&, const Box<d>&, double);  \
  template double cell_deviation<d>(const Field<d>&, const Box<d>&, double, \
                                    double, double);                        \
  template std::vector<double> cell_deviations<d>(const Field<d>&, const Box<d>&, double, \
                                                  double, const std::vector<double>&); \
  template double cell_integral_adaptive<d>(const Field<d>&, const Box<d>&, double); \
  template double cell_deviation_adaptive<d>(const Field<d>&, const Box<d>&, double, \
                                             double, double);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv::reference
