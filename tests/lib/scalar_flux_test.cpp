// The interval quantities of lib/method/scalar_flux.hpp that keep the E-fluxes
// exact — the range of f over [lo, hi] (Godunov), sup |f'| (Rusanov, global
// Lax–Friedrichs), ∫|f'| (Engquist–Osher) — and the divided difference
// [f](u, v) of the Rusanov/LF pair loop, for the polynomial, sine and cosine
// fluxes, against dense brute-force sampling on random intervals.  A missed
// critical point costs O(1); the tolerances are the sampling error, bounded
// by sup |f''| (Δ/2)²/2 per extremum with Δ the sample spacing.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "lib/method/scalar_flux.hpp"
#include "reference/polynomial.hpp"

namespace sphconv {
namespace {

constexpr int kSamples = 20000;

// Bounds on sup |f^(k)| over [−R, R] for the tolerances: Σ |c_i| i!/(i−k)! R^(i−k).
double derivative_bound(const PolynomialFlux& p, int k, double R) {
  double b = 0.0;
  for (int i = k; i <= p.degree(); ++i) {
    double falling = 1.0;
    for (int j = 0; j < k; ++j) falling *= i - j;
    b += std::abs(p.coefficients()[i]) * falling * std::pow(R, i - k);
  }
  return b;
}
template <bool C>
double derivative_bound(const TrigonometricFlux<C>&, int, double) {
  return 1.0;
}

// f' = k Π (u − r_i)^{m_i} integrated: polynomials whose critical points are
// multiple (an inflection with f' = 0, a flat extremum) — the hard cases of a
// companion-matrix solve.
std::vector<double> with_critical_points(double k, const std::vector<std::pair<double, int>>& roots) {
  std::vector<double> d{k};
  for (const auto& [r, m] : roots)
    for (int j = 0; j < m; ++j) {
      std::vector<double> e(d.size() + 1, 0.0);
      for (std::size_t i = 0; i < d.size(); ++i) e[i + 1] += d[i], e[i] -= r * d[i];
      d = e;
    }
  std::vector<double> c{0.3};
  for (std::size_t i = 0; i < d.size(); ++i) c.push_back(d[i] / static_cast<double>(i + 1));
  return c;
}

template <class Flux>
void check_against_sampling(const Flux& flux, double lo, double hi) {
  const double R = std::max(std::abs(lo), std::abs(hi));
  const double step = (hi - lo) / kSamples;
  double smin = flux.f(lo), smax = smin, sdf = std::abs(flux.df(lo)), stv = 0.0, prev = smin;
  for (int i = 1; i <= kSamples; ++i) {
    const double x = i == kSamples ? hi : lo + step * i, fx = flux.f(x);
    smin = std::min(smin, fx), smax = std::max(smax, fx);
    sdf = std::max(sdf, std::abs(flux.df(x)));
    stv += std::abs(fx - prev);
    prev = fx;
  }
  double fmin, fmax;
  flux_range(flux, lo, hi, fmin, fmax);
  const double scale = 1.0 + std::max(std::abs(smin), std::abs(smax));
  const double round = 1e-13 * scale;
  const double tol2 = 0.5 * derivative_bound(flux, 2, R) * 0.25 * step * step + round;
  const double tol3 = 0.5 * derivative_bound(flux, 3, R) * 0.25 * step * step + 1e-13 * (1.0 + sdf);
  // The exact min/max bracket every sample, and a sample is within the sampling error of them.
  EXPECT_LE(fmin, smin + round) << lo << " " << hi;
  EXPECT_GE(fmin, smin - tol2) << lo << " " << hi;
  EXPECT_GE(fmax, smax - round) << lo << " " << hi;
  EXPECT_LE(fmax, smax + tol2) << lo << " " << hi;
  const double m = max_abs_df(flux, lo, hi);
  EXPECT_GE(m, sdf - 1e-13 * (1.0 + sdf)) << lo << " " << hi;
  EXPECT_LE(m, sdf + tol3) << lo << " " << hi;
  // ∫|f'| ≥ any sampled variation, and exceeds it by at most the sampling
  // error at each extremum (at most 8 in the interval for these cases).
  const double tv = flux_variation(flux, lo, hi);
  // (The sampled sum carries the round-off of every difference, 4 ulps of f each.)
  const double noise = 4.0 * kSamples * std::numeric_limits<double>::epsilon() * scale;
  EXPECT_GE(tv, stv - noise) << lo << " " << hi;
  EXPECT_LE(tv, stv + 16.0 * tol2 + noise) << lo << " " << hi;
  // [f](u, v): the quotient where it is well conditioned, f' at v = u, and
  // within sup |f''| |v − u| / 2 of f'(midpoint) for v − u = 1e-9.
  const double dd = flux.divided_difference(lo, hi);
  EXPECT_NEAR(dd, (flux.f(hi) - flux.f(lo)) / (hi - lo), 1e-12 * scale * (1.0 + R) / (hi - lo));
  EXPECT_NEAR(dd, flux.divided_difference(hi, lo), 1e-12 * (1.0 + std::abs(dd)));
  EXPECT_NEAR(flux.divided_difference(lo, lo), flux.df(lo), 1e-12 * (1.0 + std::abs(flux.df(lo))));
  const double near = flux.divided_difference(lo, lo + 1e-9);
  EXPECT_NEAR(near, flux.df(lo + 0.5e-9), 1e-13 * (1.0 + derivative_bound(flux, 2, R + 1.0)));
}

TEST(ScalarFlux, RandomPolynomialsAgainstSampling) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> coef(-2.0, 2.0), state(-2.0, 2.0);
  std::uniform_int_distribution<int> degree(0, 8);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> c(static_cast<std::size_t>(degree(rng)) + 1);
    for (double& x : c) x = coef(rng);
    const PolynomialFlux f(c);
    double lo = state(rng), hi = state(rng);
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-3) continue;
    check_against_sampling(f, lo, hi);
  }
}

