// The fixed Chebyshev rule of smooth cells (reference/chebyshev_cell.hpp)
// against closed forms and against the adaptive path it stands in for.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "reference/chebyshev_cell.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

// sin 2π(x + y) (2D) or sin 2πx (1D): an oblique plane wave, no breaks.
template <int dim>
struct Wave final : Field<dim> {
  double operator()(const Point<dim>& x, double) const override {
    double s = 0.0;
    for (double v : x) s += v;
    return std::sin(2 * pi * s);
  }
};

// A kink the field does not list: |x − 0.305|.
struct UnlistedKink final : Field<1> {
  double operator()(const Point<1>& x, double) const override { return std::abs(x[0] - 0.305); }
};

// A jump at x = 0.305, listed.
struct Step final : Field<1> {
  double operator()(const Point<1>& x, double) const override { return x[0] < 0.305 ? 1.0 : 0.0; }
  std::vector<double> breaks(const Point<1>&, int, double a, double b, double) const override {
    return a < 0.305 && 0.305 < b ? std::vector<double>{0.305} : std::vector<double>{};
  }
};

TEST(ChebyshevSeries, RootsAndAbsIntegralOfAKnownPolynomial) {
  // P = T_2 − 0.5 = 2x² − 1.5: roots ±√0.75; ∫|P| over [−1, 1] in closed form.
  const std::vector<double> a{-0.5, 0.0, 1.0};
  const auto r = chebyshev::roots(a, -1.0, 1.0);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], -std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(r[1], std::sqrt(0.75), 1e-15);
  const double x0 = std::sqrt(0.75);
  auto Q = [](double x) { return 2 * x * x * x / 3 - 1.5 * x; };
  const double exact = 2 * (std::abs(Q(x0) - Q(0.0)) + std::abs(Q(1.0) - Q(x0)));
  EXPECT_NEAR(chebyshev::abs_integral(a, -1.0, 1.0), exact, 1e-15);
  EXPECT_NEAR(chebyshev::integral(a), 2.0 * 2 / 3 - 3.0, 1e-15);
  EXPECT_NEAR(chebyshev::square_integral(a), 2 * (4.0 / 5 - 2 * 1.5 * 2 / 3 + 1.5 * 1.5), 1e-14);
}

TEST(ChebyshevSeries, RootPairBetweenSamples) {
  // P = (x − 0.3)² − 1e-6: two roots 2e-3 apart, closer than the sampling step.
  const std::vector<double> a{0.5 + 0.09 - 1e-6, -0.6, 0.5};  // x² = (T_0 + T_2)/2
  const auto r = chebyshev::roots(a, -1.0, 1.0);
  // A near-double root: round-off δP of the coefficients moves each root by
  // δP/|P'| = 1e-16/2e-3 = 5e-14.
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 0.299, 1e-13);
  EXPECT_NEAR(r[1], 0.301, 1e-13);
}

// ∫_{−1}^{1} |P| in long double: the root by bisection to the last bit, ∫
// from the antiderivative's series by Clenshaw's recurrence.
long double abs_integral_long(const std::vector<double>& a) {
  const std::size_t n = a.size();
  auto clenshaw = [](const std::vector<long double>& c, long double x) {
    long double b1 = 0, b2 = 0;
    for (std::size_t k = c.size(); k-- > 1;) {
      const long double b0 = c[k] + 2 * x * b1 - b2;
      b2 = b1, b1 = b0;
    }
    return c[0] + x * b1 - b2;
  };
  std::vector<long double> A(a.begin(), a.end()), Q(n + 1, 0.0L);
  for (std::size_t k = 1; k <= n; ++k)
    Q[k] = ((k == 1 ? 2.0L : 1.0L) * (k - 1 < n ? A[k - 1] : 0.0L) - (k + 1 < n ? A[k + 1] : 0.0L)) / (2.0L * k);
  const long double lo = clenshaw(A, -1), hi = clenshaw(A, 1);
  const long double q_lo = clenshaw(Q, -1), q_hi = clenshaw(Q, 1);
  if ((lo > 0) == (hi > 0)) return std::fabs(q_hi - q_lo);
  long double l = -1, h = 1;
  for (int i = 0; i < 200; ++i) {
    const long double m = (l + h) / 2;
    ((clenshaw(A, m) > 0) == (lo > 0) ? l : h) = m;
  }
  const long double q_r = clenshaw(Q, (l + h) / 2);
  return std::fabs(q_r - q_lo) + std::fabs(q_hi - q_r);
}

