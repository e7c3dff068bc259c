// Clipped cells inside the domain are box cells (box_inside): the clip
// boundary is no break of theirs, so they take the fixed rule, and a cell
// the boundary reaches into is never taken for one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reference/clipped.hpp"
#include "reference/piece_integral.hpp"
#include "reference/quadrature.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

struct Wave final : Field<2> {
  double operator()(const Point<2>& x, double) const override { return std::sin(3.0 * x[0] + 2.0 * x[1]); }
};

TEST(ClippedInside, DiscAndConvexPolygon) {
  const auto disc = disc_shape(0.0, 0.0, 1.0);
  EXPECT_TRUE(box_inside(Box<2>{{0.5, 0.5}, {0.7, 0.7}}, disc));   // corner at r = 0.99
  EXPECT_FALSE(box_inside(Box<2>{{0.6, 0.6}, {0.75, 0.75}}, disc));  // corner at r = 1.06
  const auto tri = polygon_shape({0.0, 0.0, 1.0, 0.0, 0.0, 1.0});
  EXPECT_TRUE(box_inside(Box<2>{{0.2, 0.2}, {0.4, 0.4}}, tri));
  EXPECT_FALSE(box_inside(Box<2>{{0.4, 0.4}, {0.6, 0.6}}, tri));
  EXPECT_FALSE(box_inside(Box<2>{{0.0, 0.2}, {0.1, 0.3}}, tri));  // a side on the boundary
}

TEST(ClippedInside, ANonConvexPolygonReachingIntoTheBox) {
  // A square [0, 1]² with a notch from the top down to y = 0.4 at x = 0.5:
  // the box's corners are all inside, the notch's tip is inside the box.
  const auto notched = polygon_shape({0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.55, 1.0, 0.5, 0.4, 0.45, 1.0, 0.0, 1.0});
  EXPECT_FALSE(box_inside(Box<2>{{0.3, 0.2}, {0.7, 0.5}}, notched));
  EXPECT_TRUE(box_inside(Box<2>{{0.3, 0.1}, {0.7, 0.3}}, notched));
}

TEST(ClippedInside, InsideCellsAreBoxCells) {
  const Wave u;
  const auto disc = disc_shape(0.0, 0.0, 1.0);
  const Box<2> b{{0.5, 0.5}, {0.54, 0.54}};
  ASSERT_TRUE(box_inside(b, disc));
  test_support::Counting<2> counted(u);
  EXPECT_EQ(cell_integral_clipped(counted, b, disc, 0.0), cell_integral(u, b, 0.0));
  EXPECT_LE(counted.count, 289);  // the fixed rule, at most 17² points
  EXPECT_EQ(clipped_volume(b, disc), (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]));
  const double c = cell_average(u, b, 0.0);
  const auto v = cell_deviations_clipped(u, b, disc, 0.0, c, {1.0, 2.0});
  EXPECT_EQ(v[0], cell_deviation(u, b, 0.0, c, 1.0));
  EXPECT_EQ(v[1], cell_deviation(u, b, 0.0, c, 2.0));
  // And the same as the clipped path's answer (the old route of these cells).
  EXPECT_NEAR(v[0], cell_deviation_adaptive(u, b, 0.0, c, 1.0), 1e-13 * 0.04 * 0.04);
}

TEST(PieceIntegral, PiecesOfAFewUlpsAreSlivers) {
  // A piece of 3 ulps at x ≈ 0.67 holding a jump (two computations of one
  // crossing): the midpoint rule, one evaluation, not Gauss–Kronrod and
  // tanh–sinh chasing the jump.
  long calls = 0;
  const double a = 0.6719760962654886, b = a + 3 * std::numeric_limits<double>::epsilon() * 0.5;
  const double m = 0.5 * (a + b);
  auto f = [&](double x) { return ++calls, x < m ? 0.004 : 0.5; };
  double err = 1.0;
  const double v = piece_integral(f, a, b, 0.02, {1e-13, 8, 1e-14}, &err, 0.0);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(err, 0.0);
  EXPECT_LE(std::abs(v), 0.5 * (b - a));
}

}  // namespace
}  // namespace sphconv::reference
