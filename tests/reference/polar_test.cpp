// Polar (ring) cells: exact areas, a step across rays and arcs against the
// closed-form area of a disc sector cut by a line, and the slotted disc's
// area summed over a ring partition of the unit disc, rotated to 30°.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/polar.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Polar, ConstantAndAffineMoments) {
  auto one = make_initial<2>({"constant", {{"value", 1.0}}});
  const PolarCell cell{{0.1, -0.2}, 0.3, 0.7, 0.4, 1.9};
  EXPECT_NEAR(cell_integral_polar(*one, cell, 0.0), polar_area(cell), 1e-15);
  // ∫ x over the sector about the origin: ∫ r² dr ∫ cos θ dθ.
  auto x = make_initial<2>({"affine", {}});
  const PolarCell o{{0, 0}, 0.3, 0.7, 0.4, 1.9};
  const double e = (0.343 - 0.027) / 3 * (std::sin(1.9) - std::sin(0.4));
  EXPECT_NEAR(cell_integral_polar(*x, o, 0.0), e, 1e-15);
}

TEST(Polar, StepAcrossAHalfDisc) {
  // u = 1 for x < 0.3 on the unit disc split into 4 rings × 8 sectors: the
  // total is the area of the disc left of x = 0.3, π − (acos(.3) − .3√(1 − .09)).
  auto u = make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.3}}});
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 8; ++j)
      sum += cell_integral_polar(*u, {{0, 0}, 0.25 * i, 0.25 * (i + 1), j * pi / 4, (j + 1) * pi / 4}, 0.0);
  const double segment = std::acos(0.3) - 0.3 * std::sqrt(1 - 0.09);
  EXPECT_NEAR(sum, pi - segment, 1e-13);
}

TEST(Polar, RotatedSlottedDiscOverRings) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {0.0, 0.0};
  p.advection = {"rotation", {{"omega", 2 * pi}}};
  p.initial = {"slotted-disc", {}};
  auto u = make_exact<2>({"rotation", {}}, p);
  const double R = 0.3, w = 0.1, d = 0.5, h = w / 2;
  const double area = pi * R * R - (w * (d - R) + h * std::sqrt(R * R - h * h) + R * R * std::asin(h / R));
  double sum = 0.0;
  const int rings = 8;
  for (int i = 0; i < rings; ++i) {
    const int sectors = 4 * (2 * i + 1);  // cells of equal area
    for (int j = 0; j < sectors; ++j)
      sum += cell_integral_polar(*u, {{0, 0}, double(i) / rings, double(i + 1) / rings,
                                      2 * pi * j / sectors, 2 * pi * (j + 1) / sectors},
                                 1.0 / 12);
  }
  EXPECT_NEAR(sum, area, 1e-11);
}

}  // namespace
}  // namespace sphconv::reference
