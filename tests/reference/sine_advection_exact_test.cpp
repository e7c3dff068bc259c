// Exact kind sine-advection (u_t + (a u)_x = 0, a = A sin 2π(x − lo)/L),
// checked independently of its closed form: the PDE residual by central
// differences, the foot against RK4 on the characteristic ODE, mass kept
// over the period, and the compression factor e^{2πAt/L} at x = lo + L/2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

Problem sine_problem(double A, double lo, double hi, Spec initial, bool periodic = true, double V = 0.0) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {V};
  p.advection = {"sine", {{"amplitude", A}}};
  p.initial = std::move(initial);
  p.domain = {"interval", {{"lo", std::vector<double>{lo}}, {"hi", std::vector<double>{hi}}}};
  p.periodic = periodic;
  return p;
}

Spec offset_sine() { return {"sine", {{"amplitude", 0.5}, {"offset", 1.0}}}; }

// c = V + A sin: V = 0 (pure compression) and |A| < |V| (both signs of V).
TEST(SineAdvection, SolvesThePdeInConservationForm) {
  for (auto [A, V] : {std::pair{0.25, 0.0}, {0.75, 0.0}, {0.75, 1.0}, {-0.5, 0.8}, {0.6, -1.0}}) {
    const double lo = -0.3, L = 1.7;
    auto u = make_exact<1>({"sine-advection", {}}, sine_problem(A, lo, lo + L, offset_sine(), true, V));
    const auto a = [&](double x) { return V + A * std::sin(2 * pi * (x - lo) / L); };
    std::mt19937 g(5);
    std::uniform_real_distribution<double> X(lo, lo + L), T(0.05, 0.6);
    for (int k = 0; k < 60; ++k) {
      const double x = X(g), t = T(g);
      const auto residual = [&](double d) {
        const double ut = ((*u)({x}, t + d) - (*u)({x}, t - d)) / (2 * d);
        const double flux = (a(x + d) * (*u)({x + d}, t) - a(x - d) * (*u)({x - d}, t)) / (2 * d);
        return ut + flux;
      };
      // Richardson: the O(d²) truncation of central differences removed
      // (alone it is up to 1e-5 here, where u is steep near compression).
      const double r = (4 * residual(5e-5) - residual(1e-4)) / 3;
      EXPECT_NEAR(r, 0.0, 1e-8) << "A " << A << " V " << V << " x " << x << " t " << t;
    }
  }
}

// The foot X_0 by RK4 on X' = −a(X) from x back to t = 0, and the Jacobian
// by the same ODE's variation: u(x, t) = u0(X_0) ∂X_0/∂x.
TEST(SineAdvection, EqualsTheCharacteristicsIntegratedBackwards) {
  const double A = 0.75, t = 0.5;
  const Spec gauss{"gaussian", {{"center", std::vector<double>{0.4}}, {"width", 0.2}, {"base", 0.2}}};
  auto u0 = make_initial<1>(gauss);
  for (double V : {0.0, 1.0})
  for (double x : {0.0, 0.1, 0.37, 0.5, 0.62, 0.93}) {
    auto u = make_exact<1>({"sine-advection", {}}, sine_problem(A, 0.0, 1.0, gauss, true, V));
    const auto a = [&](double y) { return V + A * std::sin(2 * pi * y); };
    const auto da = [&](double y) { return 2 * pi * A * std::cos(2 * pi * y); };
    // (X, J) with X' = −a(X), J' = −a'(X) J backwards in time.
    double X = x, J = 1.0;
    const int n = 4000;
    const double h = t / n;
    auto f = [&](double y, double j, double& dy, double& dj) { dy = -a(y), dj = -da(y) * j; };
    for (int i = 0; i < n; ++i) {
      double k1, l1, k2, l2, k3, l3, k4, l4;
      f(X, J, k1, l1);
      f(X + h / 2 * k1, J + h / 2 * l1, k2, l2);
      f(X + h / 2 * k2, J + h / 2 * l2, k3, l3);
      f(X + h * k3, J + h * l3, k4, l4);
      X += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      J += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
    }
    // The foot wrapped into the period (u0 is not periodic: a Gaussian).
    X -= std::floor(X);
    EXPECT_NEAR((*u)({x}, t), (*u0)({X}, 0.0) * J, 1e-11) << "V " << V << " x " << x;
  }
  // At the point of compression J = e^{2πAt}; at x = 0, e^{−2πAt}.
  auto u = make_exact<1>({"sine-advection", {}}, sine_problem(A, 0.0, 1.0, gauss));
  EXPECT_NEAR((*u)({0.5}, t), (*u0)({0.5}, 0.0) * std::exp(2 * pi * A * t), 1e-12);
  EXPECT_NEAR((*u)({0.0}, t), (*u0)({0.0}, 0.0) * std::exp(-2 * pi * A * t), 1e-14);
}

TEST(SineAdvection, KeepsTheMassOfThePeriod) {
  for (double V : {0.0, 1.0}) {
  auto u = make_exact<1>({"sine-advection", {}}, sine_problem(0.75, 0.0, 1.0, offset_sine(), true, V));
  double m0 = 0.0, m = 0.0;
  for (int i = 0; i < 50; ++i) {
    const Box<1> c{{i / 50.0}, {(i + 1) / 50.0}};
    m0 += cell_integral(*u, c, 0.0);
    m += cell_integral(*u, c, 0.5);
  }
  EXPECT_NEAR(m0, 1.0, 1e-14);
  EXPECT_NEAR(m, 1.0, 1e-13) << "V " << V;
  }
}

TEST(SineAdvection, RefusesWhatItDoesNotSolve) {
  const auto expect_key = [](Problem p, const std::string& key) {
    try {
      (void)make_exact<1>({"sine-advection", {}}, p);
      ADD_FAILURE() << "accepted; expected a refusal of " << key;
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  Problem p = sine_problem(0.5, 0.0, 1.0, offset_sine());
  p.flux = {"burgers", {}};
  expect_key(p, "flux");
  expect_key(sine_problem(0.5, 0.0, 1.0, offset_sine(), false), "periodic");
  expect_key(sine_problem(0.5, 0.0, 1.0, {"square", {}}), "kind");
  p = sine_problem(0.5, 0.0, 1.0, offset_sine());
  p.advection = {"none", {}};
  expect_key(p, "advection");
  expect_key(sine_problem(1.0, 0.0, 1.0, offset_sine(), true, 0.9), "amplitude");  // a stagnation point
}

}  // namespace
}  // namespace sphconv::reference
