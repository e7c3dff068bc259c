// The cost of ∫|c − u| over a clipped cell where the level line u = c crosses
// the clip boundary inside the cell, counted in field evaluations
// (deterministic).  The crossing is a kink of the outer integrand (through
// the inner integral's end on the boundary); unless it is a split, the outer
// pieces fall back to tanh–sinh at ~100× the cost — the value still
// converges, so only the count tells.  Bound: the same cell unclipped, a
// small factor for the boundary's extra splits and its root search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "reference/clipped.hpp"
#include "reference/initial_fields.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

using test_support::Counting;

DomainShape quad() { return polygon_shape({0.0, 0.0, 1.0, 0.0, 0.9, 0.8, 0.1, 0.9}); }

DomainShape disc() { return disc_shape(0.5, 0.5, 0.5); }

// The level line n·x = ξ* of u = n·x (c = ξ*) and of u = sin(2π n·x)
// (c = sin(2π ξ*); u is monotone in ξ on the cells' range, 0.84..1.06, so
// there is one), n = (0.8, 0.6), crosses the polygon's right edge or the
// circle inside the cell (the cells of clipped_test.cpp's LevelLine tests).
// Whether the unsplit kink defeats bisection depends on where it falls
// relative to the dyadic points of the outer interval and on the field
// (without the split: affine 10^4 on the polygon but 10^6 on the circle, the
// sine the other way round), so each test takes both fields at three levels.
void expect_cheap(const DomainShape& d, const Box<2>& cell, double xi) {
  const AffineField<2> affine({0.8, 0.6}, {0.0, 0.0}, 0.0);
  const PlaneWave<2> sine(std::make_shared<SineProfile>(1.0, 0.0), {0.8, 0.6}, 0.0);
  const Field<2>* fields[] = {&affine, &sine};
  const double levels[] = {xi, std::sin(2 * std::numbers::pi * xi)};
  for (int f = 0; f < 2; ++f) {
    Counting<2> u(*fields[f]);
    (void)cell_deviation_adaptive(u, cell, 0.0, levels[f], 1.0);
    const long box = u.count;
    u.count = 0;
    (void)cell_deviation_clipped<2>(u, cell, d, 0.0, levels[f], 1.0);
    std::printf("%s %s xi*=%g: box %ld, clipped %ld evaluations\n", d.shape.c_str(),
                f ? "sine" : "affine", xi, box, u.count);
    EXPECT_LE(u.count, 4 * box) << d.shape << (f ? " sine" : " affine") << " xi*=" << xi;
  }
}
TEST(ClippedCost, LevelLineCrossingAPolygonEdge) {
  for (double xi : {0.955, 0.975, 0.99}) expect_cheap(quad(), {{0.9, 0.3}, {1.0, 0.4}}, xi);
}

TEST(ClippedCost, LevelLineCrossingTheCircle) {
  for (double xi : {0.85, 0.9, 0.94}) expect_cheap(disc(), {{0.9, 0.2}, {1.0, 0.3}}, xi);
}

}  // namespace
}  // namespace sphconv::reference
