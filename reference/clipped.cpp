#include "reference/clipped.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "reference/ball_cell.hpp"
#include "reference/initial_fields.hpp"
#include "reference/level_tangency.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

BallShape ball_of(const DomainShape& d) {
  if (d.center.size() != 3) throw std::invalid_argument("clip: a ball's centre has 3 coordinates");
  return {{d.center[0], d.center[1], d.center[2]}, d.radius};
}

// u inside a disc or polygon; outside, 0 (or c⁺ for ∫|c − u|^p, below);
// the clip boundary adds breaks.
class ClippedField final : public Field<2> {
 public:
  // level: c of ∫|c − u|^p, whose level curve's crossings of the clip
  // boundary are splits too (nullptr for plain integrals).
  ClippedField(const Field<2>& u, const DomainShape& d, const double* level = nullptr)
      : u_(u), d_(d), level_(level), outside_(level ? outside(*level) : 0.0), disc_(d.shape == "disc") {
    for (std::size_t i = 0; i + 1 < d.vertices.size(); i += 2)
      v_.push_back({d.vertices[i], d.vertices[i + 1]});
  }

  // Outside Ω: 0, or for ∫|c − u|^p the double next above c (outside()).
  double operator()(const Point<2>& x, double t) const override {
    return inside(x) ? u_(x, t) : outside_;
  }

  // The value outside Ω for ∫|c − u|^p: the next double above c, so that the
  // integrand there is |c⁺ − c|^p, an ulp of c to the p, and what is
  // subtracted afterwards, |c⁺ − c|^p |B \ Ω|, is that small too.  (The field
  // was 0 outside and |c|^p |B \ Ω| was subtracted: that cancelled to an ulp
  // of |c|^p |B \ Ω| per cut cell, and left a uniform state's L¹ negative
  // and its L² at 1e-9 where it is 1e-17.  Exactly c outside, an integrand
  // ≡ 0 there, made ∫|c − u| on the cells of tests/reference/
  // clipped_cost_test.cpp, where the level line crosses the boundary, 18 to
  // 20,000 times dearer; why was not pinned down.)  The integrand is now
  // continuous across the boundary where u ≈ c rather than where u ≈ 0, so
  // the cost moves: fewer evaluations where c ≈ u (the usual case in the
  // norms), more where c ≈ 0 and u is not (1.6–2.8× on cut cells with u ≡ 0).
  static double outside(double c) { return std::nextafter(c, std::numeric_limits<double>::infinity()); }

  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override {
    auto out = u_.breaks(x0, axis, a, b, t);
    const int o = 1 - axis;
    if (disc_) {
      const double q = x0[o] - d_.center[o];
      if (std::abs(q) < d_.radius) {
        const double h = std::sqrt(d_.radius * d_.radius - q * q);
        out.push_back(d_.center[axis] - h);
        out.push_back(d_.center[axis] + h);
      }
    } else {
      for (std::size_t i = 0; i < v_.size(); ++i) {
        const auto& p = v_[i];
        const auto& q = v_[(i + 1) % v_.size()];
        if ((p[o] < x0[o]) != (q[o] < x0[o]))
          out.push_back(p[axis] + (x0[o] - p[o]) / (q[o] - p[o]) * (q[axis] - p[axis]));
      }
    }
    return clip_sorted(out, a, b);
  }

  std::vector<double> section_breaks(const Point<2>& x0, int axis,
                                     const Box<2>& cell, double t) const override {
    auto out = Field<2>::section_breaks(x0, axis, cell, t);  // corner lines
    const auto inner = u_.section_breaks(x0, axis, cell, t);
    out.insert(out.end(), inner.begin(), inner.end());
    if (disc_) {
      out.push_back(d_.center[axis] - d_.radius);  // tangency
      out.push_back(d_.center[axis] + d_.radius);
    } else {
      for (const auto& p : v_) out.push_back(p[axis]);  // corners
    }
    boundary_crossings(axis, cell, t, out);
    return out;
  }

