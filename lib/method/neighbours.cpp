#include "lib/method/neighbours.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "lib/method/slab_schedule.hpp"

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
    if (box.periodic[i] && n_[i] == 2) n_[i] = 1;  // header: two cells would see each other twice
    min_image_[i] = box.periodic[i] && n_[i] == 1;
    width_[i] = L / static_cast<double>(n_[i]);
  }
  // The forward offsets: last non-zero component positive; an axis of one
  // cell has only the offset 0.
  std::array<int, dim> o{};
  o.fill(-1);
  while (true) {
    bool valid = true;
    int last = 0;
    for (int i = 0; i < dim; ++i) {
      if (n_[i] == 1 && o[i] != 0) valid = false;
      if (o[i] != 0) last = o[i];
    }
    if (valid && last > 0) forward_.push_back(o);
    int i = 0;
    while (i < dim && ++o[i] == 2) o[i++] = -1;
    if (i == dim) break;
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
void CellList<dim>::bin(const std::vector<Vec<dim>>& x) const {
  sort_into_cells(x);
  copy_sorted_coordinates(x);
}

template <int dim>
void CellList<dim>::bin_in_cell_order(const std::vector<Vec<dim>>& x) const {
  if (x.size() != sorted_.size())
    throw std::logic_error("CellList::bin_in_cell_order: " + std::to_string(x.size()) +
                           " points, the last sort (cell_order) had " + std::to_string(sorted_.size()));
  // The stable counting sort of points already in cell order is the
  // identity, and the starts of the cells are those of the unpermuted points.
  std::iota(sorted_.begin(), sorted_.end(), 0u);
  copy_sorted_coordinates(x);
}

template <int dim>
void CellList<dim>::copy_sorted_coordinates(const std::vector<Vec<dim>>& x) const {
  for (auto& xi : sorted_coord_) xi.resize(x.size());
  for (std::size_t e = 0; e < x.size(); ++e)
    for (int i = 0; i < dim; ++i) sorted_coord_[i][e] = x[sorted_[e]][i];
}

template <int dim>
void CellList<dim>::sort_into_cells(const std::vector<Vec<dim>>& x) const {
  std::size_t ncells = 1;
  for (int i = 0; i < dim; ++i) ncells *= static_cast<std::size_t>(n_[i]);
  // Counting sort of the points by cell (stable): start_[c] .. start_[c+1] in sorted_.
  // Each point's cell on the threads of the run (a rebuild every step of
  // moving particles: this was the largest part of it left on one thread),
  // then the counts in point order.
  cell_.resize(x.size());
  parallel_blocks(static_cast<long>(x.size()),
                  [&](long k) { cell_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(cell_of(x[k])); });
  start_.assign(ncells + 1, 0);
  for (std::size_t k = 0; k < x.size(); ++k) ++start_[cell_[k] + 1];
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(x.size());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < x.size(); ++k) sorted_[next[cell_[k]]++] = static_cast<std::uint32_t>(k);
}

template <int dim>
std::vector<std::uint32_t> CellList<dim>::cell_order(const std::vector<Vec<dim>>& x) const {
  sort_into_cells(x);  // (not bin: the caller permutes the points and bins them again)
  return sorted_;
}

namespace {
template <int dim>
struct CollectPairs {
  PairList<dim>& out;
  void begin_row(std::uint32_t) {}
  void end_row(std::uint32_t) {}
  void pair(std::uint32_t k, std::uint32_t l, const Vec<dim>& d, double d2) {
    out.k.push_back(k);
    out.l.push_back(l);
    out.d.push_back(d);
    out.r.push_back(std::sqrt(d2));
  }
};
}  // namespace

template <int dim>
void CellList<dim>::find_pairs(const std::vector<Vec<dim>>& x, PairList<dim>& out) const {
  out.clear();
  bin(x);
  // Reserve for every candidate the half stencil offers (an upper bound on
  // the pairs): no reallocation and copy while the list grows (they took
  // more time than the search on 1e7 pairs), and capacity never touched costs
  // no memory.
  {
    std::size_t ncells = 1;
    for (int i = 0; i < dim; ++i) ncells *= static_cast<std::size_t>(n_[i]);
    std::size_t bound = 0;
    for (std::size_t c = 0; c < ncells; ++c) {
      const std::size_t nc = start_[c + 1] - start_[c];
      bound += nc * (nc - (nc > 0)) / 2 + nc * nc * forward_.size();  // own cell; forward cells ~ as full
    }
    bound = std::min(bound, x.size() * (x.size() - (x.size() > 0)) / 2);
    out.k.reserve(bound), out.l.reserve(bound), out.d.reserve(bound), out.r.reserve(bound);
  }
  CollectPairs<dim> collect{out};
  out.slab_start.push_back(0);
  for (long j = 0; j < slabs(); ++j) {
    for_each_pair_in_slab(j, x, collect);
    out.slab_start.push_back(out.size());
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
  out.slab_start = {0, out.size()};
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;
template void brute_force_pairs(const PeriodicBox<1>&, double, const std::vector<Vec<1>>&, PairList<1>&);
template void brute_force_pairs(const PeriodicBox<2>&, double, const std::vector<Vec<2>>&, PairList<2>&);
template void brute_force_pairs(const PeriodicBox<3>&, double, const std::vector<Vec<3>>&, PairList<3>&);

}  // namespace sphconv
