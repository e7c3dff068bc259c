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

template class BoxDomain<1>;
template class BoxDomain<2>;
template class BoxDomain<3>;

}  // namespace sphconv
