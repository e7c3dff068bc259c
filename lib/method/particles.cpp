#include "lib/method/particles.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "lib/method/box_ball_intersection.hpp"
#include "lib/method/box_disc_intersection.hpp"

namespace sphconv {

template <int dim>
double ParticleSet<dim>::total_weight() const {
  double s = 0.0;
  for (double wk : w) s += wk;
  return s;
}

template <int dim>
double ParticleSet<dim>::mass() const {
  double s = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) s += w[k] * u[k];
  return s;
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  if (v.empty()) return;
  std::vector<T> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
  v.swap(out);
}
}  // namespace

template <int dim>
void ParticleSet<dim>::permute(const std::vector<std::uint32_t>& order) {
  apply(x, order);
  apply(w, order);
  apply(u, order);
  apply(cell_lo, order);
  apply(cell_hi, order);
  apply(id, order);
  apply(polar_cell, order);
}

template <int dim>
ParticleSet<dim> make_lattice(const PeriodicBox<dim>& box, double h, Vec<dim>* spacing) {
  if (!(h > 0.0)) throw std::invalid_argument("lattice spacing h must be > 0");
  std::array<long, dim> n{};
  Vec<dim> dx;
  // The count in double first: L/h beyond long's range would overflow lround
  // (h = 1e-19 gave one particle) and the product of the n_i overflow long.
  double count = 1.0;
  for (int i = 0; i < dim; ++i) count *= std::max(1.0, std::round((box.hi[i] - box.lo[i]) / h));
  if (!(count <= static_cast<double>(1L << 31)))
    throw std::invalid_argument("lattice too large: " + std::to_string(count) + " cells (at most 2^31)");
  long total = 1;
  for (int i = 0; i < dim; ++i) {
    const double L = box.hi[i] - box.lo[i];
    n[i] = std::max(1L, std::lround(L / h));
    dx[i] = L / static_cast<double>(n[i]);
    total *= n[i];
  }
  if (spacing) *spacing = dx;
  ParticleSet<dim> p;
  p.x.resize(total);
  p.w.assign(total, dx.prod());
  p.u.assign(total, 0.0);
  p.cell_lo.resize(total);
  p.cell_hi.resize(total);
  p.id.resize(total);
  for (long k = 0; k < total; ++k) {
    long rest = k;
    Vec<dim> lo;
    for (int i = 0; i < dim; ++i) {
      const long j = rest % n[i];
      rest /= n[i];
      // Cell faces from the integer index: adjacent cells share faces exactly.
      lo[i] = box.lo[i] + (box.hi[i] - box.lo[i]) * static_cast<double>(j) / static_cast<double>(n[i]);
      p.cell_hi[k][i] = box.lo[i] + (box.hi[i] - box.lo[i]) * static_cast<double>(j + 1) / static_cast<double>(n[i]);
    }
    p.cell_lo[k] = lo;
    p.x[k] = 0.5 * (lo + p.cell_hi[k]);
    p.id[k] = static_cast<std::uint32_t>(k);
  }
  return p;
}

template <int dim>
ParticleSet<dim> make_jittered_lattice(const PeriodicBox<dim>& box, double h, double jitter,
                                       std::uint64_t seed, Vec<dim>* spacing) {
  if (!(jitter >= 0.0 && jitter <= 1.0)) throw std::invalid_argument("jitter must be in [0, 1]");
  ParticleSet<dim> p = make_lattice(box, h, spacing);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  for (std::size_t k = 0; k < p.size(); ++k)
    for (int i = 0; i < dim; ++i)
      p.x[k][i] += jitter * (p.cell_hi[k][i] - p.cell_lo[k][i]) * offset(rng);
  return p;
}

