#include "lib/method/lattice_stencil.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/method/pair_geometry.hpp"

namespace sphconv {

template <int dim>
std::vector<std::uint32_t> lattice_order(const PeriodicBox<dim>& box, const std::vector<Vec<dim>>& x,
                                         std::vector<long>& n) {
  const std::size_t N = x.size();
  n.assign(dim, 0);
  if (N == 0) return {};
  for (int a = 0; a < dim; ++a)
    if (!box.periodic[static_cast<std::size_t>(a)]) return {};
  // Sites per axis: the distinct coordinates (within 1e-9 of the box).
  std::size_t product = 1;
  for (int a = 0; a < dim; ++a) {
    std::vector<double> c(N);
    for (std::size_t k = 0; k < N; ++k) c[k] = x[k][a];
    std::sort(c.begin(), c.end());
    const double tol = 1e-9 * (box.hi[a] - box.lo[a]);
    long distinct = 1;
    for (std::size_t k = 1; k < N; ++k)
      if (c[k] - c[k - 1] > tol) ++distinct;
    n[static_cast<std::size_t>(a)] = distinct;
    product *= static_cast<std::size_t>(distinct);
  }
  if (product != N) return {};
  // Each particle's site i = round((x − x_0)/Δ) mod n, within 1e-9 Δ.
  std::vector<std::uint32_t> order(N, UINT32_MAX);
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t site = 0;
    for (int a = 0; a < dim; ++a) {
      const long m = n[static_cast<std::size_t>(a)];
      const double spacing = (box.hi[a] - box.lo[a]) / static_cast<double>(m);
      const double q = (x[k][a] - x[0][a]) / spacing;
      const double i = std::round(q);
      if (!(std::abs(q - i) <= 1e-9)) return {};
      const long wrapped = ((static_cast<long>(i) % m) + m) % m;
      site = site * static_cast<std::size_t>(m) + static_cast<std::size_t>(wrapped);
    }
    if (order[site] != UINT32_MAX) return {};  // two particles on one site
    order[site] = static_cast<std::uint32_t>(k);
  }
  return order;
}

template <int dim>
LatticeStencil build_lattice_stencil(const PeriodicBox<dim>& box, const std::vector<long>& n,
                                     const Kernel<dim>& kernel, const Vec<dim>& velocity) {
  LatticeStencil st;
  st.dim = dim;
  st.n = n;
  st.spacing.assign(dim, 0.0);
  const double eps = kernel.support_radius();
  std::array<long, dim> reach{};
  for (int a = 0; a < dim; ++a) {
    const auto m = static_cast<std::size_t>(a);
    st.spacing[m] = (box.hi[a] - box.lo[a]) / static_cast<double>(n[m]);
    if (!(2.0 * eps < box.hi[a] - box.lo[a]))
      throw std::invalid_argument("pairs = \"lattice\": ε = " + std::to_string(eps) +
                                  " must be below half the box length " +
                                  std::to_string(box.hi[a] - box.lo[a]) + " on axis " + std::to_string(a));
    reach[m] = static_cast<long>(std::floor(eps / st.spacing[m]));
  }
  // Every o in the box [−reach, reach]^d, axis 0 slowest, with 0 < |oΔ| < ε.
  std::array<long, dim> o{};
  for (int a = 0; a < dim; ++a) o[static_cast<std::size_t>(a)] = -reach[static_cast<std::size_t>(a)];
  std::vector<double> r;
  while (true) {
    Vec<dim> d;
    for (int a = 0; a < dim; ++a) d[a] = static_cast<double>(o[static_cast<std::size_t>(a)]) * st.spacing[static_cast<std::size_t>(a)];
    const double rr = d.norm();
    if (rr > 0.0 && rr < eps) {
      st.offset.insert(st.offset.end(), o.begin(), o.end());
      r.push_back(rr);
    }
    int a = dim - 1;
    while (a >= 0 && o[static_cast<std::size_t>(a)] == reach[static_cast<std::size_t>(a)]) {
      o[static_cast<std::size_t>(a)] = -reach[static_cast<std::size_t>(a)];
      --a;
    }
    if (a < 0) break;
    ++o[static_cast<std::size_t>(a)];
  }
  st.coef.resize(r.size());
  kernel.gradient_norms(r.data(), st.coef.data(), r.size());
  for (double& c : st.coef) c *= 2.0;  // (35): coef = 2 χ |A_kl| with χ ≡ 1
  update_lattice_directions(st, velocity);
  return st;
}

template <int dim>
void update_lattice_directions(LatticeStencil& st, const Vec<dim>& velocity) {
  st.s.resize(st.size());
  for (std::size_t p = 0; p < st.size(); ++p) {
    Vec<dim> d;
    for (int a = 0; a < dim; ++a)
      d[a] = static_cast<double>(st.offset[p * dim + static_cast<std::size_t>(a)]) * st.spacing[static_cast<std::size_t>(a)];
    st.s[p] = velocity.dot(pair_direction(d, d.norm()));
  }
}

#define SPHCONV_INSTANTIATE(D)                                                                                   \
  template std::vector<std::uint32_t> lattice_order<D>(const PeriodicBox<D>&, const std::vector<Vec<D>>&,         \
                                                       std::vector<long>&);                                      \
  template LatticeStencil build_lattice_stencil<D>(const PeriodicBox<D>&, const std::vector<long>&,              \
                                                   const Kernel<D>&, const Vec<D>&);                             \
  template void update_lattice_directions<D>(LatticeStencil&, const Vec<D>&);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv
