// The rotating frame's exact kinds, checked without their closed forms: the
// displacement X(t) by RK4 of X' = Σ_j R(ω_j t) V_j⁰, the Burgers plane wave
// by the PDE residual u_t + Σ_j V_j(t)·∇ f(u) (central differences), the
// Riemann plane wave against the Riemann solution at τ = ∫c by Simpson's
// rule, and the sign changes of c against dense sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference/catalogue.hpp"
#include "reference/rotating_frame.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

Problem::Term rotating(const std::string& flux, double omega, std::vector<double> v0) {
  return {{flux, {}}, {}, {"rotating", {{"omega", omega}, {"velocity", std::move(v0)}}}};
}
Problem::Term constant(const std::string& flux, std::vector<double> v) { return {{flux, {}}, std::move(v), {"", {}}}; }

Point<2> R(double a, Point<2> v) { return {std::cos(a) * v[0] - std::sin(a) * v[1], std::sin(a) * v[0] + std::cos(a) * v[1]}; }

TEST(RotatingFrame, TranslationFollowsTheIntegratedVelocity) {
  Problem p;
  p.terms = {rotating("linear", 2.0, {1.0, 0.0}), rotating("linear", -0.7, {0.3, 0.5}), constant("linear", {0.2, -0.1})};
  p.initial = {"gaussian", {{"center", std::vector<double>{0.1, 0.2}}, {"width", 0.3}}};
  p.domain = {"box", {{"lo", std::vector<double>{-2, -2}}, {"hi", std::vector<double>{2, 2}}}};
  auto u = make_exact<2>({"rotating-translation", {}}, p);
  const auto V = [](double t) {
    const auto a = R(2.0 * t, {1.0, 0.0}), b = R(-0.7 * t, {0.3, 0.5});
    return Point<2>{a[0] + b[0] + 0.2, a[1] + b[1] - 0.1};
  };
  const double T = 1.3;
  const int n = 2000;
  const double dt = T / n;
  Point<2> X{0, 0};
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const auto k1 = V(t), k2 = V(t + dt / 2), k4 = V(t + dt);
    for (int i = 0; i < 2; ++i) X[i] += dt / 6 * (k1[i] + 4 * k2[i] + k4[i]);
  }
  auto u0 = make_initial<2>(p.initial);
  for (Point<2> x : {Point<2>{0.0, 0.0}, {0.5, 0.7}, {-0.3, 1.1}})
    EXPECT_NEAR((*u)(x, T), (*u0)({x[0] - X[0], x[1] - X[1]}, 0.0), 1e-11);
  // A nonlinear term is refused.
  p.terms[1].flux.kind = "burgers";
  EXPECT_THROW(make_exact<2>({"rotating-translation", {}}, p), ParameterError);
}

Problem burgers_frame(double omega, Spec initial) {
  Problem p;
  p.terms = {rotating("burgers", omega, {1.0, 0.0}), rotating("burgers", omega, {0.0, 1.0})};
  p.initial = std::move(initial);
  p.domain = {"box", {{"lo", std::vector<double>{0, 0}}, {"hi", std::vector<double>{1, 1}}}};
  return p;
}

// Smooth Burgers plane wave (sine along w = (1, 0), before its shock):
// c(t) = cos ωt − sin ωt > 0 for ωt < π/4.
TEST(RotatingFrame, BurgersPlaneWaveSolvesThePde) {
  const double omega = 1.0;
  auto p = burgers_frame(omega, {"sine", {{"amplitude", 0.1}, {"offset", 0.0}}});
  auto u = make_exact<2>({"rotating-plane-wave", {}}, p);
  const double d = 1e-5;
  for (double t : {0.2, 0.6})
    for (Point<2> x : {Point<2>{0.13, 0.4}, {0.55, 0.2}, {0.8, 0.9}}) {
      const double ut = ((*u)(x, t + d) - (*u)(x, t - d)) / (2 * d);
      double div = 0.0;
      for (int j = 0; j < 2; ++j) {
        const Point<2> v = R(omega * t, j == 0 ? Point<2>{1, 0} : Point<2>{0, 1});
        for (int i = 0; i < 2; ++i) {
          Point<2> a = x, b = x;
          a[i] -= d, b[i] += d;
          const double fa = (*u)(a, t), fb = (*u)(b, t);
          div += v[i] * (fb * fb - fa * fa) / 2 / (2 * d);
        }
      }
      EXPECT_NEAR(ut + div, 0.0, 1e-7) << t;
      EXPECT_GT(std::abs(ut), 1e-3);  // the wave does move
    }
}

