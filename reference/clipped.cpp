#include "reference/clipped.hpp"

#include <algorithm>
#include <cmath>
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
    return out;
  }

 private:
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
