// The Riemann engine: closed forms, and on every wave it returns the
// Rankine–Hugoniot relation, Oleinik's chord condition and the tangency of a
// shock to the fan it borders (checked from f directly, not from the engine);
// for the polynomial, sine and cosine fluxes also the whole solution against
// an independent construction from dense samples of f.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/riemann.hpp"

namespace sphconv::reference {
namespace {

ScalarFlux flux(const std::string& name, double a = 1.0) {
  if (name == "buckley-leverett") return make_flux({name, {{"a", a}}});
  return make_flux({name, {}});
}

// Properties every admissible wave fan has.  The tolerances are round-off of
// the states (TOMS 748 to full precision): 1e-12 relative to the flux scale.
void check_admissible(const ScalarFlux& f, const RiemannSolution& r) {
  const auto& w = r.waves();
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w.front().u_minus, r.u_left());
  EXPECT_EQ(w.back().u_plus, r.u_right());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      EXPECT_EQ(w[i - 1].u_plus, w[i].u_minus);
      EXPECT_LE(w[i - 1].speed_plus, w[i].speed_minus + 1e-12);
    }
    const double um = w[i].u_minus, up = w[i].u_plus;
    if (w[i].kind == Wave::Kind::shock) {
      const double s = w[i].speed_minus;
      EXPECT_NEAR(s * (up - um), f.f(up) - f.f(um), 1e-13);  // Rankine–Hugoniot
      // Oleinik: for u between u−, u+, the chord (speed s) lies below f when
      // u− < u+ and above f when u− > u+.
      for (int k = 1; k < 200; ++k) {
        const double u = um + (up - um) * k / 200.0;
        const double gap = f.f(u) - (f.f(um) + s * (u - um));
        EXPECT_GE((up > um ? 1 : -1) * gap, -1e-13) << "u = " << u;
      }
      // A shock bordering a fan is tangent to f there (speed = f').
      if (i > 0 && w[i - 1].kind == Wave::Kind::fan) {
        EXPECT_NEAR(f.df(um), s, 1e-12);
      }
      if (i + 1 < w.size() && w[i + 1].kind == Wave::Kind::fan) {
        EXPECT_NEAR(f.df(up), s, 1e-12);
      }
    } else {
      EXPECT_NEAR(w[i].speed_minus, f.df(um), 1e-15);
      EXPECT_NEAR(w[i].speed_plus, f.df(up), 1e-15);
    }
  }
}

TEST(Riemann, BurgersShockRarefactionAndSonic) {
  const auto f = flux("burgers");
  auto s = solve_riemann(f, 1.0, 0.0);
  ASSERT_EQ(s.waves().size(), 1u);
  EXPECT_EQ(s.waves()[0].kind, Wave::Kind::shock);
  EXPECT_NEAR(s.waves()[0].speed_minus, 0.5, 1e-15);
  auto r = solve_riemann(f, -1.0, 1.0);  // transonic rarefaction
  ASSERT_EQ(r.waves().size(), 1u);
  EXPECT_EQ(r.waves()[0].kind, Wave::Kind::fan);
  for (double xi : {-2.0, -0.7, 0.0, 0.3, 1.0, 3.0})
    EXPECT_NEAR(r.value(xi), std::clamp(xi, -1.0, 1.0), 1e-15);
  check_admissible(f, s);
  check_admissible(f, r);
}

TEST(Riemann, CubicCompositeWaveClosedForm) {
  // u³ from 1 down to −1: shock 1 → −1/2 at speed 3/4 = f'(−1/2) (the chord
  // from 1 is tangent at −1/2: 2p² − p − 1 = 0), then a fan −1/2 → −1.
  const auto f = flux("cubic");
  auto r = solve_riemann(f, 1.0, -1.0);
  ASSERT_EQ(r.waves().size(), 2u);
  EXPECT_EQ(r.waves()[0].kind, Wave::Kind::shock);
  EXPECT_NEAR(r.waves()[0].u_plus, -0.5, 1e-14);
  EXPECT_NEAR(r.waves()[0].speed_minus, 0.75, 1e-14);
  EXPECT_NEAR(r.value(2.0), -std::sqrt(2.0 / 3.0), 1e-14);  // 3u² = 2, u < 0
  check_admissible(f, r);
  // And upwards, −1 to 1: chord from −1 tangent at 1/2, then a fan.
  auto q = solve_riemann(f, -1.0, 1.0);
  ASSERT_EQ(q.waves().size(), 2u);
  EXPECT_NEAR(q.waves()[0].u_plus, 0.5, 1e-14);
  check_admissible(f, q);
}

TEST(Riemann, BuckleyLeverettInjectionClosedForm) {
  for (double a : {0.5, 1.0, 2.0}) {
    const auto f = flux("buckley-leverett", a);
    auto r = solve_riemann(f, 1.0, 0.0);
    const double us = std::sqrt(a / (1 + a));
    ASSERT_EQ(r.waves().size(), 2u);
    EXPECT_EQ(r.waves()[0].kind, Wave::Kind::fan);
    EXPECT_EQ(r.waves()[1].kind, Wave::Kind::shock);
    EXPECT_NEAR(r.waves()[1].u_minus, us, 1e-14);
    EXPECT_NEAR(r.waves()[1].speed_minus, f.f(us) / us, 1e-14);
    check_admissible(f, r);
  }
}

TEST(Riemann, AdmissibleOnManyDataAndFluxes) {
  for (const std::string name : {"burgers", "cubic", "buckley-leverett", "linear"})
    for (double ul : {-1.3, -0.2, 0.0, 0.4, 1.0, 1.7})
      for (double ur : {-1.1, 0.0, 0.25, 0.9, 2.0}) {
        if (ul == ur) continue;
        SCOPED_TRACE(name + " " + std::to_string(ul) + " | " + std::to_string(ur));
        const auto f = flux(name, 0.5);
        check_admissible(f, solve_riemann(f, ul, ur));
      }
}

