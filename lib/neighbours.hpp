// Neighbour search by cell lists: all pairs k < l with |x_k − x_l| < radius
// (strictly: a pair at exactly the support radius has ∇ζ^ε = 0 and is left
// out; tests/lib pins this), by the minimum image on periodic axes.
//
// The box is cut into n_i = floor(L_i / radius) cells per axis (cell width ≥
// radius), so each point's neighbours lie in the 3^d cells around its own:
// O(N) for bounded neighbour counts.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/box.hpp"

namespace sphconv {

// The half list of interacting pairs: k[p] < l[p], d[p] = x_l − x_k (minimum
// image), r[p] = |d[p]|.
template <int dim>
struct PairList {
  std::vector<std::uint32_t> k, l;
  std::vector<Vec<dim>> d;
  std::vector<double> r;
  std::size_t size() const { return k.size(); }
  void clear() {
    k.clear();
    l.clear();
    d.clear();
    r.clear();
  }
};

template <int dim>
class CellList {
 public:
  // Throws std::invalid_argument if a periodic axis is not longer than
  // 2 × radius (a particle would meet two images of the same neighbour).
  CellList(const PeriodicBox<dim>& box, double radius);

  // The permutation that sorts points into cell order (stable within a cell).
  std::vector<std::uint32_t> cell_order(const std::vector<Vec<dim>>& x) const;

  // All pairs of points closer than the radius; `out` keeps its capacity.
  void find_pairs(const std::vector<Vec<dim>>& x, PairList<dim>& out) const;

  const PeriodicBox<dim>& box() const { return box_; }
  double radius() const { return radius_; }

 private:
  std::size_t cell_of(const Vec<dim>& x) const;

  PeriodicBox<dim> box_;
  double radius_;
  std::array<long, dim> n_{};
  Vec<dim> width_;
  // Scratch of find_pairs: reused, so a rebuild every step allocates nothing.
  mutable std::vector<std::uint32_t> start_, sorted_, next_;
};

// The same pairs by testing all N(N−1)/2 of them: the oracle of the tests.
template <int dim>
void brute_force_pairs(const PeriodicBox<dim>& box, double radius, const std::vector<Vec<dim>>& x,
                       PairList<dim>& out);

}  // namespace sphconv