// The antiderivative (its 1/(2k) tabulated below 128, divided above) against
// its closed-form check, the derivative series, and ∫T_m against 2/(1 − m²),
// on both sides of the table's end; the buffer form equals the returned one,
// and the monotone split takes a series longer than the table.
TEST(ChebyshevSeries, AntiderivativeAndTIntegralHoldPastTheTable) {
  for (std::size_t m = 0; m < 200; ++m) {
    const double closed = m % 2 ? 0.0 : 2.0 / (1.0 - static_cast<double>(m) * static_cast<double>(m));
    EXPECT_EQ(chebyshev::t_integral(m), closed) << m;
  }
  std::mt19937 g(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> a(150), buffer(3, 7.0);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = U(g) / static_cast<double>((k + 1) * (k + 1));
  const auto A = chebyshev::antiderivative(a);
  chebyshev::antiderivative(a, buffer);
  EXPECT_EQ(A, buffer);
  ASSERT_EQ(A.size(), a.size() + 1);
  const auto back = chebyshev::derivative(A);
  ASSERT_GE(back.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(back[k], a[k], 1e-13) << k;
  // ∫ over [−1, 1] two ways: Q(1) − Q(−1) and Σ a_k ∫T_k.
  const auto [q_lo, q_hi] = chebyshev::end_values(A);
  // Both sums' round-off: a few ulps of Σ|terms| (150 terms of either sign).
  double terms = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) terms += std::abs(a[k] * chebyshev::t_integral(k));
  for (double q : A) terms += 2.0 * std::abs(q);
  EXPECT_NEAR(q_hi - q_lo, chebyshev::integral(a), 8 * std::numeric_limits<double>::epsilon() * terms);
  // Monotone: 1.5 T_1 plus a tail with |Σ a_k T_k′| ≤ Σ k² |a_k| ≤ Σ 1/k² < 1.5.
  std::vector<double> mono(a.size());
  for (std::size_t k = 2; k < a.size(); ++k) mono[k] = U(g) / std::pow(static_cast<double>(k + 1), 4);
  mono[1] = 1.5, mono[0] = 0.1;
  const double exact = static_cast<double>(abs_integral_long(mono));
  EXPECT_NEAR(chebyshev::monotone_abs_integral(mono), exact, 2e-15 * exact);
}

// P′ by the derivative of Clenshaw's recurrence against the derivative
// series (chebyshev::derivative) evaluated, on random series and points.
TEST(ChebyshevSeries, ValueAndSlopeMatchTheSeriesAndItsDerivative) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> a(2 + trial % 15);
    for (double& v : a) v = U(g);
    const auto d = chebyshev::derivative(a);
    double scale = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) scale += std::abs(a[k]) * static_cast<double>(k * k);
    for (double x : {-1.0, -0.3, U(g), 0.9, 1.0}) {
      const auto [p, dp] = chebyshev::value_and_slope(a, x);
      EXPECT_NEAR(p, chebyshev::value(a, x), 1e-15 * a.size()) << trial;
      // Both sides' round-off: at x = ±1 it grows like the degree squared
      // (2e-15 of scale = Σ k²|a_k| measured); a wrong P′ misses by ~scale.
      EXPECT_NEAR(dp, chebyshev::value(d, x), 1e-14 * scale) << trial << " x " << x;
    }
  }
}

