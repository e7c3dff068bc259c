#include "lib/method/domain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lib/method/fault_injection.hpp"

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
  constexpr double pi = 3.14159265358979323846;
  return dim == 2 ? pi * R_ * R_ : dim == 3 ? 4.0 / 3.0 * pi * R_ * R_ * R_ : 2.0 * R_;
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
  // |det DM| at x: the radial reflection r ↦ 2R − r stretches each of the
  // dim − 1 tangential directions by (2R − r)/r and keeps the radial length
  // (|d(2R − r)/dr| = 1): ((2R − r)/r)^(dim−1), the weight factor of (20).
  const double stretch = (2.0 * R_ - r) / r;
  m.jacobian = dim == 1 ? 1.0 : dim == 2 ? stretch : stretch * stretch;
  if (fault_injection::injected(fault_injection::Fault::ghost_disc_weight_one)) m.jacobian = 1.0;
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

template <int dim>
PolygonDomain<dim>::PolygonDomain(const std::vector<std::vector<double>>& vertices, PolygonCorners corners) {
  if (dim != 2) throw std::invalid_argument("a polygon is 2D");
  const std::size_t m = vertices.size();
  if (m < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
  for (const auto& p : vertices) {
    if (p.size() != 2 || !std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw std::invalid_argument("a polygon vertex is a pair of finite numbers [x, y]");
    Vec<dim> x = Vec<dim>::Zero();
    x[0] = p[0];
    if constexpr (dim >= 2) x[1] = p[1];
    v_.push_back(x);
  }
  box_.lo = box_.hi = v_[0];
  box_.periodic.fill(false);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec<dim>& a = v_[i];
    const Vec<dim>& b = v_[(i + 1) % m];
    const Vec<dim>& c = v_[(i + 2) % m];
    box_.lo = box_.lo.cwiseMin(a);
    box_.hi = box_.hi.cwiseMax(a);
    if constexpr (dim >= 2) {
      const double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
      if (!(cross > 0.0)) throw std::invalid_argument("polygon vertices must be convex and counter-clockwise");
      area_ += 0.5 * (a[0] * b[1] - b[0] * a[1]);
      Vec<dim> n = Vec<dim>::Zero();
      const double len = (b - a).norm();
      n[0] = (b[1] - a[1]) / len;  // outward for a counter-clockwise polygon
      n[1] = -(b[0] - a[0]) / len;
      n_.push_back(n);
      c_.push_back(n.dot(a));
    }
  }
  // The corners: vertex i joins edge i−1 (normal n_{i−1}) and edge i (n_i).
  corners_.resize(m);
  if constexpr (dim == 2) {
    using Mat = Eigen::Matrix<double, dim, dim>;
    const double pi = 3.14159265358979323846;
    for (std::size_t i = 0; i < m; ++i) {
      const Vec<dim> a = v_[(i + 1) % m] - v_[i], b = v_[(i + m - 1) % m] - v_[i];
      const double alpha = std::atan2(a[0] * b[1] - a[1] * b[0], a.dot(b));  // in (0, π): convex
      const long order = std::lround(pi / alpha);
      Corner& c = corners_[i];
      c.sin_alpha = std::sin(alpha);
      if (order < 2 || std::abs(order * alpha - pi) > 1e-9 * pi) continue;  // α ≠ π/m (relative 1e-9)
      c.m = static_cast<int>(order);
      // D_m generated by R_1 = I − 2 n_i n_iᵀ and R_2 = I − 2 n_{i−1} n_{i−1}ᵀ:
      // ρ = R_2 R_1 is the rotation by 2α; the elements are ρ^k and ρ^k R_1,
      // k = 0..m−1, with ρ⁰ R_1 = R_1 and ρ R_1 = R_2 the edge mirrors.
      const Mat R1 = Mat::Identity() - 2.0 * n_[i] * n_[i].transpose();
      const Mat R2 = Mat::Identity() - 2.0 * n_[(i + m - 1) % m] * n_[(i + m - 1) % m].transpose();
      const Mat rho = R2 * R1;
      Mat power = Mat::Identity();
      for (int k = 1; k < c.m; ++k) {
        power = rho * power;                        // ρ^k
        c.maps.push_back(power);                    // a rotation by 2kα
        if (k >= 2) c.maps.push_back(power * R1);   // the reflection across the line at angle kα
      }
      if (corners == PolygonCorners::edge_mirrors_only) c.maps.clear();
    }
  }
}

template <int dim>
BoundaryPoint<dim> PolygonDomain<dim>::nearest_boundary(const Vec<dim>& x) const {
  BoundaryPoint<dim> b;
  b.y = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_.size(); ++i) {
    const double y = c_[i] - n_[i].dot(x);
    if (y < b.y) {
      b.y = y;
      b.normal = n_[i];
      b.xbar = x + y * n_[i];
    }
  }
  return b;
}

template <int dim>
Vec<dim> PolygonDomain<dim>::nearest_on_edge(std::size_t i, const Vec<dim>& x) const {
  const Vec<dim>& a = v_[i];
  const Vec<dim>& e = v_[(i + 1) % v_.size()];
  const double s = std::clamp((x - a).dot(e - a) / (e - a).squaredNorm(), 0.0, 1.0);
  return a + s * (e - a);
}