TEST(RotatingFrame, RiemannPlaneWaveIsTheRiemannSolutionAtTheIntegratedSpeed) {
  const double omega = 0.5;
  const Spec riemann{"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"normal", std::vector<double>{1.0, 0.0}}, {"position", 0.3}}};
  auto p = burgers_frame(omega, riemann);
  auto u = make_exact<2>({"rotating-plane-wave", {}}, p);
  // c(t) = w·(R e_0 + R e_1) = cos ωt − sin ωt; τ by Simpson.
  const double t = 1.2;
  const int n = 1000;
  double tau = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto c = [&](double s) { return std::cos(omega * s) - std::sin(omega * s); };
    const double a = k * t / n, b = (k + 1) * t / n;
    tau += (b - a) / 6 * (c(a) + 4 * c((a + b) / 2) + c(b));
  }
  Problem one;
  one.flux = {"burgers", {}};
  one.velocity = {1.0, 0.0};
  one.initial = riemann;
  auto v = make_exact<2>({"riemann", {}}, one);
  for (double x : {0.2, 0.5, 0.65, 0.8, 0.9}) EXPECT_NEAR((*u)({x, 0.3}, t), (*v)({x, 0.7}, tau), 1e-12) << x;
  // ωt = π/4 at t = π/2: a t_end past it is refused, and evaluating past it throws.
  p.t_end = 1.6;
  EXPECT_THROW(make_exact<2>({"rotating-plane-wave", {}}, p), ParameterError);
  EXPECT_THROW((*u)({0.5, 0.5}, 1.6), std::domain_error);
  // Linear f: any sign of c.
  p.terms = {rotating("linear", omega, {1.0, 0.0}), rotating("linear", omega, {0.0, 1.0})};
  EXPECT_NO_THROW(make_exact<2>({"rotating-plane-wave", {}}, p));
  // Two frequencies, or two fluxes: refused.
  p.terms = {rotating("burgers", omega, {1.0, 0.0}), rotating("burgers", 2 * omega, {0.0, 1.0})};
  p.t_end = 0.1;
  EXPECT_THROW(make_exact<2>({"rotating-plane-wave", {}}, p), ParameterError);
  p.terms = {rotating("burgers", omega, {1.0, 0.0}), rotating("cubic", omega, {0.0, 1.0})};
  EXPECT_THROW(make_exact<2>({"rotating-plane-wave", {}}, p), ParameterError);
}

TEST(RotatingFrame, FirstSignChangeMatchesDenseSampling) {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int finite = 0;
  for (int k = 0; k < 300; ++k) {
    const double a = U(g), p = U(g), q = U(g), omega = 3 * U(g);
    const auto [first, sigma] = first_sign_change(a, p, q, omega);
    const auto c = [&](double t) { return a + p * std::cos(omega * t) + q * std::sin(omega * t); };
    // Sample [0, 10]: the first sample of the sign opposite to σ.
    const int n = 200000;
    double seen = std::numeric_limits<double>::infinity();
    for (int i = 1; i <= n; ++i) {
      const double t = 10.0 * i / n;
      if (c(t) * sigma < 0) {
        seen = t;
        break;
      }
    }
    if (first <= 10.0 - 1e-3) {
      ++finite;
      EXPECT_NEAR(seen, first, 10.0 / n + 1e-12) << a << " " << p << " " << q << " " << omega;
    } else if (first > 10.0 + 1e-3) {
      EXPECT_TRUE(std::isinf(seen)) << a << " " << p << " " << q << " " << omega;
    }
    EXPECT_GT(c(1e-9) * sigma, -1e-12);
  }
  EXPECT_GT(finite, 50);
  EXPECT_EQ(first_sign_change(0.0, 1.0, 0.0, 1.0).first, pi / 2);
}

}  // namespace
}  // namespace sphconv::reference
