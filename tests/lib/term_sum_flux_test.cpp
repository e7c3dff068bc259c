// φ(u) = Σ_j s_j f_j(u), the flux along a direction of F = Σ_j V_j f_j
// (lib/method/term_sum_flux.hpp): its range, sup |φ'| and ∫|φ'| over random
// intervals against dense brute-force sampling, for the three cases it
// separates — polynomial terms only (roots of P', P''), sine and cosine only
// (C sin(u + δ)), and both (the certified search, exact to
// kTermSearchTolerance).  A missed critical point costs O(1); the
// tolerances are the sampling error, sup |φ''| (Δ/2)²/2 per extremum, Δ the
// sample spacing, and for the search its stated tolerance.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "lib/method/numerical_flux.hpp"
#include "lib/method/term_sum_flux.hpp"

namespace sphconv {
namespace {

constexpr int kSamples = 40000;

// sup |φ^(k)| over [−R, R], k = 2 or 3: Σ |p_i| i!/(i−k)! R^(i−k) + hypot(A, B).
double derivative_bound(const TermSumFlux& phi, int k, double R) {
  double b = std::hypot(phi.A, phi.B);
  for (int i = k; i <= phi.n; ++i) {
    double falling = 1.0;
    for (int j = 0; j < k; ++j) falling *= i - j;
    b += std::abs(phi.p[i]) * falling * std::pow(R, i - k);
  }
  return b;
}

void check_against_sampling(const TermSumFlux& phi, double lo, double hi) {
  const double R = std::max(std::abs(lo), std::abs(hi));
  const double step = (hi - lo) / kSamples;
  double smin = phi.f(lo), smax = smin, sdf = std::abs(phi.df(lo)), stv = 0.0, prev = smin;
  for (int i = 1; i <= kSamples; ++i) {
    const double x = i == kSamples ? hi : lo + step * i, fx = phi.f(x);
    smin = std::min(smin, fx), smax = std::max(smax, fx);
    sdf = std::max(sdf, std::abs(phi.df(x)));
    stv += std::abs(fx - prev);
    prev = fx;
  }
  double fmin, fmax;
  phi.range(lo, hi, fmin, fmax);
  const double scale = 1.0 + std::max(std::abs(smin), std::abs(smax));
  // Round-off, and for the search its tolerance (mixed terms only).
  const bool searched = phi.trigonometric() && phi.n > 0;
  const double round = 1e-13 * scale + (searched ? 2.0 * kTermSearchTolerance * scale : 0.0);
  const double tol2 = 0.5 * derivative_bound(phi, 2, R) * 0.25 * step * step + round;
  const double tol3 = 0.5 * derivative_bound(phi, 3, R) * 0.25 * step * step + 1e-13 * (1.0 + sdf) +
                      (searched ? 2.0 * kTermSearchTolerance * (1.0 + sdf) : 0.0);
  EXPECT_LE(fmin, smin + round) << lo << " " << hi;
  EXPECT_GE(fmin, smin - tol2) << lo << " " << hi;
  EXPECT_GE(fmax, smax - round) << lo << " " << hi;
  EXPECT_LE(fmax, smax + tol2) << lo << " " << hi;
  const double m = phi.max_abs_df(lo, hi);
  EXPECT_GE(m, sdf - 1e-13 * (1.0 + sdf)) << lo << " " << hi;
  EXPECT_LE(m, sdf + tol3) << lo << " " << hi;
  const double tv = phi.variation(lo, hi);
  const double noise = 4.0 * kSamples * std::numeric_limits<double>::epsilon() * scale;
  EXPECT_GE(tv, stv - noise - round) << lo << " " << hi;
  EXPECT_LE(tv, stv + 16.0 * tol2 + noise) << lo << " " << hi;
  // [φ](u, v): the quotient, and φ' at v = u.
  const double dd = phi.divided_difference(lo, hi);
  EXPECT_NEAR(dd, (phi.f(hi) - phi.f(lo)) / (hi - lo), 1e-12 * scale * (1.0 + R) / (hi - lo));
  EXPECT_NEAR(phi.divided_difference(lo, lo), phi.df(lo), 1e-12 * (1.0 + std::abs(phi.df(lo))));
}

// Random s_j times random terms: polynomial terms (linear, burgers, cubic,
// a random polynomial of degree ≤ 5) and/or sin, cos.
TermSumFlux random_phi(std::mt19937_64& rng, bool polynomial, bool trigonometric) {
  std::uniform_real_distribution<double> s(-2.0, 2.0), c(-1.0, 1.0);
  TermSumFlux phi;
  if (polynomial) {
    phi.p[1] += s(rng);         // linear
    phi.p[2] += 0.5 * s(rng);   // burgers
    phi.p[3] += s(rng);         // cubic
    const double sj = s(rng);   // a polynomial term
    for (int i = 0; i <= 5; ++i) phi.p[i] += sj * c(rng);
  }
  if (trigonometric) phi.A = s(rng), phi.B = s(rng);
  phi.normalise();
  return phi;
}

void check_family(bool polynomial, bool trigonometric, double R, int cases) {
  std::mt19937_64 rng(polynomial * 2 + trigonometric);
  std::uniform_real_distribution<double> state(-R, R);
  for (int i = 0; i < cases; ++i) {
    const TermSumFlux phi = random_phi(rng, polynomial, trigonometric);
    double lo = state(rng), hi = state(rng);
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-3) continue;
    check_against_sampling(phi, lo, hi);
  }
}

TEST(TermSumFlux, PolynomialTermsAgainstSampling) { check_family(true, false, 2.0, 150); }
TEST(TermSumFlux, SineAndCosineTermsAgainstSampling) { check_family(false, true, 12.0, 150); }
TEST(TermSumFlux, MixedTermsAgainstSampling) { check_family(true, true, 3.0, 150); }

// KPP along n: sin u n_x + cos u n_y = sin(u + δ) for unit n: range [−1, 1]
// on any interval longer than 2π, and the total variation 4 per period.
TEST(TermSumFlux, KppAlongAUnitDirection) {
  TermSumFlux phi;
  phi.A = std::cos(0.3), phi.B = std::sin(0.3);
  phi.normalise();
  double fmin, fmax;
  phi.range(-4.0, 4.0, fmin, fmax);
  EXPECT_NEAR(fmin, -1.0, 1e-15);
  EXPECT_NEAR(fmax, 1.0, 1e-15);
  EXPECT_NEAR(phi.variation(0.0, 4.0 * std::numbers::pi), 8.0, 1e-13);
  EXPECT_NEAR(phi.max_abs_df(-4.0, 4.0), 1.0, 1e-15);
}

// The search where φ' has a triple zero (φ = u²/2 − 1 + cos u, φ' = u − sin u,
// φ'' = 1 − cos u ≥ 0): the flat minimum φ(0) = 0 is found, and ∫|φ'| splits there.
TEST(TermSumFlux, SearchFindsAnExtremumNextToAnInflection) {
  TermSumFlux phi;
  phi.p[2] = 0.5, phi.p[0] = -1.0, phi.B = 1.0;
  phi.normalise();
  double fmin, fmax;
  phi.range(-0.7, 1.3, fmin, fmax);
  EXPECT_NEAR(fmin, 0.0, 1e-13);  // φ(0) = 0 − 1 + 1
  EXPECT_NEAR(phi.variation(-0.7, 1.3), phi.f(-0.7) + phi.f(1.3) - 2.0 * phi.f(0.0), 1e-13);
}

}  // namespace
}  // namespace sphconv
