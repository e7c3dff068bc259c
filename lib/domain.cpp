#include "lib/domain.hpp"

#include <limits>

namespace sphconv {

template <int dim>
BoundaryPoint<dim> BoxDomain<dim>::nearest_boundary(const Vec<dim>& x) const {
  BoundaryPoint<dim> b;
  b.y = std::numeric_limits<double>::infinity();
  b.xbar = x;
  b.normal = Vec<dim>::Zero();
  for (int i = 0; i < dim; ++i) {
    if (box_.periodic[i]) continue;
    for (int side = 0; side < 2; ++side) {
      const double wall = side ? box_.hi[i] : box_.lo[i];
      const double y = side ? wall - x[i] : x[i] - wall;
      if (y < b.y) {
        b.y = y;
        b.xbar = x;
        b.xbar[i] = wall;
        b.normal = Vec<dim>::Zero();
        b.normal[i] = side ? 1.0 : -1.0;
      }
    }
  }
  return b;
}

template <int dim>
void BoxDomain<dim>::mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const {
  // The walls within reach, at most one per axis (walls are > 2 radius apart).
  int axis[dim];
  double wall[dim];
  int n = 0;
  for (int i = 0; i < dim; ++i) {
    if (box_.periodic[i]) continue;
    if (x[i] - box_.lo[i] < radius) axis[n] = i, wall[n++] = box_.lo[i];
    else if (box_.hi[i] - x[i] < radius) axis[n] = i, wall[n++] = box_.hi[i];
  }
  // Every non-empty combination of them.
  for (int mask = 1; mask < (1 << n); ++mask) {
    MirrorImage<dim> m;
    m.x = x;
    m.xbar = x;
    for (int j = 0; j < n; ++j)
      if (mask >> j & 1) {
        m.x[axis[j]] = 2.0 * wall[j] - x[axis[j]];
        m.xbar[axis[j]] = wall[j];
      }
    m.jacobian = 1.0;
    out.push_back(m);
  }
}

template <int dim>
Vec<dim> BoxDomain<dim>::fold_back(const Vec<dim>& x) const {
  Vec<dim> y = x;
  for (int i = 0; i < dim; ++i) {
    if (box_.periodic[i]) continue;
    if (y[i] < box_.lo[i]) y[i] = 2.0 * box_.lo[i] - y[i];
    else if (y[i] > box_.hi[i]) y[i] = 2.0 * box_.hi[i] - y[i];
  }
  return y;
}

template <int dim>
DiscDomain<dim>::DiscDomain(const Vec<dim>& center, double radius) : c_(center), R_(radius) {
  box_.lo = c_ - Vec<dim>::Constant(R_);
  box_.hi = c_ + Vec<dim>::Constant(R_);
  box_.periodic.fill(false);
}

template <int dim>
double DiscDomain<dim>::volume() const {
  return dim == 2 ? 3.14159265358979323846 * R_ * R_ : 0.0;
}

template <int dim>
BoundaryPoint<dim> DiscDomain<dim>::nearest_boundary(const Vec<dim>& x) const {
  BoundaryPoint<dim> b;
  const Vec<dim> d = x - c_;
  const double r = d.norm();
  b.normal = r > 0.0 ? Vec<dim>(d / r) : Vec<dim>::UnitX();  // the centre: any direction
  b.y = R_ - r;
  b.xbar = c_ + R_ * b.normal;
  return b;
}

template <int dim>
void DiscDomain<dim>::mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const {
  const Vec<dim> d = x - c_;
  const double r = d.norm();
  if (!(R_ - r < radius) || r <= 0.0) return;
  MirrorImage<dim> m;
  m.x = c_ + ((2.0 * R_ - r) / r) * d;
  m.jacobian = (2.0 * R_ - r) / r;
  m.xbar = c_ + (R_ / r) * d;
  out.push_back(m);
}

template <int dim>
Vec<dim> DiscDomain<dim>::fold_back(const Vec<dim>& x) const {
  const Vec<dim> d = x - c_;
  const double r = d.norm();
  if (r <= R_) return x;
  return c_ + ((2.0 * R_ - r) / r) * d;  // M⁻¹ = M: the same radial reflection
}

// Only 2D discs are reachable from a scene; 1D and 3D exist for the dimension-generic solver setup.
template class DiscDomain<1>;
template class DiscDomain<2>;
template class DiscDomain<3>;
template class BoxDomain<1>;
template class BoxDomain<2>;
template class BoxDomain<3>;

}  // namespace sphconv
