// The fixed Chebyshev rule of smooth 3D cells (reference/chebyshev_cell.hpp,
// reference/chebyshev_series_3d.hpp) against closed forms and against the
// adaptive path it stands in for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "reference/chebyshev_cell.hpp"
#include "reference/chebyshev_series_3d.hpp"
#include "reference/initial_fields.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

// exp(−|x − x0|²/w²): a Gaussian, whose level surfaces are spheres.
struct Gaussian3 final : Field<3> {
  Point<3> x0;
  double w;
  Gaussian3(Point<3> centre, double width) : x0(centre), w(width) {}
  double operator()(const Point<3>& x, double) const override {
    double r2 = 0.0;
    for (int i = 0; i < 3; ++i) r2 += (x[i] - x0[i]) * (x[i] - x0[i]);
    return std::exp(-r2 / (w * w));
  }
};

// A plane front z = 0.5 listed as a break.
struct ListedFront final : Field<3> {
  double operator()(const Point<3>& x, double) const override { return x[2] < 0.5 ? 1.0 : 0.0; }
  std::vector<double> breaks(const Point<3>&, int axis, double a, double b, double) const override {
    return axis == 2 && a < 0.5 && 0.5 < b ? std::vector<double>{0.5} : std::vector<double>{};
  }
};

double volume(const Box<3>& b) { return (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]); }

// ∫_B exp(−|x − x0|²/w²) in closed form (a product of erf differences).
double gaussian_box_integral(const Gaussian3& u, const Box<3>& b) {
  double v = 1.0;
  for (int i = 0; i < 3; ++i)
    v *= 0.5 * std::sqrt(std::numbers::pi) * u.w *
         (std::erf((b.hi[i] - u.x0[i]) / u.w) - std::erf((b.lo[i] - u.x0[i]) / u.w));
  return v;
}

TEST(ChebyshevCell3d, IntegralOfAGaussianMatchesTheClosedForm) {
  const Gaussian3 u({0.5, 0.0, -0.1}, 0.3);
  for (const Box<3>& b : {Box<3>{{0.4, -0.1, -0.2}, {0.6, 0.1, 0.0}}, Box<3>{{0.1, 0.2, 0.3}, {0.17, 0.27, 0.37}}}) {
    const ChebyshevCell<3> cell(u, b, 0.0);
    ASSERT_TRUE(cell.ok());
    EXPECT_NEAR(cell.integral(), gaussian_box_integral(u, b), 1e-15 * volume(b));
    EXPECT_NEAR(cell_integral(u, b, 0.0), gaussian_box_integral(u, b), 1e-15 * volume(b));
  }
}

// The level sphere |x − x0| = ρ of c = exp(−ρ²/w²) lies inside the cell: the
// case no monotone axis takes, which the octants must resolve.
// ∫_B |c − u| = ∫_B (c − u) + 2 ∫_{|x − x0| < ρ} (u − c), both closed forms.
TEST(ChebyshevCell3d, DeviationAroundAnInnerLevelSphereMatchesTheClosedForm) {
  const Gaussian3 u({0.5, 0.0, -0.1}, 0.3);
  // The centre off every dyadic point of the cell (the octants' planes), as
  // for a generic cell.
  const Box<3> b{{0.41, -0.093, -0.187}, {0.61, 0.107, 0.013}};
  const double pi = std::numbers::pi, w = u.w;
  for (double rho : {0.05, 0.08}) {
    const double c = std::exp(-rho * rho / (w * w));
    // ∫_0^ρ e^{−r²/w²} 4π r² dr.
    const double inside = 4 * pi * (w * w * w / 4 * std::sqrt(pi) * std::erf(rho / w) - w * w * rho / 2 * std::exp(-rho * rho / (w * w)));
    const double ball = 4.0 / 3.0 * pi * rho * rho * rho;
    const double exact = (c * volume(b) - gaussian_box_integral(u, b)) + 2 * (inside - c * ball);
    const ChebyshevCell<3> cell(u, b, 0.0);
    ASSERT_TRUE(cell.ok());
    const auto v = cell.deviation(c, 1.0);
    ASSERT_TRUE(v.has_value()) << "rho " << rho;
    EXPECT_NEAR(*v, exact, 1e-14 * volume(b)) << "rho " << rho;
    // ∫(c − u)² from ∫u² (a Gaussian of width w/√2) and ∫u.
    const Gaussian3 u2(u.x0, w / std::sqrt(2.0));
    const double square = c * c * volume(b) - 2 * c * gaussian_box_integral(u, b) + gaussian_box_integral(u2, b);
    EXPECT_NEAR(*cell.deviation(c, 2.0), square, 1e-15 * volume(b));
  }
}