// The monotone case's own root (Newton in the signs' bracket) against a
// long-double oracle: random monotone series (P′ ≥ 1/2 by their
// coefficients) and x + x³, with the root anywhere in (−1, 1), at 1e-13 of
// an end, or outside.
TEST(ChebyshevSeries, MonotoneAbsIntegralMatchesALongDoubleOracle) {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int m = 12;
  double worst = 0.0, general = 0.0;
  long evaluations = 0, roots = 0;
  int most = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> a(m, 0.0);
    a[1] = trial % 2 ? 1.0 : -1.0;
    for (int k = 2; k < m; ++k) a[k] = 0.5 * U(g) / (k * k * (m - 2));  // |Σ_{k≥2} a_k T_k′| ≤ 1/2
    if (trial % 5 == 0) a.assign(m, 0.0), a[1] = 1.75, a[3] = 0.25;  // x + x³: P′ from 1 to 4
    const double root = trial % 3 == 0 ? (trial % 4 ? 1.0 - 1e-13 : -1.0 + 1e-13) : 1.2 * U(g);
    a[0] = 0.0;
    a[0] = -chebyshev::value(a, root);
    const double exact = static_cast<double>(abs_integral_long(a));
    worst = std::max(worst, std::abs(chebyshev::monotone_abs_integral(a) - exact) / exact);
    general = std::max(general, std::abs(chebyshev::abs_integral(a, -1.0, 1.0) - exact) / exact);
    // The root's own cost: Newton's steps, not bisection.
    const double lo = chebyshev::value(a, -1.0), hi = chebyshev::value(a, 1.0);
    if ((lo > 0) != (hi > 0)) {
      int n = 0;
      chebyshev::monotone_root(a, lo, hi, &n);
      evaluations += n, roots += 1, most = std::max(most, n);
    }
  }
  // Measured: 4.4e-16 (the general split, sampling and toms748: 3.0e-16);
  // two Newton steps instead of convergence: 1e-6.  Evaluations 3.3 a root
  // on average, 6 at most (a convergence test after the bracket's bisection
  // instead of before: 8.6 and 53).
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(static_cast<double>(evaluations) / roots, 4.0);
  EXPECT_LE(most, 7);
  EXPECT_GT(roots, 100);
  std::printf("worst relative error %.2e, general split %.2e; %.2f evaluations a root, %d at most\n", worst, general,
              static_cast<double>(evaluations) / roots, most);
}

TEST(ChebyshevCell, SineCellIntegralsMatchClosedForms) {
  const Wave<2> u;
  for (double h : {0.04, 0.01}) {
    const Box<2> b{{0.3, 0.1}, {0.3 + h, 0.1 + h}};
    const ChebyshevCell<2> cell(u, b, 0.0);
    ASSERT_TRUE(cell.ok()) << h;
    EXPECT_EQ(cell.degree(), 8) << h;
    // ∫∫ sin 2π(x + y) = −[sin 2π(x + y)]/(4π²) over the corners.
    auto S = [](double x, double y) { return -std::sin(2 * pi * (x + y)) / (4 * pi * pi); };
    const double exact = S(b.hi[0], b.hi[1]) - S(b.hi[0], b.lo[1]) - S(b.lo[0], b.hi[1]) + S(b.lo[0], b.lo[1]);
    // The closed form cancels four corner terms of size 1/(4π²) ≈ 2.5e-2:
    // a few of their ulps (3.5e-18) is all either side can be trusted to.
    EXPECT_NEAR(cell.integral(), exact, 2e-17) << h;
    EXPECT_NEAR(cell.integral(), cell_integral_adaptive(u, b, 0.0), 2e-17) << h;
  }
}