template <int dim>
ParticleSet<dim> make_rings(const Vec<dim>& center, double radius, double h) {
  static_assert(dim >= 1);
  if constexpr (dim != 2) {
    throw std::invalid_argument("ring particle sets are 2D");
  } else {
    if (!(h > 0.0 && radius > 0.0)) throw std::invalid_argument("rings need h > 0 and R > 0");
    if (!(radius / h <= 1e5)) throw std::invalid_argument("rings: more than 1e5 rings (R/h = " + std::to_string(radius / h) + ")");
    const long m = std::max(1L, std::lround(radius / h));
    const double dr = radius / static_cast<double>(m);
    constexpr double pi = 3.14159265358979323846;
    ParticleSet<dim> p;
    p.disc_center = center;
    auto add = [&](const Vec<dim>& x, double w, std::array<double, 4> cell) {
      p.id.push_back(static_cast<std::uint32_t>(p.x.size()));
      p.x.push_back(x);
      p.w.push_back(w);
      p.u.push_back(0.0);
      // The bounding box of the sector (for output only: the cell is polar).
      p.cell_lo.push_back(x);
      p.cell_hi.push_back(x);
      p.polar_cell.push_back(cell);
    };
    add(center, pi * dr * dr, {0.0, dr, 0.0, 2.0 * pi});
    for (long j = 1; j < m; ++j) {
      const double r0 = dr * static_cast<double>(j), r1 = r0 + dr;
      const long n = std::max(1L, std::lround(2.0 * pi * 0.5 * (r0 + r1) / dr));
      const double dth = 2.0 * pi / static_cast<double>(n);
      const double area = 0.5 * dth * (r1 * r1 - r0 * r0);
      // Centroid radius of an annular sector: (2/3)(r1³ − r0³)/(r1² − r0²) · sin(Δθ/2)/(Δθ/2).
      const double rc = 2.0 / 3.0 * (r1 * r1 * r1 - r0 * r0 * r0) / (r1 * r1 - r0 * r0) *
                        std::sin(0.5 * dth) / (0.5 * dth);
      // Alternate rings are offset by half a sector, as in common ring sets.
      const double offset = (j % 2) * 0.5 * dth;
      for (long i = 0; i < n; ++i) {
        const double th0 = offset + dth * static_cast<double>(i), th = th0 + 0.5 * dth;
        Vec<dim> x = center;
        x[0] += rc * std::cos(th);
        x[1] += rc * std::sin(th);
        add(x, area, {r0, r1, th0, th0 + dth});
      }
    }
    return p;
  }
}

template <int dim>
ParticleSet<dim> make_clipped_lattice(const std::vector<std::vector<double>>& vertices, double h) {
  if constexpr (dim != 2) {
    throw std::invalid_argument("polygons are 2D");
  } else {
    PeriodicBox<2> box;
    box.lo = box.hi = Vec<2>(vertices[0][0], vertices[0][1]);
    for (const auto& v : vertices) {
      box.lo = box.lo.cwiseMin(Vec<2>(v[0], v[1]));
      box.hi = box.hi.cwiseMax(Vec<2>(v[0], v[1]));
    }
    ParticleSet<2> lattice = make_lattice(box, h);
    ParticleSet<2> p;
    for (const auto& v : vertices) p.clip_polygon.insert(p.clip_polygon.end(), {v[0], v[1]});
    const std::size_t m = vertices.size();
    for (std::size_t k = 0; k < lattice.size(); ++k) {
      const Vec<2> lo = lattice.cell_lo[k], hi = lattice.cell_hi[k];
      std::vector<Vec<2>> poly{lo, Vec<2>(hi[0], lo[1]), hi, Vec<2>(lo[0], hi[1])};
      // Sutherland–Hodgman: clip by each edge's half-plane (left of a→b).
      for (std::size_t i = 0; i < m && !poly.empty(); ++i) {
        const Vec<2> a(vertices[i][0], vertices[i][1]), b(vertices[(i + 1) % m][0], vertices[(i + 1) % m][1]);
        auto side = [&](const Vec<2>& x) { return (b[0] - a[0]) * (x[1] - a[1]) - (b[1] - a[1]) * (x[0] - a[0]); };
        std::vector<Vec<2>> next;
        for (std::size_t j = 0; j < poly.size(); ++j) {
          const Vec<2>& P = poly[j];
          const Vec<2>& Q = poly[(j + 1) % poly.size()];
          const double sp = side(P), sq = side(Q);
          if (sp >= 0.0) next.push_back(P);
          if ((sp >= 0.0) != (sq >= 0.0)) next.push_back(P + (sp / (sp - sq)) * (Q - P));
        }
        poly.swap(next);
      }
      if (poly.size() < 3) continue;
      // Shoelace about the cell's corner: with absolute coordinates the O(1)
      // cross products cancel to O(h²) and lose ~1e-13 of the centroid.
      double area = 0.0;
      Vec<2> c = Vec<2>::Zero();
      for (std::size_t j = 0; j < poly.size(); ++j) {
        const Vec<2> P = poly[j] - lo;
        const Vec<2> Q = poly[(j + 1) % poly.size()] - lo;
        const double cross = P[0] * Q[1] - Q[0] * P[1];
        area += 0.5 * cross;
        c += cross * (P + Q) / 6.0;
      }
      if (!(area > 1e-14 * h * h)) continue;  // a cell touching Ω in a point or a segment
      p.id.push_back(static_cast<std::uint32_t>(p.x.size()));
      p.x.push_back(lo + c / area);
      p.w.push_back(area);
      p.u.push_back(0.0);
      p.cell_lo.push_back(lo);
      p.cell_hi.push_back(hi);
    }
    return p;
  }
}

