// The fixed Chebyshev rule on polar cells (Measure::radial: a box in (r, θ)
// with the weight r taken exactly) against closed forms and against the
// adaptive polar path it stands in for.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <memory>

#include "reference/catalogue.hpp"
#include "reference/initial_fields.hpp"
#include "reference/polar.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

// |x|², smooth: ∫ r² · r dr dθ and its deviations have closed forms in r.
struct RadiusSquared final : Field<2> {
  double operator()(const Point<2>& x, double) const override { return x[0] * x[0] + x[1] * x[1]; }
};

TEST(PolarChebyshev, RadialMomentsMatchClosedForms) {
  const RadiusSquared u;
  for (const PolarCell& cell : {PolarCell{{0, 0}, 0.3, 0.34, 0.4, 0.5}, PolarCell{{0, 0}, 0.0, 0.05, 0.0, 2 * pi}}) {
    const double r0 = cell.r0, r1 = cell.r1, dth = cell.theta1 - cell.theta0;
    test_support::Counting<2> counted(u);
    // ∫ r³ dr dθ.
    EXPECT_NEAR(cell_integral_polar(counted, cell, 0.0), dth * (std::pow(r1, 4) - std::pow(r0, 4)) / 4, 1e-17);
    // The fixed rule samples a 9² grid (r² is a polynomial): no adaptive path.
    EXPECT_LE(counted.count, 81) << r0;
    // c = r_c²: ∫ |c − r²| r dr = ∫ |c − ρ| dρ/2 over ρ = r², in closed form.
    const double rc = 0.5 * (r0 + r1), c = rc * rc, a = r0 * r0, b = r1 * r1;
    const double abs_dev = dth * 0.25 * ((c - a) * (c - a) + (b - c) * (b - c));
    const double sq_dev = dth * ((b - c) * (b - c) * (b - c) - (a - c) * (a - c) * (a - c)) / 6;
    const auto v = cell_deviations_polar(u, cell, 0.0, c, {1.0, 2.0});
    EXPECT_NEAR(v[0], abs_dev, 1e-18) << r0;
    EXPECT_NEAR(v[1], sq_dev, 1e-20) << r0;
  }
}

TEST(PolarChebyshev, GaussianCellsMatchTheAdaptivePath) {
  // The Gaussian of the disc studies, on ring cells of h = 0.04 on its flank,
  // at its centre, and around the disc's centre; c at the cell average (the
  // level curve crosses the cell), off it, and outside the range.
  const auto u = std::make_unique<GaussianField<2>>(Point<2>{0.0, 0.5}, 0.2, 1.0, 0.0);
  for (const PolarCell& cell : {PolarCell{{0, 0}, 0.6, 0.64, 1.0, 1.07}, PolarCell{{0, 0}, 0.48, 0.52, 1.55, 1.63},
                                PolarCell{{0, 0}, 0.0, 0.02, 0.0, 2 * pi}, PolarCell{{0, 0}, 0.02, 0.06, 0.0, pi / 3}}) {
    const double area = polar_area(cell);
    const double I = cell_integral_polar(*u, cell, 0.0), avg = I / area;
    EXPECT_NEAR(I, cell_integral_polar_adaptive(*u, cell, 0.0), 1e-15 * area) << cell.r0;
    for (double c : {avg, avg + 0.01, 2.0}) {
      const auto v = cell_deviations_polar(*u, cell, 0.0, c, {1.0, 2.0});
      for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(v[i], cell_deviation_polar_adaptive(*u, cell, 0.0, c, 1.0 + i), 1e-14 * area)
            << cell.r0 << " c " << c << " p " << 1 + i;
    }
  }
}

TEST(PolarChebyshev, CellsWithABreakKeepTheAdaptivePath) {
  // A step across the cell's rays: listed, so the fixed rule is not tried
  // (its coefficients would decay like a jump's); the adaptive path splits.
  auto u = make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.3}}});
  const PolarCell cell{{0, 0}, 0.25, 0.5, 0.0, pi / 4};
  test_support::Counting<2> counted(*u);
  EXPECT_EQ(cell_integral_polar(counted, cell, 0.0), cell_integral_polar_adaptive(*u, cell, 0.0));
  EXPECT_GT(counted.count, 289);
}

}  // namespace
}  // namespace sphconv::reference