TEST(ChebyshevCell, DeviationsMatchTheAdaptivePath) {
  const Wave<2> u;
  // Cells on the flank (monotone), at the crest (the level curve turns
  // inside: quadrants), and a level c outside the cell's range (one sign).
  for (const Box<2>& b : {Box<2>{{0.3, 0.1}, {0.34, 0.14}}, Box<2>{{0.105, 0.105}, {0.145, 0.145}},
                          Box<2>{{0.6, 0.2}, {0.61, 0.21}}}) {
    const double avg = cell_average(u, b, 0.0), vol = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]);
    const ChebyshevCell<2> cell(u, b, 0.0);
    ASSERT_TRUE(cell.ok());
    for (double c : {avg, avg + 0.01, 2.0})
      for (double p : {1.0, 2.0}) {
        const auto v = cell.deviation(c, p);
        ASSERT_TRUE(v.has_value()) << b.lo[0] << " c " << c << " p " << p;
        EXPECT_NEAR(*v, cell_deviation_adaptive(u, b, 0.0, c, p), 1e-13 * vol) << b.lo[0] << " c " << c << " p " << p;
      }
  }
}

TEST(ChebyshevCell, OneDimensionalDeviationsMatchClosedForms) {
  const Wave<1> u;
  const Box<1> b{{0.2}, {0.23}};
  const ChebyshevCell<1> cell(u, b, 0.0);
  ASSERT_TRUE(cell.ok());
  // c = sin(2π·0.215): one root at 0.215; ∫|c − sin 2πx| on each side.
  const double r = 0.215, c = std::sin(2 * pi * r);
  auto G = [&](double x) { return c * x + std::cos(2 * pi * x) / (2 * pi); };  // ∫(c − sin 2πx)
  const double exact = std::abs(G(r) - G(b.lo[0])) + std::abs(G(b.hi[0]) - G(r));
  EXPECT_NEAR(*cell.deviation(c, 1.0), exact, 1e-17);
  EXPECT_NEAR(*cell.deviation(c, 1.0), cell_deviation_adaptive(u, b, 0.0, c, 1.0), 1e-17);
  EXPECT_NEAR(*cell.deviation(c, 2.0), cell_deviation_adaptive(u, b, 0.0, c, 2.0), 1e-17);
  EXPECT_FALSE(cell.deviation(c, 1.5).has_value());  // other p: the adaptive path
}

TEST(ChebyshevCell, RefusesKinksAndJumps) {
  // The coefficients of a kink decay like k⁻², of a jump like k⁻¹: refused
  // (the adaptive path takes them, with their splits).
  EXPECT_FALSE(ChebyshevCell<1>(UnlistedKink(), {{0.3}, {0.31}}, 0.0).ok());
  EXPECT_FALSE(ChebyshevCell<1>(Step(), {{0.3}, {0.31}}, 0.0).ok());
  EXPECT_TRUE(ChebyshevCell<1>(Step(), {{0.31}, {0.32}}, 0.0).ok());
  // And the public functions still give the split answers there.
  EXPECT_NEAR(cell_integral<1>(Step(), {{0.3}, {0.31}}, 0.0), 0.005, 1e-16);
  EXPECT_NEAR(cell_deviation<1>(UnlistedKink(), {{0.3}, {0.31}}, 0.0, 0.0, 1.0),
              cell_deviation_adaptive<1>(UnlistedKink(), {{0.3}, {0.31}}, 0.0, 0.0, 1.0), 1e-17);
}

TEST(ChebyshevCell, BatchedDeviationsEqualSingleOnes) {
  const Wave<2> u;
  const Box<2> b{{0.3, 0.1}, {0.34, 0.14}};
  const auto v = cell_deviations(u, b, 0.0, 0.2, {1.0, 2.0, 3.0});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], cell_deviation(u, b, 0.0, 0.2, 1.0));
  EXPECT_EQ(v[1], cell_deviation(u, b, 0.0, 0.2, 2.0));
  EXPECT_EQ(v[2], cell_deviation_adaptive(u, b, 0.0, 0.2, 3.0));
}

}  // namespace
}  // namespace sphconv::reference