// Cells on the flank (a level surface crossing, monotone), near the crest
// (the level surface curls inside: octants) and a level above the cell's
// range (one sign), against the nested adaptive Gauss–Kronrod.
TEST(ChebyshevCell3d, DeviationsMatchTheAdaptivePath) {
  const Gaussian3 u({0.5, 0.0, -0.1}, 0.3);
  for (const Box<3>& b : {Box<3>{{0.1, 0.2, 0.3}, {0.17, 0.27, 0.37}}, Box<3>{{0.45, 0.0, -0.12}, {0.52, 0.07, -0.05}}}) {
    const double avg = cell_integral(u, b, 0.0) / volume(b);
    const ChebyshevCell<3> cell(u, b, 0.0);
    ASSERT_TRUE(cell.ok());
    for (double c : {avg, avg + 0.002, 2.0})
      for (double p : {1.0, 2.0}) {
        const auto v = cell.deviation(c, p);
        ASSERT_TRUE(v.has_value()) << b.lo[0] << " c " << c << " p " << p;
        EXPECT_NEAR(*v, cell_deviation_adaptive(u, b, 0.0, c, p), 1e-13 * volume(b))
            << b.lo[0] << " c " << c << " p " << p;
      }
  }
}

// c = max u: the level set is the single critical point of u, which no
// octant resolves (never of one sign by its coefficients, never monotone):
// the rule declines and cell_deviations takes the adaptive path, which the
// closed form ∫(c − u) (u ≤ c everywhere) checks.
TEST(ChebyshevCell3d, LevelThroughTheCriticalPointFallsBackToTheAdaptivePath) {
  const Gaussian3 u({0.5, 0.0, -0.1}, 0.3);
  const Box<3> b{{0.47, -0.02, -0.13}, {0.52, 0.03, -0.08}};
  const ChebyshevCell<3> cell(u, b, 0.0);
  ASSERT_TRUE(cell.ok());
  EXPECT_FALSE(cell.deviation(1.0, 1.0).has_value());
  const double exact = volume(b) - gaussian_box_integral(u, b);
  EXPECT_NEAR(cell_deviation(u, b, 0.0, 1.0, 1.0), exact, 1e-13 * volume(b));
}

// Cells of width 0.1 across the Gaussian (the ball studies' coarse cells):
// degree 8 has not converged there, and the decay of its last bands predicts
// one of 10, 12, 14, sampled on its own grid instead of 16.  Every such cell
// still matches the closed form, and the same Gaussian sampled in its
// product form gives the same degree and deviations.
TEST(ChebyshevCell3d, BetweenTheGridsTheDecayPredictsTheDegree) {
  const Gaussian3 u({0.5, 0.0, -0.1}, 0.3);
  int between = 0, cells = 0;
  double worst = 0.0;
  for (double x = 0.0; x < 0.99; x += 0.1)
    for (double y = -0.4; y < 0.39; y += 0.1) {
      const Box<3> b{{x, y, -0.23}, {x + 0.1, y + 0.1, -0.13}};
      const ChebyshevCell<3> cell(u, b, 0.0);
      ASSERT_TRUE(cell.ok()) << x << " " << y;
      ++cells;
      const int n = cell.degree();
      EXPECT_TRUE(n == 8 || n == 10 || n == 12 || n == 14 || n == 16) << n;
      if (n > 8 && n < 16) ++between;
      worst = std::max(worst, std::abs(cell.integral() - gaussian_box_integral(u, b)) / volume(b));
      // The same Gaussian sampled in its product form (tensor_values.hpp).
      const ChebyshevCell<3> product(GaussianField<3>(u.x0, u.w, 1.0, 0.0), b, 0.0);
      ASSERT_TRUE(product.ok());
      EXPECT_EQ(product.degree(), n);
      const double c = cell.integral() / volume(b) * 1.01;
      for (double p : {1.0, 2.0})
        EXPECT_NEAR(*product.deviation(c, p), *cell.deviation(c, p), 1e-15 * volume(b)) << x << " " << y << " p " << p;
    }
  // Of max|u| = 1 and the cell's volume; the closed form's own erf
  // differences carry ~1e-16.  Measured: 1.2e-15, all 80 cells at degree 12.
  EXPECT_LT(worst, 2e-15);
  std::printf("worst |Δ|/|B| %.2e, %d of %d cells between the grids\n", worst, between, cells);
  EXPECT_GT(between, cells / 2);
}

// The guess itself: geometric bands give the first even degree at which
// converged's test would pass (here 10, 12, 14, and none below the next
// grid for a decay of 0.02, which would need 18); bands that do not decay
// (a kink: k⁻²) or decay slowly give none.
TEST(ChebyshevSeries, PredictedDegreeFollowsTheDecay) {
  const int n = 8, m = n + 1;
  const std::pair<double, int> cases[] = {{0.001, 10}, {0.002, 12}, {0.005, 14}, {0.02, 0}};
  for (const auto& [r, expect] : cases) {
    std::vector<double> a(m);
    for (int k = 0; k < m; ++k) a[k] = std::pow(r, k / 2.0);  // r every two degrees
    // Bands at degree d: tail = r^{(d−1)/2}; passes where tail · r ≤ 1e-15
    // (and tail ≤ 1e-10).
    int first = 0;
    for (int d = n + 2; d < 2 * n && !first; d += 2) {
      const double tail = std::pow(r, (d - 1) / 2.0);
      if (tail <= 1e-10 && tail * r <= kChebyshevTail) first = d;
    }
    ASSERT_EQ(first, expect) << r;  // the cases are what they say
    EXPECT_EQ(chebyshev::predicted_degree(a, n, 1, 1.0, 2 * n), expect) << r;
    EXPECT_FALSE(chebyshev::converged(a, n, 1, 1.0)) << r;
  }
  std::vector<double> kink(m);
  for (int k = 0; k < m; ++k) kink[k] = 1.0 / ((k + 1.0) * (k + 1.0));
  EXPECT_EQ(chebyshev::predicted_degree(kink, n, 1, 1.0, 2 * n), 0);
  std::vector<double> slow(m);
  for (int k = 0; k < m; ++k) slow[k] = std::pow(0.3, k / 2.0);  // would need degree 58
  EXPECT_EQ(chebyshev::predicted_degree(slow, n, 1, 1.0, 2 * n), 0);
}

