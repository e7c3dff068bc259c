// Cell integrals against closed forms: steps exact to round-off (the split at
// breaks makes every piece polynomial), smooth data to the 1e-12 target.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

TEST(CellQuadrature, StepAverageIsExactIn1D) {
  auto u = make_initial<1>({"riemann", {{"u_left", 2.0}, {"u_right", -1.0},
                                        {"position", 0.3}}});
  // ∫_0^1 = 2·0.3 − 0.7.  Round-off only: a few ulps of the terms.
  EXPECT_NEAR(cell_integral<1>(*u, {{0.0}, {1.0}}, 0.0), 0.6 - 0.7, 4e-16);
  EXPECT_NEAR(cell_average<1>(*u, {{0.25}, {0.35}}, 0.0),
              (2.0 * 0.05 - 0.05) / 0.1, 1e-14);
}

TEST(CellQuadrature, ObliqueStepAverageIsExactIn2D) {
  // Jump along n·x = 0.1 with n = (cos 30°, sin 30°): the cut of the unit box
  // is a polygon whose area we compute independently by the shoelace formula.
  const double c = std::cos(pi / 6), s = std::sin(pi / 6), p = 0.1;
  auto u = make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                        {"position", p},
                                        {"normal", std::vector<double>{c, s}}}});
  // Region n·x < p inside [−0.5, 0.5]², clipped by one Sutherland–Hodgman
  // step, then its area by the shoelace formula.
  std::vector<std::array<double, 2>> sq = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, poly;
  auto g = [&](const std::array<double, 2>& q) { return c * q[0] + s * q[1] - p; };
  for (std::size_t i = 0; i < sq.size(); ++i) {
    const auto& a = sq[i];
    const auto& b = sq[(i + 1) % sq.size()];
    if (g(a) < 0) poly.push_back(a);
    if ((g(a) < 0) != (g(b) < 0)) {
      const double l = g(a) / (g(a) - g(b));
      poly.push_back({a[0] + l * (b[0] - a[0]), a[1] + l * (b[1] - a[1])});
    }
  }
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  EXPECT_NEAR(cell_integral<2>(*u, {{-0.5, -0.5}, {0.5, 0.5}}, 0.0), area, 1e-14);
}

TEST(CellQuadrature, ObliqueStepVolumeIn3D) {
  // n·x < 0 through the centre of a cube: half its volume by symmetry.
  auto u = make_initial<3>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                        {"normal", std::vector<double>{1, 2, 3}}}});
  EXPECT_NEAR(cell_integral<3>(*u, {{-1, -1, -1}, {1, 1, 1}}, 0.0), 4.0, 1e-13);
}

TEST(CellQuadrature, SineAverageMatchesClosedForm) {
  auto u = make_initial<1>({"sine", {}});
  const double a = 0.1, b = 0.37;
  const double exact = (std::cos(2 * pi * a) - std::cos(2 * pi * b)) / (2 * pi);
  EXPECT_NEAR(cell_integral<1>(*u, {{a}, {b}}, 0.0), exact, 1e-15);
  auto u2 = make_initial<2>(
      {"sine", {{"wavenumber", std::vector<double>{1, 1}}}});
  // ∫∫ sin(2π(x + y)) over [0, .3] × [0, .2]: product-to-sum closed form.
  auto F = [](double x, double y) { return -std::sin(2 * pi * (x + y)) / (4 * pi * pi); };
  const double e2 = F(0.3, 0.2) - F(0.3, 0) - F(0, 0.2) + F(0, 0);
  EXPECT_NEAR(cell_integral<2>(*u2, {{0, 0}, {0.3, 0.2}}, 0.0), e2, 1e-14);
}

TEST(CellQuadrature, DeviationIsExactAtJumpsAndLevelCrossings) {
  auto u = make_initial<1>({"sine", {}});
  // ∫_0^1 |sin 2πx| = 2/π: split at the root x = 1/2 of u = 0.
  EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, 0.0, 1.0), 2 / pi, 1e-14);
  // ∫_0^1 sin² = 1/2.
  EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, 0.0, 2.0), 0.5, 1e-14);
  // Level c = 1/2 crosses at x = 1/12 and 5/12: ∫|1/2 − sin 2πx| closed form.
  const double c = 0.5, x1 = 1.0 / 12, x2 = 5.0 / 12;
  auto P = [&](double x) { return c * x + std::cos(2 * pi * x) / (2 * pi); };  // ∫(c − sin)
  const double e = (P(x1) - P(0)) - (P(x2) - P(x1)) + (P(1) - P(x2));
  EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, c, 1.0), e, 1e-14);
  // A step against a constant between its states: |c − u| piecewise constant.
  auto s = make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                        {"position", 0.25}}});
  EXPECT_NEAR(cell_deviation<2>(*s, {{0, 0}, {1, 2}}, 0.0, 0.3, 1.0),
              2 * (0.25 * 0.7 + 0.75 * 0.3), 1e-14);
}

TEST(CellQuadrature, SquareWaveAverageOverManyPeriods) {
  auto u = make_initial<1>({"square", {{"start", 0.1}, {"end", 0.4}}});
  // [0, 3.05]: three periods of high 0.3 and the part [3, 3.05] which is low.
  EXPECT_NEAR(cell_integral<1>(*u, {{0.0}, {3.05}}, 0.0), 0.9, 1e-14);
}

TEST(CellQuadrature, SlottedDiscArea) {
  // Area = πR² − slot area (slot of width w from the bottom of the disc to
  // depth d: ∫_{−w/2}^{w/2} (d − R + sqrt(R² − x²)) dx, closed form).
  const double R = 0.3, w = 0.1, d = 0.5;
  auto u = make_initial<2>({"slotted-disc", {}});
  const double h = w / 2;
  const double circ = h * std::sqrt(R * R - h * h) + R * R * std::asin(h / R);
  const double slot = w * (d - R) + circ;
  EXPECT_NEAR(cell_integral<2>(*u, {{-1, -0.5}, {1, 1.5}}, 0.0),
              pi * R * R - slot, 1e-11);
}

}  // namespace
}  // namespace sphconv::reference
