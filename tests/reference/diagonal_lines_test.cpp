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

// Four-quadrant cells against the closed forms of exact kind diagonal: a cell
// crossed by the two shocks 1 | 0.5 | 0 below the diagonal, which merge on
// the line c = 0.125 (for c just past it the two are closer than the
// engine's sampling of a window, (b − a)/32, which listed them as one: the
// jump left inside a piece made this cell throw "did not converge", and
// [0.62, 0.7] × [0.52, 0.6] run for more than 15 minutes), and the cell at
// the centre.  Measured: averages within 1.4e-14 (states of size ≤ 1).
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

// Two shocks about to merge are two breaks of a line: on the line
// x − y = 0.1252 (γ = 0.1252 > 2t at t = 0.25) the shocks 1 | 0.5 and 0.5 | 0
// are 2e-4 apart in s (at z = −γ/2 + 3t/4 and γ/2 + t/4), in a window of
// width 1 (the engine's own search lists one shock per 1/32 of it).  Along
// the diagonal direction line_breaks gives the line's breaks, as the cells
// split at them; the closed forms (exact kind diagonal) give the two.
TEST(DiagonalLines, NearMergingShocksAreTwoBreaks) {
  const double t = 0.25, c = 0.1252;
  const Spec q{"quadrants", {{"ne", 0.0}, {"nw", -0.5}, {"sw", 1.0}, {"se", 0.5},
                             {"center", std::vector<double>{0.5, 0.5}}}};
  const auto p = box_problem(q, false);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const auto w = make_exact<2>({"diagonal", {}}, p);
  // The line through (0.5 + c/2, 0.5 − c/2) (s = 0.5), direction (1, 1)/√2:
  // r = √2 (s − 0.5).
  const double d = 1.0 / std::sqrt(2.0);
  const Point<2> p0{0.5 + 0.5 * c, 0.5 - 0.5 * c};
  const auto mine = u->line_breaks(p0, {d, d}, -0.5, 0.5, t);
  const auto closed = w->line_breaks(p0, {d, d}, -0.5, 0.5, t);
  ASSERT_EQ(closed.size(), 2u);
  ASSERT_EQ(mine.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(mine[i], closed[i], 1e-13) << i;
  EXPECT_NEAR((closed[1] - closed[0]) / std::sqrt(2.0), 2e-4, 1e-12);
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

// The cell [0.6, 0.64] × [0.2, 0.24] at t = 0.25 (Burgers sine-product
// data): a shock clips the diamond's corner c = 0.36, inside it only for c
// in (0.3603, 0.3632), between the first two of the 17 lines outer_splits
// samples, which see no shock: its splits are the corners c = 0.4 (two roundings).
// This cell stopped the h = 0.04 scene (lines that skipped the shock search
// carried the shock unlisted; then, searched, the outer integral in c
// missed its two kinks).  Against the iterated x–y engine on 2 × 2
// sub-cells for ∫u, and for ∫|k − u|^p (p = 1, 2, k = 0.3, a level the
// shock's jump spans) against the sum over the sub-cells, whose diamonds put
// the shock in other places relative to their samples and corners.
// Measured: 1.5e-18 and ≤ 9e-19 (|cell| max|u| = 2.4e-3).
TEST(DiagonalLines, ShockBetweenSampledLinesIsIntegrated) {
  const double t = 0.25, k = 0.3;
  const auto p = box_problem(kSineProduct, true);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const Box<2> cell{{0.6, 0.2}, {0.64, 0.24}};
  const auto& d = dynamic_cast<const DiagonalLines&>(*u);
  for (double c : d.outer_splits(cell, t, nullptr))
    ASSERT_GT(c, 0.39) << "the shock is meant to lie between sampled lines";
  // The shock is there: the line c = 0.3618 carries it inside the diamond
  // (s in (0.4191, 0.4209)).
  ASSERT_EQ(u->line_breaks({0.1809, -0.1809}, {1 / std::sqrt(2.0), 1 / std::sqrt(2.0)},
                           std::sqrt(2.0) * 0.4191, std::sqrt(2.0) * 0.4209, t).size(), 1u);
  double sub = 0.0;
  std::vector<double> sub_dev(2, 0.0);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double x0 = 0.6 + 0.02 * i, y0 = 0.2 + 0.02 * j;
      const Box<2> b{{x0, y0}, {x0 + 0.02, y0 + 0.02}};
      sub += cell_integral_adaptive<2>(*u, b, t);
      const auto dv = cell_deviations<2>(*u, b, t, k, {1.0, 2.0});
      sub_dev[0] += dv[0], sub_dev[1] += dv[1];
    }
  const double tol = 1e-12 * 0.04 * 0.04 * 1.5;
  EXPECT_NEAR(cell_integral<2>(*u, cell, t), sub, tol);
  const auto dev = cell_deviations<2>(*u, cell, t, k, {1.0, 2.0});
  EXPECT_NEAR(dev[0], sub_dev[0], tol);
  EXPECT_NEAR(dev[1], sub_dev[1], tol * 1.8);  // |k − u|² ≤ 1.8 max|k − u|
}

// A level curve u = k leaving through the cell's top edge next to its corner:
// for a range of lines its root sits within rounding of the line's end, on
// one side or the other as c moves by ulps; the split count flickered and
// the outer integral split at every flip (the cell, of the h = 0.028
// fixed-neighbours point, threw "more than 20000 lines").  ∫|k − u|^p against
// the sum over 2 × 2 sub-cells.  Measured: ≤ 1.5e-19 (|cell| max|k − u| ≈
// 1.2e-3).
TEST(DiagonalLines, LevelCurveThroughALineEndIsIntegrated) {
  const double t = 0.25, k = 0.06461578969523317;
  const auto p = box_problem(kSineProduct, true);
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
  const double x0 = 0.25, x1 = 0.27777777777777779, y0 = 0.91666666666666663, y1 = 0.94444444444444442;
  const auto dev = cell_deviations<2>(*u, Box<2>{{x0, y0}, {x1, y1}}, t, k, {1.0, 2.0});
  std::vector<double> sub(2, 0.0);
  const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  for (const Box<2>& b : {Box<2>{{x0, y0}, {xm, ym}}, Box<2>{{xm, y0}, {x1, ym}}, Box<2>{{x0, ym}, {xm, y1}},
                          Box<2>{{xm, ym}, {x1, y1}}}) {
    const auto dv = cell_deviations<2>(*u, b, t, k, {1.0, 2.0});
    sub[0] += dv[0], sub[1] += dv[1];
  }
  const double tol = 1e-12 * (x1 - x0) * (y1 - y0) * 1.6;
  EXPECT_NEAR(dev[0], sub[0], tol);
  EXPECT_NEAR(dev[1], sub[1], tol * 1.6);
}

// Lines of their own just after the shocks form (Burgers sine-product data,
// t = 0.1593, 0.09 % of t* = 1/(2π) later; the data taken as not Galilean):
// the young shocks' absorbed feet fall between the lines' 16 samples, and
// one cell's inner integrals asked for more than five minutes' worth of
// values of u.  The value budget reports the cell instead, naming it.
TEST(DiagonalLines, AShockJustBornThatTheLinesMissIsReported) {
  const DiagonalLines own(std::shared_ptr<const Field<2>>(make_initial<2>(kSineProduct)), make_flux({"burgers", {}}),
                          -0.5, 1.5, {0.0, 0.0}, 1.0, true);
  const Box<2> cell{{0.825527, 0.039622}, {0.865527, 0.079622}};
  try {
    own.own_cell_integral(cell, 0.1593);
    FAIL() << "expected the cell to be reported";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("more than 2000000 values of u"), std::string::npos) << m;
    EXPECT_NE(m.find("0.82552700000000001"), std::string::npos) << m;
  }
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
