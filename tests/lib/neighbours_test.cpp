// Cell-list neighbour search against brute force, in 1, 2 and 3 D, periodic
// and not, on lattices and jittered lattices; and the cut-off semantics.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>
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

// What a visitor is handed, recorded: every pair (the pair() form) and every
// cell's candidates with their coordinates (the cell() form).
template <int dim>
struct RecordPairs {
  std::vector<double> seen;
  void begin_row(std::uint32_t k) { seen.push_back(-1.0 - k); }
  void end_row(std::uint32_t) {}
  void pair(std::uint32_t k, std::uint32_t l, const Vec<dim>& d, double d2) {
    seen.insert(seen.end(), {double(k), double(l), d2});
    for (int i = 0; i < dim; ++i) seen.push_back(d[i]);
  }
};
// The rows and pairs a cell() visitor is never handed, as no-ops.
template <int dim>
struct CellsOnly {
  std::vector<double> seen;
  void begin_row(std::uint32_t) {}
  void end_row(std::uint32_t) {}
  void pair(std::uint32_t, std::uint32_t, const Vec<dim>&, double) {}
};
template <int dim>
struct RecordCells : CellsOnly<dim> {
  using CellsOnly<dim>::seen;
  void cell(const CellCandidates<dim>& c) {
    const auto run = [&](std::uint32_t e0, std::uint32_t e1) {
      seen.insert(seen.end(), {double(e0), double(e1)});
      for (std::uint32_t e = e0; e < e1; ++e) {
        seen.push_back(c.id[e]);
        for (int i = 0; i < dim; ++i) seen.push_back(c.x[i][e]);
      }
    };
    run(c.begin, c.end);
    for (int q = 0; q < c.forward; ++q) run(c.forward_begin[q], c.forward_end[q]);
  }
};

// The pairs a cell() visitor finds from its candidates, computed as the
// pair() path computes them (d = x_l − x_k, plus the run's shift for a
// forward run), recorded as RecordPairs records them.
template <int dim>
struct RecordCellPairs : CellsOnly<dim> {
  using CellsOnly<dim>::seen;
  void cell(const CellCandidates<dim>& c) {
    const auto point = [&](std::uint32_t e) {
      Vec<dim> p;
      for (int i = 0; i < dim; ++i) p[i] = c.x[i][e];
      return p;
    };
    for (std::uint32_t a = c.begin; a < c.end; ++a) {
      seen.push_back(-1.0 - c.id[a]);
      const auto offer = [&](std::uint32_t e, const Vec<dim>& d) {
        const double d2 = d.squaredNorm();
        if (!(d2 < c.r2)) return;
        seen.insert(seen.end(), {double(c.id[a]), double(c.id[e]), d2});
        for (int i = 0; i < dim; ++i) seen.push_back(d[i]);
      };
      for (std::uint32_t e = a + 1; e < c.end; ++e) offer(e, point(e) - point(a));
      for (int q = 0; q < c.forward; ++q)
        for (std::uint32_t e = c.forward_begin[q]; e < c.forward_end[q]; ++e)
          offer(e, (point(e) - point(a)) + c.shift[q]);
    }
  }
};

template <int dim, class Visitor>
std::vector<double> visit(const CellList<dim>& cells, const std::vector<Vec<dim>>& x) {
  Visitor v;
  for (long j = 0; j < cells.slabs(); ++j) cells.for_each_pair_in_slab(j, x, v);
  return v.seen;
}

