// Neighbour search by cell lists: every unordered pair of points closer than
// the radius, once (strictly: a pair at exactly the support radius has
// ∇ζ^ε = 0 and is left out; tests/lib pins this), by the minimum image on
// periodic axes.
//
// The box is cut into n_i = floor(L_i / radius) cells per axis (cell width ≥
// radius), so a point's neighbours lie in the 3^d cells around its own.  Each
// pair is found once by a half stencil: from a point in cell c, the later
// points of c and all points of the "forward" cells c + o, o ≠ 0 in
// {−1, 0, 1}^d with its last non-zero component positive.  Of o and −o exactly
// one is forward, so no candidate is tested twice and none is discarded.  On a
// periodic axis the image of a wrapped cell is a fixed shift ±L of its points,
// so the displacement needs no rounding per candidate.  (A periodic axis of
// two cells would see the other cell as both c − 1 and c + 1; it is made one
// cell, where the minimum image is taken per candidate.)
//
// The pairs come grouped by their first point k (rows: the loops of (35) keep
// k's sums in registers) and by slab, the cells of one index along the last
// axis.  A slab's pairs touch only its own points and those of the next slab,
// so the slabs of one pass (lib/method/slab_schedule.hpp) are processed in parallel
// without two threads writing one particle, and in an order that does not
// depend on the number of threads.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/method/box.hpp"

namespace sphconv {

// The pairs once each: d[p] = x_l − x_k (minimum image), r[p] = |d[p]|;
// pairs slab_start[j] .. slab_start[j + 1] are those of slab j, in rows of
// equal k.  k < l does NOT hold in general.
template <int dim>
struct PairList {
  std::vector<std::uint32_t> k, l;
  std::vector<Vec<dim>> d;
  std::vector<double> r;
  std::vector<std::size_t> slab_start;
  std::size_t size() const { return k.size(); }
  void clear() {
    k.clear();
    l.clear();
    d.clear();
    r.clear();
    slab_start.clear();
  }
};

// The candidates of the points of one cell, for a visitor that finds its
// pairs itself: the points begin .. end in cell order, with coordinates
// x[i][e] and particles id[e]; for each, first the later points of the cell
// (d = x_e − x_k), then those of each forward run q in turn (d = (x_e − x_k)
// + shift[q]; a run is one forward cell, or several contiguous in memory
// with one shift); the pairs are those with |d|² < r2, in that order.
template <int dim>
struct CellCandidates {
  static constexpr int max_forward = (dim == 1 ? 3 : dim == 2 ? 9 : 27) / 2;
  std::array<const double*, dim> x{};
  const std::uint32_t* id = nullptr;
  double r2 = 0.0;
  std::uint32_t begin = 0, end = 0;
  int forward = 0;
  std::array<std::uint32_t, max_forward> forward_begin{}, forward_end{};
  std::array<Vec<dim>, max_forward> shift{};
};

template <int dim>
class CellList {
 public:
  // Throws std::invalid_argument if a periodic axis is not longer than
  // 2 × radius (a particle would meet two images of the same neighbour).
  CellList(const PeriodicBox<dim>& box, double radius);

  // The permutation that sorts points into cell order (stable within a cell).
  // It does not bin them: bin() before enumerating their pairs.
  std::vector<std::uint32_t> cell_order(const std::vector<Vec<dim>>& x) const;

  // All pairs of points closer than the radius; `out` keeps its capacity.
  void find_pairs(const std::vector<Vec<dim>>& x, PairList<dim>& out) const;

  // Sorts the points into the cells; for_each_pair_in_slab then enumerates
  // the pairs of a slab (concurrently for different slabs) until the next bin.
  void bin(const std::vector<Vec<dim>>& x) const;
  // The same for x = the points of the last cell_order() permuted by its
  // result: they are in cell order, so their sort is known (the identity,
  // the same cells' starts) and only the coordinates are copied — the sort
  // and every point's cell are not computed a second time (a moving step
  // re-sorts and then bins the same points).  std::logic_error if x has not
  // as many points as that cell_order() had.
  void bin_in_cell_order(const std::vector<Vec<dim>>& x) const;
  // visitor.begin_row(k), visitor.pair(k, l, d, r²) for every pair of row k,
  // visitor.end_row(k), for every point k of slab j (in cell order).  A
  // visitor with cell(const CellCandidates&) is instead handed each cell's
  // candidates, to find the same pairs in the same order (below), except on
  // a periodic axis of one cell; it reads the coordinates as bin() copied
  // them.
  template <class Visitor>
  void for_each_pair_in_slab(long j, const std::vector<Vec<dim>>& x, Visitor& visitor) const;

  long slabs() const { return n_[dim - 1]; }
  // The slab of a point: its cell's index along the last axis.
  long slab_of(const Vec<dim>& x) const { return static_cast<long>(cell_of(x) / cells_per_slab()); }
  std::size_t cells_per_slab() const {
    std::size_t c = 1;
    for (int i = 0; i + 1 < dim; ++i) c *= static_cast<std::size_t>(n_[i]);
    return c;
  }
  const PeriodicBox<dim>& box() const { return box_; }
  double radius() const { return radius_; }

 private:
  std::size_t cell_of(const Vec<dim>& x) const;
  // The counting sort of bin (start_, sorted_), without the coordinates' copy.
  void sort_into_cells(const std::vector<Vec<dim>>& x) const;
  void copy_sorted_coordinates(const std::vector<Vec<dim>>& x) const;