TEST(Riemann, PlaneWaveExactKindIn2D) {
  // Burgers along n with V = (1, 1): flux (n·V) u²/2; value at a point is the
  // 1D solution at ξ = (n·x − x0)/t with speeds scaled by n·V.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Problem p;
  p.flux = {"burgers", {}};
  p.initial = {"riemann", {{"u_left", 0.0}, {"u_right", 1.0}, {"position", 0.1},
                           {"normal", std::vector<double>{c, s}}}};
  auto u = make_exact<2>({"riemann", {}}, p);
  const double nv = c + s, t = 0.4;
  for (double x : {-0.2, 0.1, 0.3, 0.6}) {
    const double xi = (c * x + s * 0.2 - 0.1) / t;
    EXPECT_NEAR((*u)({x, 0.2}, t), std::clamp(xi / nv, 0.0, 1.0), 1e-14);
  }
}

// Osher's formula read pointwise, without an envelope: for u_l < u_r,
// u(ξ) = argmin over u in [u_l, u_r] of f(u) − ξ u (the tangent of slope ξ
// to the lower convex hull touches it there), argmax for u_l > u_r; here the
// argmin over n + 1 equispaced samples, within one spacing of the exact one
// wherever the minimiser is unique (not on a shock).
struct SampledOsher {
  SampledOsher(const ScalarFlux& f, double ul_, double ur_, int n) : ul(ul_), ur(ur_) {
    for (int i = 0; i <= n; ++i) u.push_back(ul + (ur - ul) * i / n), fu.push_back(f.f(u.back()));
  }
  double operator()(double xi) const {
    const double sg = ul < ur ? 1.0 : -1.0;
    double best = INFINITY, arg = ul;
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double g = sg * (fu[i] - xi * u[i]);
      if (g < best) best = g, arg = u[i];
    }
    return arg;
  }
  double ul, ur;
  std::vector<double> u, fu;
};

// The engine's u(ξ) against the sampled construction on a grid of ξ through
// every wave, and at ξ ± 1e-6 on either side of every break (a shock placed
// wrong by more than that, or a state on the wrong side of it, differs by
// the jump).
void check_against_sampling(const ScalarFlux& f, double ul, double ur) {
  const auto r = solve_riemann(f, ul, ur);
  check_admissible(f, r);
  constexpr int n = 200000;
  const double du = std::abs(ur - ul) / n;
  const SampledOsher sampled(f, ul, ur, n);
  std::vector<double> xis;
  const auto br = r.breaks();
  const double lo = br.front() - 1.0, hi = br.back() + 1.0;
  for (int i = 0; i <= 200; ++i) xis.push_back(lo + (hi - lo) * i / 200);
  for (double b : br) xis.push_back(b - 1e-6), xis.push_back(b + 1e-6);
  for (double xi : xis) {
    bool on_shock = false;
    for (const auto& w : r.waves())
      on_shock = on_shock || (w.kind == Wave::Kind::shock && std::abs(xi - w.speed_minus) < 1e-9);
    if (on_shock) continue;
    EXPECT_NEAR(r.value(xi), sampled(xi), 1.01 * du) << ul << " | " << ur << " at ξ = " << xi;
  }
}

ScalarFlux polynomial(std::vector<double> c) { return make_flux({"polynomial", {{"coefficients", c}}}); }

TEST(Riemann, CubicPolynomialCompoundWaves) {
  // f = u³ − 3u, inflection at 0.  −1.5 | 1.5: the chord from −1.5 touches f
  // at q with f'(q)(q − u_l) = f(q) − f(u_l), i.e. 2q³ + 4.5 q² − 3.375 = 0,
  // q = 0.75 = −u_l/2: a shock of speed f'(0.75) = −1.3125 attached to a fan
  // 0.75 … 1.5 (speeds up to f'(1.5) = 3.75).
  const auto f = polynomial({0.0, -3.0, 0.0, 1.0});
  const auto r = solve_riemann(f, -1.5, 1.5);
  ASSERT_EQ(r.waves().size(), 2u);
  EXPECT_EQ(r.waves()[0].kind, Wave::Kind::shock);
  EXPECT_NEAR(r.waves()[0].u_plus, 0.75, 1e-13);
  EXPECT_NEAR(r.waves()[0].speed_minus, -1.3125, 1e-12);
  EXPECT_EQ(r.waves()[1].kind, Wave::Kind::fan);
  EXPECT_NEAR(r.waves()[1].speed_plus, 3.75, 1e-13);
  for (auto [ul, ur] : {std::pair{-1.5, 1.5}, {1.5, -1.5}, {-2.0, 2.0}, {2.0, -2.5}, {-0.5, 2.5}, {0.9, -1.1}})
    check_against_sampling(f, ul, ur);
}

TEST(Riemann, PolynomialSineAndCosineAgainstSampling) {
  // Degree 5 with two inflections (f'' = 20u³ − 6u), sine and cosine across
  // several inflections: envelopes with a shock and fans on both sides.
  const auto quintic = polynomial({0.0, 0.2, 0.0, -1.0, 0.0, 1.0});
  for (auto [ul, ur] : {std::pair{-1.0, 1.0}, {1.0, -1.0}, {-0.3, 1.2}}) check_against_sampling(quintic, ul, ur);
  for (const char* name : {"sine", "cosine"})
    for (auto [ul, ur] : {std::pair{-4.0, 4.0}, {5.0, -2.0}, {0.3, 2.9}}) check_against_sampling(flux(name), ul, ur);
}

}  // namespace
}  // namespace sphconv::reference
