#include "lib/cell_quadrature.hpp"

#include <algorithm>
#include <cmath>

#include "reference/quadrature.hpp"

namespace sphconv {

template <int dim>
void set_cell_averages(ParticleSet<dim>& p, const reference::Field<dim>& u0, double t) {
  for (std::size_t k = 0; k < p.size(); ++k)
    p.u[k] = reference::cell_average(u0, to_reference_box(p.cell_lo[k], p.cell_hi[k]), t);
}

template <int dim>
ErrorNorms error_norms(const ParticleSet<dim>& p, const reference::Field<dim>& exact, double t,
                       const PeriodicBox<dim>& box, double delta) {
  ErrorNorms e;
  e.loc_distance = delta;
  Vec<dim> klo = box.lo, khi = box.hi;
  for (int i = 0; i < dim; ++i)
    if (!box.periodic[i]) {
      klo[i] += delta;
      khi[i] -= delta;
    }
  double l2sq = 0.0, l2sq_loc = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto cell = to_reference_box(p.cell_lo[k], p.cell_hi[k]);
    const double d1 = reference::cell_deviation(exact, cell, t, p.u[k], 1.0);
    const double d2 = reference::cell_deviation(exact, cell, t, p.u[k], 2.0);
    e.l1 += d1;
    l2sq += d2;
    e.linf = std::max(e.linf, std::abs(p.u[k] - exact(to_reference_point(p.x[k]), t)));
    // The part of the cell in K_δ.
    const Vec<dim> lo = p.cell_lo[k].cwiseMax(klo), hi = p.cell_hi[k].cwiseMin(khi);
    if ((hi - lo).minCoeff() <= 0.0) continue;
    if (lo == p.cell_lo[k] && hi == p.cell_hi[k]) {
      e.l1_loc += d1;
      l2sq_loc += d2;
    } else {
      const auto part = to_reference_box(lo, hi);
      e.l1_loc += reference::cell_deviation(exact, part, t, p.u[k], 1.0);
      l2sq_loc += reference::cell_deviation(exact, part, t, p.u[k], 2.0);
    }
  }
  e.l2 = std::sqrt(l2sq);
  e.l2_loc = std::sqrt(l2sq_loc);
  return e;
}

template void set_cell_averages(ParticleSet<1>&, const reference::Field<1>&, double);
template void set_cell_averages(ParticleSet<2>&, const reference::Field<2>&, double);
template void set_cell_averages(ParticleSet<3>&, const reference::Field<3>&, double);
template ErrorNorms error_norms(const ParticleSet<1>&, const reference::Field<1>&, double, const PeriodicBox<1>&, double);
template ErrorNorms error_norms(const ParticleSet<2>&, const reference::Field<2>&, double, const PeriodicBox<2>&, double);
template ErrorNorms error_norms(const ParticleSet<3>&, const reference::Field<3>&, double, const PeriodicBox<3>&, double);

}  // namespace sphconv