template <int dim>
ParticleSet<dim> make_disc_lattice(const Vec<dim>& center, double radius, double h, Vec<dim>* spacing) {
  if constexpr (dim == 1) {
    throw std::invalid_argument("discs are 2D and balls 3D");
  } else {
    if (!(radius > 0.0)) throw std::invalid_argument(dim == 2 ? "disc radius must be > 0" : "ball radius must be > 0");
    PeriodicBox<dim> box;
    box.lo = center - Vec<dim>::Constant(radius);
    box.hi = center + Vec<dim>::Constant(radius);
    Vec<dim> dx;
    const ParticleSet<dim> lattice = make_lattice(box, h, &dx);
    if (spacing) *spacing = dx;
    ParticleSet<dim> p;
    p.disc_center = center;
    p.clip_disc_radius = radius;
    for (std::size_t k = 0; k < lattice.size(); ++k) {
      double measure;
      Vec<dim> centroid;
      bool whole;
      if constexpr (dim == 2) {
        const auto cut = intersect_box_disc(lattice.cell_lo[k], lattice.cell_hi[k], center, radius);
        measure = cut.area, centroid = cut.centroid, whole = cut.whole_box;
      } else {
        const auto cut = intersect_box_ball(lattice.cell_lo[k], lattice.cell_hi[k], center, radius);
        measure = cut.volume, centroid = cut.centroid, whole = cut.whole_box;
      }
      if (!(measure > 1e-14 * dx.prod())) continue;
      p.id.push_back(static_cast<std::uint32_t>(p.x.size()));
      p.x.push_back(whole ? lattice.x[k] : centroid);
      p.w.push_back(whole ? lattice.w[k] : measure);
      p.u.push_back(0.0);
      p.cell_lo.push_back(lattice.cell_lo[k]);
      p.cell_hi.push_back(lattice.cell_hi[k]);
    }
    return p;
  }
}

template ParticleSet<1> make_disc_lattice(const Vec<1>&, double, double, Vec<1>*);
template ParticleSet<2> make_disc_lattice(const Vec<2>&, double, double, Vec<2>*);
template ParticleSet<3> make_disc_lattice(const Vec<3>&, double, double, Vec<3>*);
template ParticleSet<1> make_clipped_lattice(const std::vector<std::vector<double>>&, double);
template ParticleSet<2> make_clipped_lattice(const std::vector<std::vector<double>>&, double);
template ParticleSet<3> make_clipped_lattice(const std::vector<std::vector<double>>&, double);
template ParticleSet<1> make_rings(const Vec<1>&, double, double);
template ParticleSet<2> make_rings(const Vec<2>&, double, double);
template ParticleSet<3> make_rings(const Vec<3>&, double, double);
template struct ParticleSet<1>;
template struct ParticleSet<2>;
template struct ParticleSet<3>;
template ParticleSet<1> make_lattice(const PeriodicBox<1>&, double, Vec<1>*);
template ParticleSet<2> make_lattice(const PeriodicBox<2>&, double, Vec<2>*);
template ParticleSet<3> make_lattice(const PeriodicBox<3>&, double, Vec<3>*);
template ParticleSet<1> make_jittered_lattice(const PeriodicBox<1>&, double, double, std::uint64_t, Vec<1>*);
template ParticleSet<2> make_jittered_lattice(const PeriodicBox<2>&, double, double, std::uint64_t, Vec<2>*);
template ParticleSet<3> make_jittered_lattice(const PeriodicBox<3>&, double, double, std::uint64_t, Vec<3>*);

}  // namespace sphconv