 private:
  // Where a break of u (a jump or kink curve) meets the clip boundary inside
  // the cell.  There the inner integral o -> ∫ u over the inner line at o
  // ends on the clip boundary on one side and on u's break on the other, so
  // it has a kink (a jump of its derivative): bisection cannot resolve it to
  // 1e-13 unless the outer integral is split there.  The crossings are u's
  // breaks along the boundary itself: line_breaks along each polygon edge,
  // arc_breaks along the circle (a field with curved discontinuities
  // implements both already, for polar cells).  Only the boundary's pieces
  // inside the cell are searched: crossings elsewhere are no kinks of this
  // cell's integrand, and each extra split costs a Gauss–Kronrod rule of
  // inner integrals.
  //
  // For ∫|c − u|^p (level_ set) the same holds where the level curve u = c
  // meets the boundary: |c − u|^p has a kink there (p = 1) or a |·|^p
  // singularity, which the outer integrand inherits through the inner
  // integral's end on the boundary (a jump of its second derivative for
  // p = 1; tanh–sinh fallbacks at ~100× the cost without the split).  They
  // are the roots of u − c along each piece of the boundary between u's
  // breaks, found by sampling as on the cell's corner lines (quadrature.cpp).
  void boundary_crossings(int axis, const Box<2>& cell, double t,
                          std::vector<double>& out) const {
    // One piece of boundary inside the cell, x(s) for s in [a, b], and its
    // breaks of u (the open interval).
    auto search = [&](auto point, double a, double b, std::vector<double> bk) {
      for (double s : bk) out.push_back(point(s)[axis]);
      if (!level_) return;
      bk.insert(bk.begin(), a);
      bk.push_back(b);
      auto h = [&](double s) { return u_(point(s), t) - *level_; };
      for (std::size_t k = 0; k + 1 < bk.size(); ++k)
        for (double s : extremum_roots(h, bk[k], bk[k + 1], kLevelSamples,
                                       kLevelNoise * std::abs(*level_)))
          out.push_back(point(s)[axis]);
    };
    if (disc_) {
      const Point<2> c{d_.center[0], d_.center[1]};
      const double r = d_.radius;
      auto point = [&](double th) {
        return Point<2>{c[0] + r * std::cos(th), c[1] + r * std::sin(th)};
      };
      for (const auto& [a, b] : arcs_in(cell)) {
        // Padded by a hair (arc_breaks lists the open interval): a crossing
        // at an arc's end lies on the cell's side, where the corner lines
        // find it too; a duplicate is harmless.
        auto bk = clip_sorted(u_.arc_breaks(c, r, a - 1e-9, b + 1e-9, t), a, b);
        search(point, a, b, std::move(bk));
      }
      return;
    }
    for (std::size_t i = 0; i < v_.size(); ++i) {
      const auto& p = v_[i];
      const auto& q = v_[(i + 1) % v_.size()];
      const double L = std::hypot(q[0] - p[0], q[1] - p[1]);
      if (!(L > 0)) continue;
      const Point<2> dir{(q[0] - p[0]) / L, (q[1] - p[1]) / L};
      // The part s in [s0, s1] of the edge p + s dir inside the cell
      // (Liang–Barsky).
      double s0 = 0.0, s1 = L;
      for (int k = 0; k < 2 && s0 <= s1; ++k) {
        if (dir[k] == 0.0) {
          if (p[k] < cell.lo[k] || p[k] > cell.hi[k]) s1 = -1.0;
          continue;
        }
        double a = (cell.lo[k] - p[k]) / dir[k], b = (cell.hi[k] - p[k]) / dir[k];
        if (a > b) std::swap(a, b);
        s0 = std::max(s0, a), s1 = std::min(s1, b);
      }
      if (!(s1 > s0)) continue;
      auto point = [&](double s) { return Point<2>{p[0] + s * dir[0], p[1] + s * dir[1]}; };
      const double pad = 1e-9 * L;  // as for the arcs
      search(point, s0, s1, clip_sorted(u_.line_breaks(p, dir, s0 - pad, s1 + pad, t), s0, s1));
    }
  }