TEST(ScalarFlux, PolynomialsWithMultipleCriticalPointsAgainstSampling) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> root(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double a = root(rng), b = root(rng), c = root(rng);
    // f' = ±(u − a)³ (u − b)² (u − c): a a flat extremum, b an inflection with f' = 0.
    const PolynomialFlux f(with_critical_points(trial % 2 ? 1.0 : -2.0, {{a, 3}, {b, 2}, {c, 1}}));
    check_against_sampling(f, -1.2, 1.2);
    check_against_sampling(f, std::min(a, c) - 0.01, std::max(a, c) + 0.01);
  }
  // u⁸: one 7-fold critical point, a 6-fold inflection, both at 0.
  check_against_sampling(PolynomialFlux({0, 0, 0, 0, 0, 0, 0, 0, 1}), -1.0, 0.7);
  // (u − 1/3)^8 expanded: the roots of f' are a cluster about 1/3.
  std::vector<double> c{1.0};
  for (int j = 0; j < 8; ++j) {
    std::vector<double> e(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) e[i + 1] += c[i], e[i] -= c[i] / 3.0;
    c = e;
  }
  check_against_sampling(PolynomialFlux(c), -0.5, 1.0);
}

TEST(ScalarFlux, PolynomialCriticalPointsAgainstAnIndependentRootIsolation) {
  // lib/ finds the roots of f' and f'' by a companion-matrix QR; reference/
  // isolates them by recursion on the derivatives: the simple roots agree.
  const PolynomialFlux f({0.0, -3.0, 0.0, 1.0});  // u³ − 3u: f' = 0 at ±1, f'' = 0 at 0
  ASSERT_EQ(f.critical_points().size(), 2u);
  EXPECT_DOUBLE_EQ(f.critical_points()[0], -1.0);
  EXPECT_DOUBLE_EQ(f.critical_points()[1], 1.0);
  ASSERT_EQ(f.inflection_points().size(), 1u);
  EXPECT_EQ(f.inflection_points()[0], 0.0);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> coef(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> c(9);
    for (double& x : c) x = coef(rng);
    const PolynomialFlux p(c);
    const auto iso = reference::Polynomial(c).derivative().roots_in(-50.0, 50.0);
    // Every sign change of f' is a critical point of lib/'s list, to round-off.
    std::size_t matched = 0;
    for (double r : iso) {
      double nearest = INFINITY;
      for (double q : p.critical_points()) nearest = std::min(nearest, std::abs(q - r));
      EXPECT_LE(nearest, 1e-12 * (1.0 + std::abs(r))) << trial << " root " << r;
      matched += nearest <= 1e-12 * (1.0 + std::abs(r));
    }
    // A point of the list without a sign change of f' (a near-double root the
    // QR returned as a real pair) is only harmless where f' is round-off small
    // there: f has no extremum that the list could miss by it.
    for (double q : p.critical_points()) {
      double nearest = INFINITY;
      for (double r : iso) nearest = std::min(nearest, std::abs(q - r));
      if (nearest > 1e-12 * (1.0 + std::abs(q))) {
        const double scale = derivative_bound(p, 1, std::abs(q));
        EXPECT_LE(std::abs(p.df(q)), 1e-6 * scale) << trial << " extra point " << q;
      }
    }
    EXPECT_EQ(matched, iso.size());
  }
}

TEST(ScalarFlux, PolynomialRefusesBadCoefficients) {
  EXPECT_THROW(PolynomialFlux({}), std::invalid_argument);
  EXPECT_THROW(PolynomialFlux(std::vector<double>(10, 1.0)), std::invalid_argument);
  EXPECT_THROW(PolynomialFlux({1.0, std::nan("")}), std::invalid_argument);
  EXPECT_NO_THROW(PolynomialFlux(std::vector<double>(9, 1.0)));
  // Trailing zeros do not raise the degree: u² written with zeros up to u⁸.
  EXPECT_EQ(PolynomialFlux({0, 0, 1, 0, 0, 0, 0, 0, 0}).degree(), 2);
}

TEST(ScalarFlux, TrigonometricAgainstSampling) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> state(-10.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    double lo = state(rng), hi = state(rng);
    if (lo > hi) std::swap(lo, hi);
    // narrow intervals too, where an extremum is inside or just outside
    if (trial % 3 == 0) hi = lo + 0.01 * (hi - lo);
    if (hi - lo < 1e-4) continue;
    check_against_sampling(SineFlux{}, lo, hi);
    check_against_sampling(CosineFlux{}, lo, hi);
  }
  // Intervals ending at an extremum or a zero.
  const double pi = std::numbers::pi;
  check_against_sampling(SineFlux{}, 0.5 * pi, 2.0);
  check_against_sampling(CosineFlux{}, -pi, 0.0);
  EXPECT_NEAR(flux_variation(SineFlux{}, -0.5 * pi, 4.5 * pi), 10.0, 1e-14);  // five monotone halves
  EXPECT_NEAR(flux_variation(CosineFlux{}, -pi, 3.0 * pi), 8.0, 1e-14);
}

}  // namespace
}  // namespace sphconv