template <int dim>
Vec<dim> PolygonDomain<dim>::nearest_on_boundary(const Vec<dim>& x) const {
  double best = std::numeric_limits<double>::infinity();
  Vec<dim> foot = x;
  for (std::size_t i = 0; i < v_.size(); ++i) {
    const Vec<dim> p = nearest_on_edge(i, x);
    if ((x - p).norm() < best) best = (x - p).norm(), foot = p;
  }
  return foot;
}

template <int dim>
bool PolygonDomain<dim>::contains(const Vec<dim>& x) const {
  for (std::size_t i = 0; i < n_.size(); ++i)
    if (!(n_[i].dot(x) <= c_[i])) return false;
  return true;
}

template <int dim>
double PolygonDomain<dim>::distance(const Vec<dim>& x) const {
  return contains(x) ? 0.0 : (x - nearest_on_boundary(x)).norm();
}

template <int dim>
void PolygonDomain<dim>::mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const {
  const std::size_t first = out.size(), m = v_.size();
  std::vector<std::size_t> edge_of;  // the edge whose mirror each image is (m for a corner image)
  for (std::size_t i = 0; i < m; ++i) {
    const double y = c_[i] - n_[i].dot(x);
    if (!(y < radius)) continue;
    MirrorImage<dim> im;
    im.x = x + 2.0 * y * n_[i];
    im.xbar = x + y * n_[i];
    // The foot may lie beyond the edge's ends (near a corner): b is taken
    // at the nearest point of the edge itself.
    im.xbar = nearest_on_edge(i, im.xbar);
    im.jacobian = 1.0;
    out.push_back(im);
    edge_of.push_back(i);
  }
  // The corner images of the π/m vertices (see the class comment).  An image
  // in a sector g(W) not adjacent to W is at angular distance ≥ α from W, so
  // its distance to Ω is ≥ |x − V| sin α: only particles with
  // |x − V| sin α < radius can have one within reach.
  const double same = 1e-9 * radius;
  for (std::size_t i = 0; i < m; ++i) {
    const Corner& c = corners_[i];
    if (c.m == 0 || c.maps.empty()) continue;
    const Vec<dim> d = x - v_[i];
    if (!(d.norm() * c.sin_alpha < radius)) continue;
    for (const auto& g : c.maps) {
      MirrorImage<dim> im;
      im.x = v_[i] + g * d;
      if (!(distance(im.x) < radius)) continue;
      bool twice = false;  // against images of other vertices and of edges not meeting at vertex i
      for (std::size_t j = first; j < out.size() && !twice; ++j) {
        const std::size_t e = edge_of[j - first];
        if (e == i || e == (i + m - 1) % m) continue;
        twice = (out[j].x - im.x).norm() < same;
      }
      if (twice) continue;
      im.xbar = v_[i];
      im.jacobian = 1.0;
      out.push_back(im);
      edge_of.push_back(m);
    }
  }
}

template <int dim>
Vec<dim> PolygonDomain<dim>::fold_back(const Vec<dim>& x) const {
  // Reflect across the edge line that x is farthest beyond, until x is in Ω.
  // In a wedge of angle α each reflection brings x at least α closer (in
  // angle) to it, so ⌈π/α⌉ + 1 steps suffice near one corner; 100 covers
  // every corner wider than 2°.
  Vec<dim> z = x;
  for (int step = 0; step < 100; ++step) {
    double worst = 0.0;
    std::size_t at = n_.size();
    for (std::size_t i = 0; i < n_.size(); ++i) {
      const double out = n_[i].dot(z) - c_[i];
      if (out > worst) worst = out, at = i;
    }
    if (at == n_.size()) return z;
    z -= 2.0 * worst * n_[at];
  }
  // Not folded in: the nearest point of ∂Ω.
  return nearest_on_boundary(z);
}

template <int dim>
std::vector<std::vector<double>> PolygonDomain<dim>::offset_vertices(double delta) const {
  std::vector<std::vector<double>> out;
  const std::size_t m = n_.size();
  for (std::size_t i = 0; i < m; ++i) {
    // Vertex i is where edges i−1 and i meet; intersect the shifted lines.
    const Vec<dim>& n1 = n_[(i + m - 1) % m];
    const Vec<dim>& n2 = n_[i];
    const double c1 = c_[(i + m - 1) % m] - delta, c2 = c_[i] - delta;
    const double det = n1[0] * n2[1] - n1[1] * n2[0];
    out.push_back({(c1 * n2[1] - c2 * n1[1]) / det, (n1[0] * c2 - n2[0] * c1) / det});
  }
  return out;
}

template class PolygonDomain<2>;

// Only 2D discs are reachable from a scene; 1D and 3D exist for the dimension-generic solver setup.
template class DiscDomain<1>;
template class DiscDomain<2>;
template class DiscDomain<3>;
template class BoxDomain<1>;
template class BoxDomain<2>;
template class BoxDomain<3>;

}  // namespace sphconv