  // The arcs [θa, θb] of the circle inside the cell: the circle is cut where
  // it crosses the cell's four side lines within the sides, and each piece
  // is inside or outside as its midpoint is.  Angles run over one turn from
  // the direction opposite the cell's centre (a piece inside never wraps
  // around that cut unless the cell holds the whole circle).
  std::vector<std::pair<double, double>> arcs_in(const Box<2>& cell) const {
    const double r = d_.radius, c0 = d_.center[0], c1 = d_.center[1];
    const double th0 = std::atan2(c1 - 0.5 * (cell.lo[1] + cell.hi[1]),
                                  c0 - 0.5 * (cell.lo[0] + cell.hi[0]));
    constexpr double tau = 2 * std::numbers::pi;
    std::vector<double> cuts = {th0, th0 + tau};
    auto add = [&](double dx, double dy) {
      double th = std::atan2(dy, dx);
      while (th < th0) th += tau;
      while (th >= th0 + tau) th -= tau;
      cuts.push_back(th);
    };
    for (int k = 0; k < 2; ++k) {
      const int o = 1 - k;
      const double ck = d_.center[k], co = d_.center[o];
      for (double side : {cell.lo[k], cell.hi[k]}) {
        const double d2 = r * r - (side - ck) * (side - ck);
        if (!(d2 >= 0)) continue;
        for (double sg : {-1.0, 1.0}) {
          const double w = co + sg * std::sqrt(d2);
          if (w < cell.lo[o] || w > cell.hi[o]) continue;
          k == 0 ? add(side - ck, w - co) : add(w - co, side - ck);
        }
      }
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (!(cuts[i + 1] > cuts[i])) continue;
      const double m = 0.5 * (cuts[i] + cuts[i + 1]);
      const Point<2> x{c0 + r * std::cos(m), c1 + r * std::sin(m)};
      if (x[0] > cell.lo[0] && x[0] < cell.hi[0] && x[1] > cell.lo[1] && x[1] < cell.hi[1])
        out.push_back({cuts[i], cuts[i + 1]});
    }
    return out;
  }

  bool inside(const Point<2>& x) const {
    if (disc_) {
      const double dx = x[0] - d_.center[0], dy = x[1] - d_.center[1];
      return dx * dx + dy * dy < d_.radius * d_.radius;
    }
    bool in = false;  // crossing number: any simple polygon
    for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
      const auto& p = v_[i];
      const auto& q = v_[j];
      if ((p[1] > x[1]) != (q[1] > x[1]) &&
          x[0] < (q[0] - p[0]) * (x[1] - p[1]) / (q[1] - p[1]) + p[0])
        in = !in;
    }
    return in;
  }
  const Field<2>& u_;
  const DomainShape& d_;
  const double* level_;
  double outside_;
  bool disc_;  // else a polygon (a string compare per evaluation is not free)
  std::vector<Point<2>> v_;
};

// The point strictly inside the disc or (crossing number) the polygon.
bool point_inside(const Point<2>& x, const DomainShape& d) {
  if (d.shape == "disc") {
    const double dx = x[0] - d.center[0], dy = x[1] - d.center[1];
    return dx * dx + dy * dy < d.radius * d.radius;
  }
  bool in = false;
  const std::size_t m = d.vertices.size() / 2;
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const double px = d.vertices[2 * i], py = d.vertices[2 * i + 1];
    const double qx = d.vertices[2 * j], qy = d.vertices[2 * j + 1];
    if ((py > x[1]) != (qy > x[1]) && x[0] < (qx - px) * (x[1] - py) / (qy - py) + px) in = !in;
  }
  return in;
}

template <int dim>
bool intersect_box(Box<dim>& cell, const DomainShape& d) {
  for (int i = 0; i < dim; ++i) {
    cell.lo[i] = std::max(cell.lo[i], d.lo[i]);
    cell.hi[i] = std::min(cell.hi[i], d.hi[i]);
    if (!(cell.hi[i] > cell.lo[i])) return false;
  }
  return true;
}

