// Cells clipped by discs and polygons against closed-form areas and moments.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/clipped.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

DomainShape unit_disc() {
  DomainShape d;
  d.shape = "disc";
  d.center = {0.0, 0.0};
  d.radius = 1.0;
  return d;
}

TEST(Clipped, DiscAreaOverAGridIsPi) {
  double sum = 0.0;
  const int n = 10;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      sum += clipped_volume<2>({{x, y}, {x + 0.2, y + 0.2}}, unit_disc());
    }
  EXPECT_NEAR(sum, pi, 1e-12);
}

TEST(Clipped, DiscCellClosedForm) {
  // [0.5, 1] × [0, 0.5] ∩ unit disc: 0.5 (√0.75 − 0.5) + ∫_{√.75}^1 √(1 − x²).
  auto F = [](double x) { return 0.5 * (x * std::sqrt(1 - x * x) + std::asin(x)); };
  const double r = std::sqrt(0.75);
  const double area = 0.5 * (r - 0.5) + F(1.0) - F(r);
  EXPECT_NEAR(clipped_volume<2>({{0.5, 0.0}, {1.0, 0.5}}, unit_disc()), area, 1e-14);
}

TEST(Clipped, TriangleMomentsAndDeviation) {
  DomainShape tri;
  tri.shape = "polygon";
  tri.vertices = {0, 0, 1, 0, 0, 1};
  const Box<2> b{{0, 0}, {1, 1}};
  EXPECT_NEAR(clipped_volume<2>(b, tri), 0.5, 1e-15);
  auto u = make_initial<2>({"affine", {}});  // u = x
  EXPECT_NEAR(cell_integral_clipped<2>(*u, b, tri, 0.0), 1.0 / 6, 1e-15);
  EXPECT_NEAR(cell_average_clipped<2>(*u, b, tri, 0.0), 1.0 / 3, 1e-15);
  // ∫_T |x − 1/2| = ∫_0^1 |x − 1/2| (1 − x) dx = 1/8.
  EXPECT_NEAR(cell_deviation_clipped<2>(*u, b, tri, 0.0, 0.5, 1.0), 0.125, 1e-14);
}

}  // namespace
}  // namespace sphconv::reference
