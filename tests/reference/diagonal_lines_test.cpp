// The exact kind "diagonal-lax-oleinik" (reference/diagonal_lines.hpp):
// F = (f(u), f(u)) for any data, Lax–Oleinik on each line x − y = c, cells
// integrated in (s, c).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "reference/catalogue.hpp"
#include "reference/diagonal_lines.hpp"
#include "reference/flux.hpp"
#include "reference/quadrature.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

Problem box_problem(const Spec& initial, bool periodic, const std::string& flux = "burgers") {
  Problem p;
  p.flux = {flux, {}};
  p.velocity = {1.0, 1.0};
  p.initial = initial;
  p.domain = {"box", {{"lo", std::vector<double>{0.0, 0.0}}, {"hi", std::vector<double>{1.0, 1.0}}}};
  p.periodic = periodic;
  p.boundary = {periodic ? "problem" : "exact-trace", {}};
  p.t_end = 0.5;
  return p;
}

const Spec kSineProduct{"sine-product", {{"amplitude", 1.0}, {"offset", 0.5}}};

// Plane-wave data along x and along y: each line carries the 1D data, and
// the solution must be the plane wave of exact kind lax-oleinik (flux
// (n·V) f = f), in values and cell averages, after the shocks formed
// (t = 0.3 > 1/(2π A)).  Cells: one smooth, one crossed by the shock.
TEST(DiagonalLines, EqualsThePlaneWaveOnPlaneData) {
  const double t = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const std::vector<Spec> data = {
      {"sine", {{"amplitude", 1.0}, {"offset", 0.25}}},
      {"sine", {{"amplitude", 0.8}, {"offset", 0.5}, {"wavenumber", std::vector<double>{0.0, 1.0}}}},
  };
  for (const auto& d : data) {
    const auto p = box_problem(d, true);
    const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
    const auto w = make_exact<2>({"lax-oleinik", {}}, p);
    for (int i = 0; i < 100; ++i) {
      const Point<2> x{U(rng), U(rng)};
      EXPECT_NEAR((*u)(x, t), (*w)(x, t), 1e-12) << d.kind << " at " << x[0] << ", " << x[1];
    }
    for (const Box<2>& cell : {Box<2>{{0.3, 0.45}, {0.4, 0.55}}, Box<2>{{0.55, 0.45}, {0.65, 0.55}},
                               Box<2>{{0.45, 0.55}, {0.55, 0.65}}})
      EXPECT_NEAR(cell_average<2>(*u, cell, t), cell_average<2>(*w, cell, t), 1e-12)
          << d.kind << " cell at " << cell.lo[0] << ", " << cell.lo[1];
  }
}

// Four-quadrant Burgers data (two shocks merging below the diagonal, a shock
// running into a fan above it): the closed forms of exact kind diagonal
// (diagonal.hpp) are an independent evaluation at points.  (Cell averages:
// see the disabled test below.)
TEST(DiagonalLines, AgreesWithTheClosedFormsOnQuadrants) {
  const double t = 0.25;
  const Spec q{"quadrants", {{"ne", 0.0}, {"nw", -0.5}, {"sw", 1.0}, {"se", 0.5},
                             {"center", std::vector<double>{0.5, 0.5}}}};
  const auto p = box_problem(q, false);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const auto w = make_exact<2>({"diagonal", {}}, p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Point<2> x{U(rng), U(rng)};
    EXPECT_NEAR((*u)(x, t), (*w)(x, t), 1e-12) << x[0] << ", " << x[1];
  }
}