  PeriodicBox<dim> box_;
  double radius_;
  std::array<long, dim> n_{};
  Vec<dim> width_;
  std::array<bool, dim> min_image_{};  // periodic axis of one cell: round per candidate
  std::vector<std::array<int, dim>> forward_;  // the forward offsets o
  // Scratch of bin: reused, so a rebuild every step allocates nothing.
  // sorted_coord_[i][e] = x[sorted_[e]][i]: a cell's candidates contiguous.
  mutable std::vector<std::uint32_t> start_, sorted_, cell_;
  mutable std::array<std::vector<double>, dim> sorted_coord_;
};

// The same pairs by testing all N(N−1)/2 of them (k < l): the oracle of the tests.
template <int dim>
void brute_force_pairs(const PeriodicBox<dim>& box, double radius, const std::vector<Vec<dim>>& x,
                       PairList<dim>& out);

// A candidate to the visitor if it is within the radius.  (The on-the-fly
// loop does not come here: it takes whole cells, cell(), and keeps the near
// candidates without a branch, lib/method/near_candidates.hpp.  Handing it
// every candidate one by one through a visitor's member count had been
// measured slower: 59 against 75 M pairs/s.)
template <class Visitor, int dim>
[[gnu::always_inline]] inline void offer(Visitor& visitor, std::uint32_t k, std::uint32_t l, const Vec<dim>& d,
                                         double r2) {
  const double d2 = d.squaredNorm();
  if (d2 < r2) visitor.pair(k, l, d, d2);
}

template <int dim>
template <class Visitor>
void CellList<dim>::for_each_pair_in_slab(long j, const std::vector<Vec<dim>>& x, Visitor& visitor) const {
  const std::size_t per_slab = cells_per_slab();
  const double r2 = radius_ * radius_;
  const Vec<dim> L = box_.length();
  constexpr int max_forward = CellCandidates<dim>::max_forward;
  std::array<std::size_t, max_forward> cells{};
  std::array<Vec<dim>, max_forward> shift{};
  for (std::size_t c = static_cast<std::size_t>(j) * per_slab; c < static_cast<std::size_t>(j + 1) * per_slab; ++c) {
    std::array<long, dim> cj{};
    {
      std::size_t rest = c;
      for (int i = 0; i < dim; ++i) {
        cj[i] = static_cast<long>(rest % static_cast<std::size_t>(n_[i]));
        rest /= static_cast<std::size_t>(n_[i]);
      }
    }
    // The forward cells of c that exist, with the shift of their image.
    int count = 0;
    for (const auto& o : forward_) {
      std::size_t b = 0, stride = 1;
      Vec<dim> s = Vec<dim>::Zero();
      bool inside = true;
      for (int i = 0; i < dim; ++i) {
        long q = cj[i] + o[i];
        if (q < 0 || q >= n_[i]) {
          if (!box_.periodic[i]) {
            inside = false;
            break;
          }
          s[i] = q < 0 ? -L[i] : L[i];
          q = q < 0 ? q + n_[i] : q - n_[i];
        }
        b += static_cast<std::size_t>(q) * stride;
        stride *= static_cast<std::size_t>(n_[i]);
      }
      if (!inside) continue;
      cells[count] = b;
      shift[count] = s;
      ++count;
    }
    const auto minimum_image = [&](Vec<dim>& d) {
      for (int i = 0; i < dim; ++i)
        if (min_image_[i]) d[i] -= L[i] * std::round(d[i] / L[i]);
    };
    bool any_min_image = false;
    for (int i = 0; i < dim; ++i) any_min_image = any_min_image || min_image_[i];
    if constexpr (requires { visitor.cell(CellCandidates<dim>{}); }) {
      if (!any_min_image) {
        CellCandidates<dim> cc;
        for (int i = 0; i < dim; ++i) cc.x[i] = sorted_coord_[i].data();
        cc.id = sorted_.data();
        cc.r2 = r2;
        cc.begin = start_[c], cc.end = start_[c + 1];
        // Forward cells whose candidates follow each other in the sorted
        // points (neighbours along the first axis, or with only empty cells
        // between them) and that have one shift, as one run: the same
        // candidates in the same order, in fewer and longer runs (2D: 4 → 2,
        // 3D: 13 → 5 away from the box's edges), so fewer masked tails.
        int runs = 0;
        for (int q = 0; q < count; ++q) {
          const std::uint32_t b0 = start_[cells[q]], b1 = start_[cells[q] + 1];
          if (runs > 0 && cc.forward_end[runs - 1] == b0 && cc.shift[runs - 1] == shift[q]) {
            cc.forward_end[runs - 1] = b1;
          } else {
            cc.forward_begin[runs] = b0, cc.forward_end[runs] = b1, cc.shift[runs] = shift[q];
            ++runs;
          }
        }
        cc.forward = runs;
        visitor.cell(cc);
        continue;
      }
    }
    for (std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
      const std::uint32_t k = sorted_[a];
      const Vec<dim> xk = x[k];
      visitor.begin_row(k);
      for (std::uint32_t e = a + 1; e < start_[c + 1]; ++e) {
        const std::uint32_t l = sorted_[e];
        Vec<dim> d = x[l] - xk;
        if (any_min_image) minimum_image(d);
        offer(visitor, k, l, d, r2);
      }
      for (int q = 0; q < count; ++q) {
        const std::size_t b = cells[q];
        // x_l + s − x_k as (x_l − x_k) + s: the old minimum image's rounding.
        const Vec<dim> xks = xk;
        for (std::uint32_t e = start_[b]; e < start_[b + 1]; ++e) {
          const std::uint32_t l = sorted_[e];
          Vec<dim> d = (x[l] - xks) + shift[q];
          if (any_min_image) minimum_image(d);
          offer(visitor, k, l, d, r2);
        }
      }
      visitor.end_row(k);
    }
  }
}

}  // namespace sphconv
