#include "lib/neighbours.hpp"

#include <algorithm>
#include <stdexcept>

namespace sphconv {

template <int dim>
CellList<dim>::CellList(const PeriodicBox<dim>& box, double radius) : box_(box), radius_(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("neighbour radius must be > 0");
  for (int i = 0; i < dim; ++i) {
    const double L = box.hi[i] - box.lo[i];
    if (!(L > 0.0)) throw std::invalid_argument("box must have hi > lo on every axis");
    if (box.periodic[i] && !(L > 2.0 * radius))
      throw std::invalid_argument("periodic box length must exceed 2 × the support radius");
    n_[i] = std::max(1L, static_cast<long>(std::floor(L / radius)));
    width_[i] = L / static_cast<double>(n_[i]);
  }
}

template <int dim>
std::size_t CellList<dim>::cell_of(const Vec<dim>& x) const {
  std::size_t c = 0, stride = 1;
  for (int i = 0; i < dim; ++i) {
    // Points outside the box (ghosts, round-off) go to the nearest cell.
    long j = static_cast<long>(std::floor((x[i] - box_.lo[i]) / width_[i]));
    j = std::clamp(j, 0L, n_[i] - 1);
    c += static_cast<std::size_t>(j) * stride;
    stride *= static_cast<std::size_t>(n_[i]);
  }
  return c;
}

template <int dim>
std::vector<std::uint32_t> CellList<dim>::cell_order(const std::vector<Vec<dim>>& x) const {
  std::vector<std::size_t> cell(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) cell[k] = cell_of(x[k]);
  std::vector<std::uint32_t> order(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return cell[a] < cell[b]; });
  return order;
}

template <int dim>
void CellList<dim>::find_pairs(const std::vector<Vec<dim>>& x, PairList<dim>& out) const {
  out.clear();
  std::size_t ncells = 1;
  for (int i = 0; i < dim; ++i) ncells *= static_cast<std::size_t>(n_[i]);
  // Counting sort of the points by cell: start_[c] .. start_[c+1] in sorted_.
  start_.assign(ncells + 1, 0);
  for (const auto& xk : x) ++start_[cell_of(xk) + 1];
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(x.size());
  next_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < x.size(); ++k) sorted_[next_[cell_of(x[k])]++] = static_cast<std::uint32_t>(k);
  // The neighbouring cell indices along each axis, without repeats (a
  // periodic axis with fewer than 3 cells wraps onto itself).
  const double r2 = radius_ * radius_;
  std::array<long, dim> cj{};
  for (std::size_t c = 0; c < ncells; ++c) {
    {
      std::size_t rest = c;
      for (int i = 0; i < dim; ++i) {
        cj[i] = static_cast<long>(rest % static_cast<std::size_t>(n_[i]));
        rest /= static_cast<std::size_t>(n_[i]);
      }
    }
    std::array<std::array<long, 3>, dim> nb{};
    std::array<int, dim> count{};
    for (int i = 0; i < dim; ++i) {
      for (long o = -1; o <= 1; ++o) {
        long j = cj[i] + o;
        if (box_.periodic[i]) j = (j % n_[i] + n_[i]) % n_[i];
        else if (j < 0 || j >= n_[i]) continue;
        bool seen = false;
        for (int q = 0; q < count[i]; ++q) seen = seen || nb[i][q] == j;
        if (!seen) nb[i][count[i]++] = j;
      }
    }
    // Loop over the product of the per-axis neighbour lists.
    std::array<int, dim> it{};
    while (true) {
      std::size_t b = 0, stride = 1;
      for (int i = 0; i < dim; ++i) {
        b += static_cast<std::size_t>(nb[i][it[i]]) * stride;
        stride *= static_cast<std::size_t>(n_[i]);
      }
      for (std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
        const std::uint32_t k = sorted_[a];
        for (std::uint32_t e = start_[b]; e < start_[b + 1]; ++e) {
          const std::uint32_t l = sorted_[e];
          if (l <= k) continue;
          const Vec<dim> d = box_.displacement(x[k], x[l]);
          const double d2 = d.squaredNorm();
          if (d2 < r2) {
            out.k.push_back(k);
            out.l.push_back(l);
            out.d.push_back(d);
            out.r.push_back(std::sqrt(d2));
          }
        }
      }
      int i = 0;
      while (i < dim && ++it[i] == count[i]) it[i++] = 0;
      if (i == dim) break;
    }
  }
}

template <int dim>
void brute_force_pairs(const PeriodicBox<dim>& box, double radius, const std::vector<Vec<dim>>& x,
                       PairList<dim>& out) {
  out.clear();
  for (std::uint32_t k = 0; k < x.size(); ++k)
    for (std::uint32_t l = k + 1; l < x.size(); ++l) {
      const Vec<dim> d = box.displacement(x[k], x[l]);
      if (d.squaredNorm() < radius * radius) {
        out.k.push_back(k);
        out.l.push_back(l);
        out.d.push_back(d);
        out.r.push_back(d.norm());
      }
    }
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;
template void brute_force_pairs(const PeriodicBox<1>&, double, const std::vector<Vec<1>>&, PairList<1>&);
template void brute_force_pairs(const PeriodicBox<2>&, double, const std::vector<Vec<2>>&, PairList<2>&);
template void brute_force_pairs(const PeriodicBox<3>&, double, const std::vector<Vec<3>>&, PairList<3>&);

}  // namespace sphconv
