// Cell-list neighbour search against brute force, in 1, 2 and 3 D, periodic
// and not, on lattices and jittered lattices; and the cut-off semantics.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "lib/method/neighbours.hpp"
#include "lib/method/particles.hpp"

namespace sphconv {
namespace {

template <int dim>
std::set<std::pair<std::uint32_t, std::uint32_t>> as_set(const PairList<dim>& p) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> s;
  for (std::size_t i = 0; i < p.size(); ++i) s.insert(std::minmax(p.k[i], p.l[i]));
  EXPECT_EQ(s.size(), p.size()) << "a pair was listed twice";
  return s;
}

template <int dim>
void expect_same_as_brute_force(bool periodic, double h, double radius, double jitter) {
  PeriodicBox<dim> box;
  for (int i = 0; i < dim; ++i) {
    box.lo[i] = -0.3 * (i + 1);
    box.hi[i] = 0.7 + 0.1 * i;
    box.periodic[i] = periodic;
  }
  const auto p = make_jittered_lattice(box, h, jitter, 42);
  const CellList<dim> cells(box, radius);
  PairList<dim> fast, slow;
  cells.find_pairs(p.x, fast);
  brute_force_pairs(box, radius, p.x, slow);
  EXPECT_GT(slow.size(), 0u);
  EXPECT_EQ(as_set(fast), as_set(slow));
  // The displacements are the minimum images, identical to the oracle's.
  for (std::size_t i = 0; i < fast.size(); ++i)
    EXPECT_LT((fast.d[i] - box.displacement(p.x[fast.k[i]], p.x[fast.l[i]])).norm(), 1e-15);
  // Rows and slabs (lib/method/neighbours.hpp): a slab's pairs start in its own
  // points and end in its own or the next slab's, and each k has one row.
  ASSERT_EQ(fast.slab_start.size(), static_cast<std::size_t>(cells.slabs()) + 1);
  EXPECT_EQ(fast.slab_start.back(), fast.size());
  std::set<std::uint32_t> rows_seen;
  for (long j = 0; j < cells.slabs(); ++j)
    for (std::size_t i = fast.slab_start[j]; i < fast.slab_start[j + 1]; ++i) {
      EXPECT_EQ(cells.slab_of(p.x[fast.k[i]]), j);
      const long lj = cells.slab_of(p.x[fast.l[i]]);
      EXPECT_TRUE(lj == j || lj == (periodic ? (j + 1) % cells.slabs() : j + 1)) << "pair " << i << " of slab " << j;
      if (i == fast.slab_start[j] || fast.k[i] != fast.k[i - 1]) {
        EXPECT_TRUE(rows_seen.insert(fast.k[i]).second) << "row " << fast.k[i] << " split";
      }
    }
}

TEST(Neighbours, EqualBruteForce1D) {
  for (bool periodic : {false, true})
    for (double jitter : {0.0, 0.9}) expect_same_as_brute_force<1>(periodic, 0.01, 0.047, jitter);
}
TEST(Neighbours, EqualBruteForce2D) {
  for (bool periodic : {false, true})
    for (double jitter : {0.0, 0.9}) expect_same_as_brute_force<2>(periodic, 0.04, 0.13, jitter);
}
TEST(Neighbours, EqualBruteForce3D) {
  for (bool periodic : {false, true})
    for (double jitter : {0.0, 0.9}) expect_same_as_brute_force<3>(periodic, 0.1, 0.27, jitter);
}
TEST(Neighbours, FewCellsPerPeriodicAxis) {
  // radius just under L/2: one or two cells per axis, each neighbour cell once.
  expect_same_as_brute_force<2>(true, 0.1, 0.45, 0.5);
}

TEST(Neighbours, CutOffIsStrict) {
  // Exactly representable lattice: spacing 1/8, radius 2/8; the pair at
  // distance exactly 2/8 is out, at 1/8 in.
  PeriodicBox<1> box;
  box.periodic[0] = true;
  const auto p = make_lattice(box, 0.125);
  const CellList<1> cells(box, 0.25);
  PairList<1> pairs;
  cells.find_pairs(p.x, pairs);
  EXPECT_EQ(pairs.size(), p.size());  // only nearest neighbours: N pairs on a ring
  for (double r : pairs.r) EXPECT_EQ(r, 0.125);
}

TEST(Neighbours, PeriodicBoxMustExceedTwiceTheRadius) {
  PeriodicBox<2> box;
  box.periodic = {true, false};
  EXPECT_THROW(CellList<2>(box, 0.5), std::invalid_argument);
  EXPECT_NO_THROW(CellList<2>(box, 0.49));
}

}  // namespace
}  // namespace sphconv