// Points re-sorted by cell_order and binned from that sort (a moving step's
// rebuild) are binned as bin() bins them: the same pairs, candidates and
// coordinates, in the same order.
template <int dim>
void expect_bin_in_cell_order_is_bin(double radius, double spacing = 0.05) {
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  auto p = make_jittered_lattice(box, spacing, 0.9, 5);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-0.03, 0.03);
  const CellList<dim> sorted(box, radius), fresh(box, radius);
  for (int step = 0; step < 3; ++step) {
    for (auto& xk : p.x) {  // a motion that takes points out of their cells
      for (int i = 0; i < dim; ++i) xk[i] += U(rng);
      xk = box.wrap(xk);
    }
    p.permute(sorted.cell_order(p.x));
    sorted.bin_in_cell_order(p.x);
    fresh.bin(p.x);
    // (One cell an axis: no cell() form, only pairs.)
    const auto pairs = visit<dim, RecordPairs<dim>>(sorted, p.x);
    EXPECT_GT(pairs.size(), 3 * p.size());
    const auto fresh_pairs = visit<dim, RecordPairs<dim>>(fresh, p.x);
    EXPECT_TRUE(pairs == fresh_pairs) << dim << "D, step " << step;
    const auto cells_sorted = visit<dim, RecordCells<dim>>(sorted, p.x);
    const auto cells_fresh = visit<dim, RecordCells<dim>>(fresh, p.x);
    EXPECT_TRUE(cells_sorted == cells_fresh) << dim << "D, step " << step;
  }
  std::vector<Vec<dim>> fewer(p.x.begin(), p.x.end() - 1);
  EXPECT_THROW(sorted.bin_in_cell_order(fewer), std::logic_error);
}

// The cell() form, whose forward cells contiguous in memory come as one run,
// finds the pairs of the pair() form cell by cell, in its order, bitwise:
// periodic boxes (shifted runs at the seams) and bounded ones (cells skipped
// at the edges), sparse points (empty cells between runs).
template <int dim>
void expect_cell_runs_find_the_pairs(bool periodic, double h, double jitter, std::uint64_t seed) {
  PeriodicBox<dim> box;
  for (int i = 0; i < dim; ++i) box.lo[i] = -0.2 * i, box.hi[i] = 0.8 + 0.05 * i, box.periodic[i] = periodic;
  auto p = make_jittered_lattice(box, h, jitter, seed);
  std::mt19937_64 rng(seed);
  std::vector<Vec<dim>> x;  // a third of the points dropped: some cells empty
  for (const auto& xk : p.x)
    if (rng() % 3 != 0) x.push_back(xk);
  const CellList<dim> cells(box, 0.13);
  cells.bin(x);
  const auto pairs = visit<dim, RecordPairs<dim>>(cells, x);
  EXPECT_GT(pairs.size(), 3 * x.size());
  const auto from_runs = visit<dim, RecordCellPairs<dim>>(cells, x);
  EXPECT_TRUE(from_runs == pairs) << dim << "D, periodic " << periodic;
}

TEST(Neighbours, CellRunsFindThePairsOfEachCell) {
  for (bool periodic : {true, false}) {
    expect_cell_runs_find_the_pairs<1>(periodic, 0.01, 0.9, 1);
    expect_cell_runs_find_the_pairs<2>(periodic, 0.03, 0.9, 2);
    expect_cell_runs_find_the_pairs<3>(periodic, 0.06, 0.9, 3);
  }
}

TEST(Neighbours, BinInCellOrderIsBin) {
  expect_bin_in_cell_order_is_bin<1>(0.13);
  expect_bin_in_cell_order_is_bin<2>(0.13);
  // (3D: 15³ points, ~31 neighbours each, 7 cells an axis; 20³ took 40 s
  // under the sanitizers.)
  expect_bin_in_cell_order_is_bin<3>(0.13, 1.0 / 15);
  expect_bin_in_cell_order_is_bin<2>(0.45);  // one or two cells an axis: the pair() path
}

TEST(Neighbours, PeriodicBoxMustExceedTwiceTheRadius) {
  PeriodicBox<2> box;
  box.periodic = {true, false};
  EXPECT_THROW(CellList<2>(box, 0.5), std::invalid_argument);
  EXPECT_NO_THROW(CellList<2>(box, 0.49));
}

}  // namespace
}  // namespace sphconv
