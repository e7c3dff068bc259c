// The cost of ring (polar) cells next to where a straight jump is tangent to
// their arcs, counted in field evaluations (deterministic).  There the
// computed arc breaks (an acos near ±1) differ from where the field
// evaluates the jump by more than round-off elsewhere, and a level search
// sampling a piece's end sees the value across the jump: ∫|c − u| with c
// between the states then split a few ulps from the jump, a piece that
// Gauss–Kronrod cannot integrate (tanh–sinh: ~10^7 evaluations per cell,
// the value still converges, so only the count tells; polar.cpp, kInset).
// Bound: a box of the same side crossed by the same jump, times 2 for the
// ring's extra splits (its rays' breaks, the tangency search along arcs):
// the measured ratios are 0.87–1.22, and 3.6–490 without the inset.
// Measured (box / ring, evaluations): cell of the first test, c = 0.5:
// 6807 / 5912 (32647 without the inset); second test, c = 0.5 and 0.1:
// 6595 / 7424 and 6085 / 7424 (23812 and 2992607 without it).  Not bounded
// here: the first cell with c = 0.9, 7025 / 174917 (9505717 without it),
// whose remaining cost is not yet understood.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "reference/initial_fields.hpp"
#include "reference/polar.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

using test_support::Counting;

// u = 1 for n·x < 0.4, 0 beyond, n = (0.8, 0.6): about c = (0.5, 0.5) the
// jump is tangent to the circle r* = |n·c − 0.4| at θ* = atan2(−0.6, −0.8)
// (the CLI's ring-jump problem, h = 0.02 rings: 25 rings of 6i sectors).
// Each cell has θ* just outside its angle range, so the jump enters through
// a ray at r ≈ r*, where the arc breaks are least accurate.
void expect_cheap(double xi0, const PolarCell& ring, double level) {
  const Point<2> n{0.8, 0.6};
  const PlaneWave<2> step(std::make_shared<StepProfile>(1.0, 0.0), n, xi0);
  Counting<2> u(step);
  const double rm = 0.5 * (ring.r0 + ring.r1), tm = 0.5 * (ring.theta0 + ring.theta1);
  const Point<2> m{ring.center[0] + rm * std::cos(tm), ring.center[1] + rm * std::sin(tm)};
  const double half = 0.5 * (ring.r1 - ring.r0);
  (void)cell_deviation(u, {{m[0] - half, m[1] - half}, {m[0] + half, m[1] + half}}, 0.0, level, 1.0);
  const long box = u.count;
  u.count = 0;
  (void)cell_deviation_polar(u, ring, 0.0, level, 1.0);
  std::printf("ring r (%g, %g) θ (%g, %g), c = %g: box %ld, ring %ld evaluations\n", ring.r0,
              ring.r1, ring.theta0, ring.theta1, level, box, u.count);
  EXPECT_LE(u.count, 2 * box) << "r0 " << ring.r0 << " θ0 " << ring.theta0 << " c " << level;
}

TEST(PolarCost, JumpTangentToTheInnerArcJustOutsideTheCell) {
  // r* = 0.3 = r0, θ* − θ1 ≈ 0.015 (ring 15, sector 53 of 90).
  const double pi = 3.14159265358979323846;
  for (double c : {0.5})
    expect_cheap(0.4, {{0.5, 0.5}, 0.3, 0.32, 2 * pi * 53 / 90, 2 * pi * 54 / 90}, c);
}

TEST(PolarCost, JumpTangentMidRingJustOutsideTheCell) {
  // The shock of the ring-jump problem at t = 0.2 (n·x = 0.51): r* = 0.19
  // inside (0.18, 0.2), θ* ≈ 3.785 below θ0 ≈ 3.956 (ring 9, sector 34 of
  // 54), where the jump enters through the ray θ0 at r ≈ 0.193.
  const double pi = 3.14159265358979323846;
  for (double c : {0.5, 0.1})
    expect_cheap(0.51, {{0.5, 0.5}, 0.18, 0.2, 2 * pi * 34 / 54, 2 * pi * 35 / 54}, c);
}

}  // namespace
}  // namespace sphconv::reference