// A guess that fails: a Gaussian plus 1e-9 T_13 along z (in the cell's own
// coordinate) decays like the Gaussian at degree 8, so the guess is below
// 13 and misses the T_13 term; the cell then takes degree 16 on degree 8's
// points (and the guess's are not reused), and its integral is the
// Gaussian's closed form (∫T_13 = 0).
struct GaussianPlusT13 final : Field<3> {
  Gaussian3 g{{0.05, 0.1, 0.15}, 0.3};
  Box<3> cell{{0.3, 0.3, 0.3}, {0.4, 0.4, 0.4}};
  mutable long evaluations = 0;
  double operator()(const Point<3>& x, double t) const override {
    ++evaluations;
    const double s = std::clamp((x[2] - 0.35) / 0.05, -1.0, 1.0);
    return g(x, t) + 1e-9 * std::cos(13 * std::acos(s));
  }
};

TEST(ChebyshevCell3d, AFailedGuessFallsBackToSixteenOnEightsPoints) {
  const GaussianPlusT13 u;
  const ChebyshevCell<3> cell(u, u.cell, 0.0);
  ASSERT_TRUE(cell.ok());
  EXPECT_EQ(cell.degree(), 16);
  // 9³ for degree 8, 13³ for the guess (12), 17³ − 9³ new points for 16.
  EXPECT_EQ(u.evaluations, 729 + 2197 + (4913 - 729));
  EXPECT_NEAR(cell.integral(), gaussian_box_integral(u.g, u.cell), 1e-15 * volume(u.cell));
}

TEST(ChebyshevCell3d, RefusesListedBreaks) {
  EXPECT_FALSE(ChebyshevCell<3>(ListedFront(), {{0.0, 0.0, 0.4}, {0.1, 0.1, 0.6}}, 0.0).ok());
  EXPECT_TRUE(ChebyshevCell<3>(ListedFront(), {{0.0, 0.0, 0.6}, {0.1, 0.1, 0.7}}, 0.0).ok());
  EXPECT_NEAR(cell_integral<3>(ListedFront(), {{0.0, 0.0, 0.4}, {0.1, 0.1, 0.6}}, 0.0), 0.001, 1e-17);
}

// A polynomial re-expanded on octants keeps its integral: the half-interval
// maps are exact.
TEST(ChebyshevSeries3d, AbsIntegralOfAPolynomialOfOneSignAndOfAPlane) {
  const int m = 5;
  std::vector<double> a(m * m * m, 0.0);
  a[0] = 3.0;
  a[(1 * m + 2) * m + 3] = 0.5;  // T1(x) T2(y) T3(z)
  EXPECT_NEAR(*chebyshev::abs_integral_3d(a, m, 4.0, 3), chebyshev::integral_3d(a, m), 1e-14);
  EXPECT_NEAR(chebyshev::integral_3d(a, m), 24.0, 1e-14);
  // P = x + y/2 − 1/4 (monotone in x): ∫|P| over the cube, by a 1D integral
  // in s = x + y/2 of the trapezoid-weighted |s − 1/4|: compare with a brute
  // midpoint sum of the closed-form line integrals in x.
  std::vector<double> p(m * m * m, 0.0);
  p[0] = -0.25;
  p[(1 * m + 0) * m + 0] = 1.0;
  p[(0 * m + 1) * m + 0] = 0.5;
  const auto v = chebyshev::abs_integral_3d(p, m, 2.0, 0);
  ASSERT_TRUE(v.has_value());
  // ∫_{-1}^{1} |x + k| dx = (1 + k)²/2 + (1 − k)²/2 for |k| ≤ 1, k = y/2 − 1/4.
  const auto line = [](double k) { return 0.5 * (1 + k) * (1 + k) + 0.5 * (1 - k) * (1 - k); };
  // Quadratic in y: Simpson's rule is exact; times 2 for z.
  const double exact = 2.0 * (line(-0.75) + 4 * line(-0.25) + line(0.25)) / 3.0;
  EXPECT_NEAR(*v, exact, 1e-14);
}

}  // namespace
}  // namespace sphconv::reference