// Applies `op` to (field, box) after clipping; empty intersections give 0.
// level: as for ClippedField.
template <int dim, class Op>
double with_clip(const Field<dim>& u, Box<dim> cell, const DomainShape& d, Op op,
                 const double* level = nullptr) {
  if (d.shape == "interval" || d.shape == "box") {
    if (static_cast<int>(d.lo.size()) != dim) throw std::invalid_argument("clip: domain dimension");
    return intersect_box(cell, d) ? op(u, cell) : 0.0;
  }
  if constexpr (dim == 2) {
    const ClippedField clipped(u, d, level);
    return op(clipped, cell);
  } else {
    throw std::invalid_argument("clip: discs and polygons are 2D");
  }
}

}  // namespace

bool box_inside(const Box<2>& cell, const DomainShape& d) {
  if (d.shape != "disc" && d.shape != "polygon") return false;
  if (d.shape == "polygon" && d.vertices.size() < 6) return false;
  for (double x : {cell.lo[0], cell.hi[0]})
    for (double y : {cell.lo[1], cell.hi[1]})
      if (!point_inside(Point<2>{x, y}, d)) return false;
  // A disc is convex: its corners inside hold the box.  A polygon (not
  // necessarily convex) also must not reach into the box: no edge may meet
  // it (Liang–Barsky clip of each edge to the closed box).
  if (d.shape == "disc") return true;
  const std::size_t m = d.vertices.size() / 2;
  for (std::size_t i = 0; i < m; ++i) {
    const double px = d.vertices[2 * i], py = d.vertices[2 * i + 1];
    const double dx = d.vertices[2 * ((i + 1) % m)] - px, dy = d.vertices[2 * ((i + 1) % m) + 1] - py;
    double s0 = 0.0, s1 = 1.0;
    const double p0[2] = {px, py}, dir[2] = {dx, dy};
    for (int k = 0; k < 2 && s0 <= s1; ++k) {
      if (dir[k] == 0.0) {
        if (p0[k] < cell.lo[k] || p0[k] > cell.hi[k]) s1 = -1.0;
        continue;
      }
      double a = (cell.lo[k] - p0[k]) / dir[k], b = (cell.hi[k] - p0[k]) / dir[k];
      if (a > b) std::swap(a, b);
      s0 = std::max(s0, a), s1 = std::min(s1, b);
    }
    if (s0 <= s1) return false;
  }
  return true;
}

namespace {
template <int dim>
bool inside(const Box<dim>& cell, const DomainShape& d) {
  if constexpr (dim == 2) return box_inside(cell, d);
  if constexpr (dim == 3)
    if (d.shape == "ball") return classify(cell, ball_of(d)) == BallCut::inside;
  (void)cell, (void)d;
  return false;
}

// A box cut by a ball's sphere (3D): ball_cell.hpp's rule, not the
// clipped-field path (whose nested adaptive sections are ~10³ times the cost
// there); a box missing the ball is empty.
template <int dim>
bool cut_by_ball(const Box<dim>& cell, const DomainShape& d) {
  if constexpr (dim == 3) {
    if (d.shape == "ball") return classify(cell, ball_of(d)) != BallCut::inside;
  } else {
    if (d.shape == "ball") throw std::invalid_argument("clip: a ball is 3D");
  }
  (void)cell;
  return false;
}

template <int dim>
const Box<3>& as3(const Box<dim>& cell) {
  if constexpr (dim == 3) return cell;
  throw std::logic_error("as3: not 3D");
}
template <int dim>
const Field<3>& as3(const Field<dim>& u) {
  if constexpr (dim == 3) return u;
  throw std::logic_error("as3: not 3D");
}
}  // namespace

template <int dim>
double cell_integral_clipped(const Field<dim>& u, const Box<dim>& cell,
                             const DomainShape& d, double t) {
  if (inside(cell, d)) return cell_integral(u, cell, t);
  if (cut_by_ball(cell, d))
    return classify(as3(cell), ball_of(d)) == BallCut::cut ? ball_cell_integral(as3(u), as3(cell), ball_of(d), t) : 0.0;
  return with_clip(u, cell, d, [t](const Field<dim>& f, const Box<dim>& b) {
    return cell_integral(f, b, t);
  });
}