// Known failures on four-quadrant cells, kept as a record (run with
// --gtest_also_run_disabled_tests): the cell [0.6, 0.7] × [0.5, 0.6] throws
// "did not converge" (outer error estimate 9e-9 against a bound of 1e-11)
// or, since the budget of line values per cell, "more than 5000000 line
// values" after 2 s; the cell [0.62, 0.7] × [0.52, 0.6] ran for more than 15
// minutes before the budget.  Its outer splits (5, in 50 ms) put the merge
// of the two shocks 1 | 0.5 | 0 at c = 0.1256 instead of c = 0.125: for c
// just past the merge the two shocks are closer than the engine's sampling
// of the window ((b − a)/32) and are listed as one, so a jump sits unlisted
// inside an inner piece.  Searching each break's neighbourhood again at
// 1/32 of the scale (three levels) moved the split to 0.12509 and did not
// make the cell finish in 5 minutes.  Not solved.
TEST(DiagonalLines, QuadrantCellAveragesAgreeWithTheClosedForms) {
  const Spec q{"quadrants", {{"ne", 0.0}, {"nw", -0.5}, {"sw", 1.0}, {"se", 0.5},
                             {"center", std::vector<double>{0.5, 0.5}}}};
  const auto p = box_problem(q, false);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const auto w = make_exact<2>({"diagonal", {}}, p);
  for (const Box<2>& cell : {Box<2>{{0.6, 0.5}, {0.7, 0.6}}, Box<2>{{0.62, 0.52}, {0.7, 0.6}},
                             Box<2>{{0.45, 0.45}, {0.55, 0.55}}})
    EXPECT_NEAR(cell_average<2>(*u, cell, 0.25), cell_average<2>(*w, cell, 0.25), 1e-12)
        << "cell at " << cell.lo[0] << ", " << cell.lo[1];
}

// Smooth 2D data before shocks form (t = 0.1 < 1/(2π)): u solves
// u = u0(x − t u, y − t u) (Burgers, f' = u), found here by a root finder on
// [umin, umax] where the map is a contraction-free monotone equation.
TEST(DiagonalLines, BeforeShocksEqualsCharacteristics) {
  const double t = 0.1;
  const auto p = box_problem(kSineProduct, true);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const auto u0 = make_initial<2>(kSineProduct);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Point<2> x{U(rng), U(rng)};
    // v − u0(x − t v, y − t v) increases in v while t |∇u0·(1, 1)| < 1.
    const auto h = [&](double v) { return v - (*u0)({x[0] - t * v, x[1] - t * v}, 0.0); };
    const double v = bracketed_root(h, -0.6, 1.6);
    EXPECT_NEAR((*u)(x, t), v, 1e-12) << x[0] << ", " << x[1];
  }
}

// Past shock formation (t = 0.25) on a cell crossed by the curved shocks:
// the (s, c) integral against the iterated x–y engine of quadrature.hpp on
// 2 × 2 sub-cells (split at the breaks the field reports along x and y, an
// independent route to the same cell).
TEST(DiagonalLines, ShockCellAgreesWithSubdividedXYQuadrature) {
  const double t = 0.25;
  const auto p = box_problem(kSineProduct, true);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const Box<2> cell{{0.3, 0.6}, {0.34, 0.64}};
  const auto& d = dynamic_cast<const DiagonalLines&>(*u);
  ASSERT_GT(d.outer_splits(cell, t, nullptr).size(), 1u) << "the cell is meant to hold a shock";
  double sub = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double x0 = 0.3 + 0.02 * i, y0 = 0.6 + 0.02 * j;
      sub += cell_integral_adaptive<2>(*u, Box<2>{{x0, y0}, {x0 + 0.02, y0 + 0.02}}, t);
    }
  EXPECT_NEAR(cell_integral<2>(*u, cell, t), sub, 1e-12 * 0.04 * 0.04 * 1.5);
}

// What the kind refuses: a flux not convex on the range, a non-square
// periodic box, a box without the exact trace, a velocity other than (1, 1).
TEST(DiagonalLines, RefusesWhatItDoesNotSolve) {
  auto p = box_problem(kSineProduct, true, "cubic");  // u0 ∈ [−0.5, 1.5]: f'' = 6u changes sign
  EXPECT_THROW(make_exact<2>({"diagonal-lax-oleinik", {}}, p), ParameterError);
  p = box_problem(kSineProduct, true);
  p.domain.params["hi"] = std::vector<double>{1.0, 2.0};
  EXPECT_THROW(make_exact<2>({"diagonal-lax-oleinik", {}}, p), ParameterError);
  p = box_problem(kSineProduct, false);
  p.boundary = {"problem", {}};
  EXPECT_THROW(make_exact<2>({"diagonal-lax-oleinik", {}}, p), ParameterError);
  p = box_problem(kSineProduct, true);
  p.velocity = {1.0, 0.5};
  EXPECT_THROW(make_exact<2>({"diagonal-lax-oleinik", {}}, p), ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
