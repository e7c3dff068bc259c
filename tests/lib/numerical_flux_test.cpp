// E-flux properties (29)/(30) for every numerical flux and every scalar flux,
// on random states (the nonconvex Buckley–Leverett, cubic, polynomial, sine
// and cosine fluxes among them): consistency g(s,u,u) = s f(u), conservation g(s,u,v) = −g(−s,v,u),
// E-flux Q ≥ Q_Godunov, and C ≥ 0.
#include <gtest/gtest.h>

#include <random>

#include "lib/method/numerical_flux.hpp"
#include "lib/method/term_sum_flux.hpp"

namespace sphconv {
namespace {

template <class Flux>
struct Case {
  Flux flux;
  double lo, hi;  // the state interval sampled
};

template <class G, class Flux>
void check_eflux(G g, const Case<Flux>& c) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> state(c.lo, c.hi), dir(-2.0, 2.0);
  const Godunov<Flux> godunov{c.flux};
  if constexpr (requires { g.global_viscosity; }) g.global_viscosity = 2.0 * max_abs_df(c.flux, c.lo, c.hi);
  for (int i = 0; i < 4000; ++i) {
    const double s = dir(rng), u = state(rng);
    const double v = i % 10 == 0 ? u : state(rng);
    const double scale = 1.0 + std::abs(s * c.flux.f(u)) + std::abs(s * c.flux.f(v));
    // consistency
    EXPECT_NEAR(g(s, u, u), s * c.flux.f(u), 1e-15 * scale);
    // conservation
    EXPECT_NEAR(g(s, u, v), -g(-s, v, u), 1e-15 * scale);
    // E-flux: Q ≥ Q_G ⇔ (g − g_G)(v − u) ≤ 0, compared without dividing by v − u
    EXPECT_LE((g(s, u, v) - godunov(s, u, v)) * (v - u), 1e-14 * scale * std::abs(v - u));
    // incremental coefficient
    EXPECT_GE(incremental_coefficient(g, s, u, v, g(s, u, v)), -1e-12 * scale);
    EXPECT_GE(numerical_viscosity(g, s, u, v) - numerical_viscosity(godunov, s, u, v), -1e-9 * scale);
    // pair_flux (the hot loop's closed forms) against the textbook quotients
    // of (30): g to the bit, both C's to round-off of the quotient, which
    // loses |φ|/|v − u| ulps where v − u is small.
    const PairFlux f = pair_flux(g, s, u, v);
    EXPECT_EQ(f.g, g(s, u, v));
    const double du = std::abs(v - u);
    const double tol = 1e-14 * scale * (1.0 + (du > 0.0 ? scale / du : 0.0));
    EXPECT_NEAR(f.c_kl, incremental_coefficient(g, s, u, v, g(s, u, v)), tol) << s << " " << u << " " << v;
    EXPECT_NEAR(f.c_lk, incremental_coefficient(g, -s, v, u, -g(s, u, v)), tol) << s << " " << u << " " << v;
    EXPECT_GE(f.c_kl, -1e-12 * scale);
    EXPECT_GE(f.c_lk, -1e-12 * scale);
  }
}

template <class Flux>
void check_all(const Case<Flux>& c) {
  check_eflux(Godunov<Flux>{c.flux}, c);
  check_eflux(Rusanov<Flux>{c.flux}, c);
  check_eflux(LaxFriedrichs<Flux>{c.flux}, c);
  check_eflux(EngquistOsher<Flux>{c.flux}, c);
}

TEST(EFlux, Linear) { check_all(Case<LinearFlux>{{}, -2.0, 2.0}); }
TEST(EFlux, Burgers) { check_all(Case<BurgersFlux>{{}, -2.0, 2.0}); }
TEST(EFlux, Cubic) { check_all(Case<CubicFlux>{{}, -1.5, 1.5}); }
TEST(EFlux, BuckleyLeverett) { check_all(Case<BuckleyLeverettFlux>{BuckleyLeverettFlux{0.5}, 0.0, 1.0}); }
// u³ − 3u (critical points ±1, inflection 0) over states that straddle them.
TEST(EFlux, PolynomialCubic) { check_all(Case<PolynomialFlux>{PolynomialFlux({0.0, -3.0, 0.0, 1.0}), -2.0, 2.0}); }
// Degree 8 with several extrema in the sampled interval (roots of f' at
// ±0.3, ±0.6, ±0.9 and 0: f' = u (u² − 0.09)(u² − 0.36)(u² − 0.81)).
TEST(EFlux, PolynomialDegreeEight) {
  const double a = 0.09, b = 0.36, c = 0.81;
  // f' = u⁷ − (a+b+c) u⁵ + (ab+bc+ca) u³ − abc u, integrated.
  check_all(Case<PolynomialFlux>{
      PolynomialFlux({0.1, 0.0, -a * b * c / 2, 0.0, (a * b + b * c + c * a) / 4, 0.0, -(a + b + c) / 6, 0.0, 1.0 / 8}),
      -1.0, 1.0});
}
// u⁸: a 7-fold critical point and a 6-fold inflection at 0.
TEST(EFlux, PolynomialFlatMinimum) {
  check_all(Case<PolynomialFlux>{PolynomialFlux({0, 0, 0, 0, 0, 0, 0, 0, 1}), -1.2, 1.2});
}
TEST(EFlux, Sine) { check_all(Case<SineFlux>{{}, -7.0, 7.0}); }
TEST(EFlux, Cosine) { check_all(Case<CosineFlux>{{}, -7.0, 7.0}); }

// Several terms along a direction, φ = Σ_j s_j f_j (lib/method/term_sum_flux.hpp),
// each numerical flux with s scaling the whole φ: polynomial terms
// (0.7 u²/2 − 1.3 u³ + 0.4 u), the KPP pair (0.6 sin u − 0.8 cos u), and
// mixed (0.9 u²/2 + 1.5 sin u, its extrema found by the certified search).
TermSumFlux terms_phi(std::initializer_list<std::pair<int, double>> p, double A, double B) {
  TermSumFlux phi;
  for (const auto& [i, c] : p) phi.p[i] += c;
  phi.A = A, phi.B = B;
  phi.normalise();
  return phi;
}
TEST(EFlux, PolynomialTerms) { check_all(Case<TermSumFlux>{terms_phi({{2, 0.35}, {3, -1.3}, {1, 0.4}}, 0, 0), -1.5, 1.5}); }
TEST(EFlux, SineCosineTerms) { check_all(Case<TermSumFlux>{terms_phi({}, 0.6, -0.8), -7.0, 7.0}); }
TEST(EFlux, MixedTerms) { check_all(Case<TermSumFlux>{terms_phi({{2, 0.45}}, 1.5, 0.0), -5.0, 5.0}); }

TEST(EFlux, GodunovOfTheCubicPolynomialIsTheExactRiemannFlux) {
  // f = u³ − 3u, s = 1: u = −2 ≤ v = 2 gives min f over [−2, 2] = f(1) = −2
  // (and f(−2) = −2): the Godunov flux is −2; v = −2 ≤ u = 2 gives the max, f(−1) = 2.
  const Godunov<PolynomialFlux> g{PolynomialFlux({0.0, -3.0, 0.0, 1.0})};
  EXPECT_DOUBLE_EQ(g(1.0, -0.5, 2.0), -2.0);
  EXPECT_DOUBLE_EQ(g(1.0, 2.0, -1.5), 2.0);
  // Rusanov's viscosity is sup |f'| = 9 at u = ±2, not at the inflection (|f'(0)| = 3).
  const Rusanov<PolynomialFlux> r{PolynomialFlux({0.0, -3.0, 0.0, 1.0})};
  EXPECT_DOUBLE_EQ(r.viscosity(1.0, -2.0, 0.5), 9.0);
  EXPECT_DOUBLE_EQ(r.viscosity(1.0, -0.5, 0.5), 3.0);
  // sin over [0, π]: max 1 at π/2 inside the interval.
  const Godunov<SineFlux> s{};
  EXPECT_EQ(s(1.0, 3.0, 0.0), 1.0);
}

TEST(EFlux, GodunovIsTheExactRiemannFluxOfANonconvexFlux) {
  // Buckley–Leverett, a = 1: f(u) = u²/(u² + (1−u)²), f(1/2) = 1/2, f' ≥ 0 on [0,1],
  // so for s > 0 Godunov is f(u_left) when u ≤ v (the min of an increasing f).
  const Godunov<BuckleyLeverettFlux> g{BuckleyLeverettFlux{1.0}};
  EXPECT_DOUBLE_EQ(g(1.0, 0.2, 0.9), g.flux.f(0.2));
  EXPECT_DOUBLE_EQ(g(1.0, 0.9, 0.2), g.flux.f(0.9));
  // Burgers across the sonic point: u = −1 | v = 1 is a transonic fan, g = f(0) = 0.
  const Godunov<BurgersFlux> b{BurgersFlux{}};
  EXPECT_EQ(b(1.0, -1.0, 1.0), 0.0);
  EXPECT_EQ(b(1.0, 1.0, -1.0), 0.5);  // a stationary shock: max of f
}

TEST(EFlux, BuckleyLeverettInflectionPoint) {
  // a = 1: the single inflection point in (0, 1) is 1/2 by symmetry.
  const BuckleyLeverettFlux f{1.0};
  bool found = false;
  for (double p : f.inflection_points()) found = found || std::abs(p - 0.5) < 1e-14;
  EXPECT_TRUE(found);
  // sup |f'| on [0, 1] is at the inflection: f'(1/2) = 2.
  EXPECT_NEAR(max_abs_df(f, 0.0, 1.0), 2.0, 1e-14);
}

TEST(EFlux, EngquistOsherVariationIsExact) {
  // ∫_{−1}^{2} |u| du = 1/2 + 2 = 5/2 for Burgers.
  EXPECT_NEAR(flux_variation(BurgersFlux{}, -1.0, 2.0), 2.5, 1e-15);
}

// States of subnormal size (diffusion towards u = 0 makes them: a quadrants
// run with Godunov met u = −4.9e-316 next to +0): the hot loop's C's stay
// finite and within [0, |s| max(|u|, |v|)], the bound of an E-flux for
// Burgers.  Godunov's closed form once took 1/(b − a) = ∞ there (C = ∞, the
// CFL-chosen τ zero, a stalled run) and decided the upwind side on
// f(a) ≥ f(b), a tie when b² underflows (C = (a + b)/2 < 0).
template <class G>
void check_tiny_states(const G& g) {
  const double tiny[] = {0.0, 4.9e-324, -4.9e-324, 4.86635e-316, -4.86635e-316, 1e-310, -1e-310, 1e-300, -1e-300};
  for (double s : {1.0, -0.7, 1e-3})
    for (double u : tiny)
      for (double v : tiny) {
        const PairFlux f = pair_flux(g, s, u, v);
        const double bound = std::abs(s) * std::max(std::abs(u), std::abs(v));
        for (double c : {f.c_kl, f.c_lk}) {
          EXPECT_TRUE(std::isfinite(c)) << G::name << " s " << s << " u " << u << " v " << v;
          EXPECT_GE(c, 0.0) << G::name << " s " << s << " u " << u << " v " << v;
          EXPECT_LE(c, bound * (1.0 + 1e-15)) << G::name << " s " << s << " u " << u << " v " << v;
        }
      }
}

TEST(EFlux, SubnormalStatesKeepTheIncrementalCoefficientsFinite) {
  check_tiny_states(Godunov<BurgersFlux>{});
  check_tiny_states(Rusanov<BurgersFlux>{});
  check_tiny_states(EngquistOsher<BurgersFlux>{});
}

}  // namespace
}  // namespace sphconv