template <int dim>
double clipped_volume(const Box<dim>& cell, const DomainShape& d) {
  if (inside(cell, d)) {
    double v = 1.0;
    for (int i = 0; i < dim; ++i) v *= cell.hi[i] - cell.lo[i];
    return v;
  }
  if (cut_by_ball(cell, d))
    return classify(as3(cell), ball_of(d)) == BallCut::cut ? ball_cell_volume(as3(cell), ball_of(d)) : 0.0;
  const ConstantField<dim> one(1.0);
  return cell_integral_clipped(one, cell, d, 0.0);
}

template <int dim>
double cell_average_clipped(const Field<dim>& u, const Box<dim>& cell,
                            const DomainShape& d, double t) {
  const double v = clipped_volume(cell, d);
  if (!(v > 0)) throw std::domain_error("cell_average_clipped: the cell misses the domain");
  return cell_integral_clipped(u, cell, d, t) / v;
}

template <int dim>
double cell_deviation_clipped(const Field<dim>& u, const Box<dim>& cell,
                              const DomainShape& d, double t, double c, double p) {
  if (inside(cell, d)) return cell_deviation(u, cell, t, c, p);
  if (cut_by_ball(cell, d)) return cell_deviations_clipped(u, cell, d, t, c, {p}).front();
  if (d.shape == "interval" || d.shape == "box")
    return with_clip(u, cell, d, [&](const Field<dim>& f, const Box<dim>& b) {
      return cell_deviation(f, b, t, c, p);
    });
  // The clipped field is c⁺ outside Ω (ClippedField::outside): subtract
  // |c⁺ − c|^p |B \ Ω|.  What is left of that part is its quadrature's
  // error (the rules' absolute floor, kCellTolerance |B|, stops them early
  // on so small a value: 1.5e-5 of it on a disc cut cell): it can leave a
  // cell where u ≡ c at −1e-22, so the result is kept ≥ 0, as the integrand
  // is (a NaN stays a NaN).
  double vol = 1.0;
  for (int i = 0; i < dim; ++i) vol *= cell.hi[i] - cell.lo[i];
  const double all = with_clip(
      u, cell, d, [&](const Field<dim>& f, const Box<dim>& b) { return cell_deviation(f, b, t, c, p); }, &c);
  return std::max(all - std::pow(ClippedField::outside(c) - c, p) * (vol - clipped_volume(cell, d)), 0.0);
}

template <int dim>
std::vector<double> cell_deviations_clipped(const Field<dim>& u, const Box<dim>& cell,
                                            const DomainShape& d, double t, double c,
                                            const std::vector<double>& ps) {
  if (inside(cell, d)) return cell_deviations(u, cell, t, c, ps);
  if (cut_by_ball(cell, d)) {
    if (classify(as3(cell), ball_of(d)) == BallCut::outside) return std::vector<double>(ps.size(), 0.0);
    return ball_cell_deviations(as3(u), as3(cell), ball_of(d), t, c, ps);
  }
  std::vector<double> out;
  for (double p : ps) out.push_back(cell_deviation_clipped(u, cell, d, t, c, p));
  return out;
}

#define SPHCONV_INSTANTIATE(d)                                                              \
  template std::vector<double> cell_deviations_clipped<d>(const Field<d>&, const Box<d>&,  \
                                                          const DomainShape&, double, double, \
                                                          const std::vector<double>&);     \
  template double cell_integral_clipped<d>(const Field<d>&, const Box<d>&,                 \
                                           const DomainShape&, double);                    \
  template double clipped_volume<d>(const Box<d>&, const DomainShape&);                    \
  template double cell_average_clipped<d>(const Field<d>&, const Box<d>&,                  \
                                          const DomainShape&, double);                     \
  template double cell_deviation_clipped<d>(const Field<d>&, const Box<d>&,                \
                                            const DomainShape&, double, double, double);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv::reference
