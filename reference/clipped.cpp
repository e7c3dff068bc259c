#include "reference/clipped.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/initial_fields.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

// u inside a disc or polygon, 0 outside; the clip boundary adds breaks.
class ClippedField final : public Field<2> {
 public:
  ClippedField(const Field<2>& u, const DomainShape& d) : u_(u), d_(d) {
    for (std::size_t i = 0; i + 1 < d.vertices.size(); i += 2)
      v_.push_back({d.vertices[i], d.vertices[i + 1]});
  }

  double operator()(const Point<2>& x, double t) const override {
    return inside(x) ? u_(x, t) : 0.0;
  }

  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override {
    auto out = u_.breaks(x0, axis, a, b, t);
    const int o = 1 - axis;
    if (d_.shape == "disc") {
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
    if (d_.shape == "disc") {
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
  // implements both already, for polar cells).  Only crossings inside the
  // closed cell are listed: others are no kinks of this cell's integrand,
  // and each extra split costs a Gauss–Kronrod rule of inner integrals.
  void boundary_crossings(int axis, const Box<2>& cell, double t,
                          std::vector<double>& out) const {
    if (d_.shape == "disc") {
      const Point<2> c{d_.center[0], d_.center[1]};
      const double r = d_.radius;
      // The arc's angles run over one turn starting opposite the cell
      // (arc_breaks lists the open interval): a break on the cut would lie
      // on the far side of the circle, outside the cell unless the cell
      // holds the whole disc, where the ±1e-9 overlap catches it.
      const double mid0 = 0.5 * (cell.lo[0] + cell.hi[0]) - c[0];
      const double mid1 = 0.5 * (cell.lo[1] + cell.hi[1]) - c[1];
      const double th0 = std::atan2(-mid1, -mid0);
      for (double th : u_.arc_breaks(c, r, th0 - 1e-9, th0 + 2 * std::numbers::pi + 1e-9, t)) {
        const Point<2> x{c[0] + r * std::cos(th), c[1] + r * std::sin(th)};
        if (in_cell(x, cell)) out.push_back(x[axis]);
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
      // (Liang–Barsky), widened by a hair: a crossing on the cell's side is
      // found by the corner lines too, a duplicate is harmless.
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
      if (!(s1 >= s0)) continue;
      const double pad = 1e-9 * L;
      for (double s : u_.line_breaks(p, dir, s0 - pad, s1 + pad, t))
        out.push_back(p[axis] + s * dir[axis]);
    }
  }

  static bool in_cell(const Point<2>& x, const Box<2>& cell) {
    const double pad0 = 1e-9 * (cell.hi[0] - cell.lo[0]);
    const double pad1 = 1e-9 * (cell.hi[1] - cell.lo[1]);
    return x[0] >= cell.lo[0] - pad0 && x[0] <= cell.hi[0] + pad0 &&
           x[1] >= cell.lo[1] - pad1 && x[1] <= cell.hi[1] + pad1;
  }

  bool inside(const Point<2>& x) const {
    if (d_.shape == "disc") {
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
  std::vector<Point<2>> v_;
};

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
template <int dim, class Op>
double with_clip(const Field<dim>& u, Box<dim> cell, const DomainShape& d, Op op) {
  if (d.shape == "interval" || d.shape == "box") {
    if (static_cast<int>(d.lo.size()) != dim) throw std::invalid_argument("clip: domain dimension");
    return intersect_box(cell, d) ? op(u, cell) : 0.0;
  }
  if constexpr (dim == 2) {
    const ClippedField clipped(u, d);
    return op(clipped, cell);
  } else {
    throw std::invalid_argument("clip: discs and polygons are 2D");
  }
}

}  // namespace

template <int dim>
double cell_integral_clipped(const Field<dim>& u, const Box<dim>& cell,
                             const DomainShape& d, double t) {
  return with_clip(u, cell, d, [t](const Field<dim>& f, const Box<dim>& b) {
    return cell_integral(f, b, t);
  });
}

template <int dim>
double clipped_volume(const Box<dim>& cell, const DomainShape& d) {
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
  // Outside Ω the clipped field is 0, so subtract the outside part |c|^p |B \ Ω|.
  double vol = 1.0;
  for (int i = 0; i < dim; ++i) vol *= cell.hi[i] - cell.lo[i];
  if (d.shape == "interval" || d.shape == "box")
    return with_clip(u, cell, d, [&](const Field<dim>& f, const Box<dim>& b) {
      return cell_deviation(f, b, t, c, p);
    });
  const double all = with_clip(u, cell, d, [&](const Field<dim>& f, const Box<dim>& b) {
    return cell_deviation(f, b, t, c, p);
  });
  return all - std::pow(std::abs(c), p) * (vol - clipped_volume(cell, d));
}

#define SPHCONV_INSTANTIATE(d)                                                              \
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
