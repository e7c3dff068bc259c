// The Riemann engine: closed forms, and on every wave it returns the
// Rankine–Hugoniot relation, Oleinik's chord condition and the tangency of a
// shock to the fan it borders (checked from f directly, not from the engine).
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace sphconv::reference
