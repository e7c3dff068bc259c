#include "lib/harness/cell_quadrature.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "lib/method/domain.hpp"
#include "lib/method/slab_schedule.hpp"
#include "reference/clipped.hpp"
#include "reference/polar.hpp"
#include "reference/quadrature.hpp"

namespace sphconv {

namespace {

// One particle's cell: a box, or (ring sets) an annular sector.
template <int dim>
struct Cell {
  const ParticleSet<dim>& p;
  std::size_t k;

  reference::PolarCell polar(double r_max) const {
    reference::PolarCell c;
    c.center = {p.disc_center[0], p.disc_center[1]};
    c.r0 = p.polar_cell[k][0];
    c.r1 = std::min(p.polar_cell[k][1], r_max);
    c.theta0 = p.polar_cell[k][2];
    c.theta1 = p.polar_cell[k][3];
    return c;
  }
  double average(const reference::Field<dim>& u, double t) const {
    if (p.clip_disc_radius > 0.0)
      return reference::cell_average_clipped(u, to_reference_box(p.cell_lo[k], p.cell_hi[k]), disc(p.clip_disc_radius), t);
    if (!p.clip_polygon.empty())
      return reference::cell_average_clipped(u, to_reference_box(p.cell_lo[k], p.cell_hi[k]), polygon(p.clip_polygon), t);
    if constexpr (dim == 2)
      if (!p.polar_cell.empty()) return reference::cell_average_polar(u, polar(p.polar_cell[k][1]), t);
    return reference::cell_average(u, to_reference_box(p.cell_lo[k], p.cell_hi[k]), t);
  }
  // The disc (2D) or ball (3D) of `radius` about the lattice's centre.
  reference::DomainShape disc(double radius) const {
    if constexpr (dim == 3) return reference::ball_shape(p.disc_center[0], p.disc_center[1], p.disc_center[2], radius);
    return reference::disc_shape(p.disc_center[0], p.disc_center[1], radius);
  }
  static reference::DomainShape polygon(const std::vector<double>& vertices) { return reference::polygon_shape(vertices); }
  // B_k ⊂ K, K as in deviations() (the polygon `clip` is convex, so B_k is
  // inside if its corners are).
  bool inside(const Vec<dim>& klo, const Vec<dim>& khi, double r_max, const std::vector<double>& clip) const {
    if constexpr (dim == 2) {
      const Vec<2> lo = p.cell_lo[k], hi = p.cell_hi[k];
      const std::array<Vec<2>, 4> corners{lo, Vec<2>(hi[0], lo[1]), hi, Vec<2>(lo[0], hi[1])};
      if (!p.polar_cell.empty()) return p.polar_cell[k][1] <= r_max;
      if (p.clip_disc_radius > 0.0) {
        for (const auto& q : corners)
          if (!((q - p.disc_center).norm() <= r_max)) return false;
        return true;
      }
      if (!p.clip_polygon.empty()) {
        const std::size_t m = clip.size() / 2;
        if (m < 3) return false;
        for (const auto& q : corners)
          for (std::size_t i = 0; i < m; ++i) {
            const double ax = clip[2 * i], ay = clip[2 * i + 1];
            const double bx = clip[2 * ((i + 1) % m)], by = clip[2 * ((i + 1) % m) + 1];
            if ((bx - ax) * (q[1] - ay) - (by - ay) * (q[0] - ax) < 0.0) return false;  // right of a→b: outside
          }
        return true;
      }
    }
    if constexpr (dim == 3)
      if (p.clip_disc_radius > 0.0) {  // the ball r <= r_max holds the box if its farthest corner is in it
        Vec<3> far;
        for (int i = 0; i < 3; ++i)
          far[i] = std::max(std::abs(p.cell_lo[k][i] - p.disc_center[i]), std::abs(p.cell_hi[k][i] - p.disc_center[i]));
        return far.norm() <= r_max;
      }
    for (int i = 0; i < dim; ++i)
      if (p.cell_lo[k][i] < klo[i] || p.cell_hi[k][i] > khi[i]) return false;
    return true;
  }
  // ∫_{B_k ∩ {r ≤ r_max}} |c − u|^q for each q of qs, B_k a ring cell: one
  // sampling of the cell for all of them where the fixed rule applies.
  std::vector<double> polar_deviations(const reference::Field<dim>& u, double t, double c, const std::vector<double>& qs,
                                       double r_max) const {
    if constexpr (dim == 2) {
      const auto cell = polar(r_max);
      if (!(cell.r1 > cell.r0)) return std::vector<double>(qs.size(), 0.0);
      try {
        return reference::cell_deviations_polar(u, cell, t, c, qs);
      } catch (const std::runtime_error& e) {
        std::ostringstream m;
        m.precision(17);
        m << e.what() << " [ring cell of particle " << p.id[k] << ": r in (" << cell.r0 << ", " << cell.r1
          << "), theta in (" << cell.theta0 << ", " << cell.theta1 << "), c = " << c << ", p = " << (qs.size() == 1 ? qs[0] : 0.0) << ", t = " << t << "]";
        throw std::runtime_error(m.str());
      }
    } else {
      (void)u, (void)t, (void)c, (void)r_max;
      return std::vector<double>(qs.size(), 0.0);
    }
  }
  // ∫_{B_k ∩ K} |c − u|^q for each q of qs, K = the box [klo, khi], the disc
  // (ball) r ≤ r_max or (clipped cells) the polygon `clip`; 0 if the intersection
  // is empty.  A cell the fixed rule takes is sampled once for all q
  // (reference::cell_deviations*).
  std::vector<double> deviations(const reference::Field<dim>& u, double t, double c, const std::vector<double>& qs,
                                 const Vec<dim>& klo, const Vec<dim>& khi, double r_max,
                                 const std::vector<double>& clip = {}) const {
    if (!p.polar_cell.empty()) return polar_deviations(u, t, c, qs, r_max);
    if (p.clip_disc_radius > 0.0 || !p.clip_polygon.empty()) {
      const auto box = to_reference_box(p.cell_lo[k], p.cell_hi[k]);
      const auto shape = p.clip_disc_radius > 0.0 ? disc(r_max) : polygon(clip.empty() ? p.clip_polygon : clip);
      if ((p.clip_disc_radius > 0.0 && !(r_max > 0.0)) || !(reference::clipped_volume(box, shape) > 0.0))
        return std::vector<double>(qs.size(), 0.0);
      return reference::cell_deviations_clipped(u, box, shape, t, c, qs);
    }
    const Vec<dim> lo = p.cell_lo[k].cwiseMax(klo), hi = p.cell_hi[k].cwiseMin(khi);
    if ((hi - lo).minCoeff() <= 0.0) return std::vector<double>(qs.size(), 0.0);
    return reference::cell_deviations(u, to_reference_box(lo, hi), t, c, qs);
  }
};

// f(k) for every cell k on the threads of the run, in blocks of consecutive
// cells handed out dynamically (cells cost from microseconds to seconds).
// Once a cell has thrown, the cells after it are skipped; the lowest k's
// exception is rethrown.
template <class F>
void for_each_cell(std::size_t n, F&& f) {
  constexpr std::size_t kBlock = 8;
  std::mutex lock;
  std::atomic<std::size_t> failed_at{n};
  std::exception_ptr failure;
  parallel_for_each(
      static_cast<long>((n + kBlock - 1) / kBlock),
      [&](long b) {
        const std::size_t k0 = static_cast<std::size_t>(b) * kBlock, k1 = std::min(n, k0 + kBlock);
        for (std::size_t k = k0; k < k1 && k < failed_at.load(std::memory_order_relaxed); ++k) {
          try {
            f(k);
          } catch (...) {
            const std::lock_guard<std::mutex> guard(lock);
            if (k < failed_at.load()) failed_at = k, failure = std::current_exception();
            return;
          }
        }
      },
      quadrature_worker_seconds());
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

double& quadrature_worker_seconds() {
  thread_local double seconds = 0.0;
  return seconds;
}

template <int dim>
void set_cell_averages(ParticleSet<dim>& p, const reference::Field<dim>& u0, double t) {
  u0.prepare(t);  // before the cells go to the threads
  for_each_cell(p.size(), [&](std::size_t k) { p.u[k] = Cell<dim>{p, k}.average(u0, t); });
}

template <int dim>
ErrorNorms error_norms(const ParticleSet<dim>& p, const reference::Field<dim>& exact, double t,
                       const PeriodicBox<dim>& box, double delta, const std::vector<double>& p_loc) {
  ErrorNorms e;
  e.loc_distance = delta;
  exact.prepare(t);  // before the cells go to the threads (reference::Field::prepare)
  const double inf = std::numeric_limits<double>::infinity();
  // The whole domain, and K_δ.
  Vec<dim> lo = Vec<dim>::Constant(-inf), hi = Vec<dim>::Constant(inf), klo = box.lo, khi = box.hi;
  for (int i = 0; i < dim; ++i)
    if (!box.periodic[i]) klo[i] += delta, khi[i] -= delta;
  double R = 0.0;
  for (const auto& c : p.polar_cell) R = std::max(R, c[1]);
  if (p.clip_disc_radius > 0.0) R = p.clip_disc_radius;
  // K_δ of a polygon: its edges moved inward by δ (convex: the offset polygon).
  std::vector<double> inner;
  if (!p.clip_polygon.empty()) {
    std::vector<std::vector<double>> v;
    for (std::size_t i = 0; i + 1 < p.clip_polygon.size(); i += 2) v.push_back({p.clip_polygon[i], p.clip_polygon[i + 1]});
    if constexpr (dim == 2)
      for (const auto& q : PolygonDomain<2>(v).offset_vertices(delta)) inner.insert(inner.end(), q.begin(), q.end());
  }
  double l2sq = 0.0, l2sq_loc = 0.0;
  std::vector<double> lp(p_loc.size(), 0.0);
  // The exponents of K_δ: 1 and 2 (L¹_loc, L²_loc), then those of p_loc
  // that are neither (p = 1 or 2 of p_loc are the same integrals).
  std::vector<double> q_loc{1.0, 2.0};
  std::vector<std::size_t> at_loc(p_loc.size());
  for (std::size_t i = 0; i < p_loc.size(); ++i) {
    at_loc[i] = p_loc[i] == 1.0 ? 0 : p_loc[i] == 2.0 ? 1 : q_loc.size();
    if (at_loc[i] == q_loc.size()) q_loc.push_back(p_loc[i]);
  }
  // Per cell: L¹, L², L¹_loc, L²_loc, |u_k − u(x_k)|, then the p_loc.
  const std::size_t stride = 5 + p_loc.size();
  std::vector<double> per_cell(p.size() * stride);
  for_each_cell(p.size(), [&](std::size_t k) {
    const Cell<dim> cell{p, k};
    // A cell inside K_δ (most of them) has B_k ∩ K_δ = B_k: its local
    // integrals are the whole cell's, not worth a second quadrature.
    const bool inside = cell.inside(klo, khi, R - delta, inner);
    std::vector<double> whole = cell.deviations(exact, t, p.u[k], inside ? q_loc : std::vector<double>{1.0, 2.0}, lo, hi, R);
    const std::vector<double> local =
        inside ? std::move(whole) : cell.deviations(exact, t, p.u[k], q_loc, klo, khi, R - delta, inner);
    double* out = per_cell.data() + k * stride;
    out[0] = inside ? local[0] : whole[0];
    out[1] = inside ? local[1] : whole[1];
    out[2] = local[0];
    out[3] = local[1];
    out[4] = std::abs(p.u[k] - exact(to_reference_point(p.x[k]), t));
    for (std::size_t i = 0; i < p_loc.size(); ++i) out[5 + i] = local[at_loc[i]];
  });
  // The sums in the order of the cells, as the serial loop took them.
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double* v = per_cell.data() + k * stride;
    e.l1 += v[0];
    l2sq += v[1];
    e.linf = std::max(e.linf, v[4]);
    e.l1_loc += v[2];
    l2sq_loc += v[3];
    for (std::size_t i = 0; i < p_loc.size(); ++i) lp[i] += v[5 + i];
  }
  e.l2 = std::sqrt(l2sq);
  e.l2_loc = std::sqrt(l2sq_loc);
  for (std::size_t i = 0; i < p_loc.size(); ++i) e.lp_loc.push_back(std::pow(lp[i], 1.0 / p_loc[i]));
  return e;
}

template void set_cell_averages(ParticleSet<1>&, const reference::Field<1>&, double);
template void set_cell_averages(ParticleSet<2>&, const reference::Field<2>&, double);
template void set_cell_averages(ParticleSet<3>&, const reference::Field<3>&, double);
template ErrorNorms error_norms(const ParticleSet<1>&, const reference::Field<1>&, double, const PeriodicBox<1>&, double,
                                const std::vector<double>&);
template ErrorNorms error_norms(const ParticleSet<2>&, const reference::Field<2>&, double, const PeriodicBox<2>&, double,
                                const std::vector<double>&);
template ErrorNorms error_norms(const ParticleSet<3>&, const reference::Field<3>&, double, const PeriodicBox<3>&, double,
                                const std::vector<double>&);

}  // namespace sphconv
