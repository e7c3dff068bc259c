// Exact kinds radial-linear (V = s (x − c)) and radial (V = s (x − c)/|x − c|),
// checked independently of their closed forms: the PDE residual u_t + div(V f(u)) by central differences,
// the characteristics integrated backwards by RK4 (to the wall or to t = 0),
// and mass balance d/dt ∫_Ω u = −∫_∂Ω b V·n = −s d |Ω| b for inflow (the
// total through reference/'s cell quadrature, which must split at the
// front where the wall's characteristics meet those of u0); for radial, the
// residual and the mass still inside: ∫_{B(c, R)} u(t) = ∫_{B(c, R − st)} u0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference/catalogue.hpp"
#include "reference/polar.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

Problem radial_problem(int dim, double scale, std::vector<double> center, Spec initial, Spec domain,
                       const std::string& flux = "linear") {
  Problem p;
  p.flux = {flux, {}};
  p.velocity_field = {"radial-linear", {{"center", std::move(center)}, {"scale", scale}}};
  p.initial = std::move(initial);
  p.domain = std::move(domain);
  (void)dim;
  return p;
}

Spec unit_disc() { return {"disc", {{"center", std::vector<double>{0, 0}}, {"radius", 1.0}}}; }
Spec gaussian2(double base) {
  return {"gaussian", {{"center", std::vector<double>{0.2, -0.1}}, {"width", 0.4}, {"base", base}}};
}

// u_t + div(s (x − c) u) at (x, t) by central differences of step d.
double residual2(const Field<2>& u, double s, Point<2> c, Point<2> x, double t, double d) {
  const auto F = [&](Point<2> y, int i) { return s * (y[i] - c[i]) * u(y, t); };
  const double ut = (u(x, t + d) - u(x, t - d)) / (2 * d);
  double div = 0.0;
  for (int i = 0; i < 2; ++i) {
    Point<2> a = x, b = x;
    a[i] -= d, b[i] += d;
    div += (F(b, i) - F(a, i)) / (2 * d);
  }
  return ut + div;
}

TEST(RadialLinear, OutflowSolvesThePde) {
  for (double s : {1.0, 0.5}) {
    const Point<2> c{0.1, -0.2};
    auto u = make_exact<2>({"radial-linear", {}}, radial_problem(2, s, {c[0], c[1]}, gaussian2(0.3), unit_disc()));
    std::mt19937 g(3);
    std::uniform_real_distribution<double> U(-0.7, 0.7);
    for (int k = 0; k < 50; ++k) {
      const Point<2> x{U(g), U(g)};
      // Each term is O(1); second-order differences of step 1e-4 leave ~1e-7.
      EXPECT_NEAR(residual2(*u, s, c, x, 0.4, 1e-4), 0.0, 1e-6) << x[0] << " " << x[1];
    }
  }
}

// Backwards along dy/dt = s (y − c) from (x, t) by RK4: the value at the
// foot (u0 at t = 0 or b at the wall), carried forward by du/dt = −s d u.
double characteristic(double s, Point<2> c, double R, Point<2> x, double t, double b, const Field<2>& u0) {
  const int n = 20000;
  const double dt = t / n;
  Point<2> y = x;
  const auto f = [&](const Point<2>& z) { return Point<2>{s * (z[0] - c[0]), s * (z[1] - c[1])}; };
  for (int k = 0; k < n; ++k) {
    auto step = [&](const Point<2>& z, const Point<2>& v, double a) { return Point<2>{z[0] + a * v[0], z[1] + a * v[1]}; };
    const auto k1 = f(y), k2 = f(step(y, k1, -dt / 2)), k3 = f(step(y, k2, -dt / 2)), k4 = f(step(y, k3, -dt));
    Point<2> z;
    for (int i = 0; i < 2; ++i) z[i] = y[i] - dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const double r0 = std::hypot(y[0], y[1]), r1 = std::hypot(z[0], z[1]);
    if (r1 >= R) {  // left through the wall (the disc about 0) within this step
      const double back = k * dt + dt * (R - r0) / (r1 - r0);  // time elapsed backwards at the wall
      return b * std::exp(-s * 2 * back);
    }
    y = z;
  }
  return u0(y, 0.0) * std::exp(-s * 2 * t);
}

TEST(RadialLinear, InflowFollowsTheCharacteristicsFromTheWall) {
  const double s = -1.0, b = 0.7, t = 0.5;
  const Point<2> c{0.2, 0.1};
  const auto problem = radial_problem(2, s, {c[0], c[1]}, gaussian2(0.3), unit_disc());
  Problem with_b = problem;
  with_b.boundary = {"constant", {{"value", b}}};
  auto u = make_exact<2>({"radial-linear", {}}, with_b);
  auto u0 = make_initial<2>(problem.initial);
  std::mt19937 g(5);
  std::uniform_real_distribution<double> U(-0.99, 0.99);
  int from_wall = 0;
  for (int k = 0; k < 60; ++k) {
    const Point<2> x{U(g), U(g) * 0.7};
    if (std::hypot(x[0], x[1]) >= 0.99) continue;
    const double e = characteristic(s, c, 1.0, x, t, b, *u0);
    // The wall crossing is interpolated linearly within a step: O(dt²) in time.
    EXPECT_NEAR((*u)(x, t), e, 1e-6) << x[0] << " " << x[1];
    // The foot outside the disc: the datum's region.
    const double k0 = std::exp(-s * t);
    if (std::hypot(c[0] + (x[0] - c[0]) * k0, c[1] + (x[1] - c[1]) * k0) > 1.0) ++from_wall;
  }
  EXPECT_GT(from_wall, 10);  // both regions were sampled
  // The datum is attained on the wall.
  for (double th : {0.0, 1.0, 2.5, 4.0}) EXPECT_NEAR((*u)({std::cos(th), std::sin(th)}, t), b, 1e-12);
  // Inflow needs a datum.
  EXPECT_THROW(make_exact<2>({"radial-linear", {}}, problem), ParameterError);
}

// ∫_Ω u(t) over polar cells about the disc's centre (the front, a circle
// about c + (0 − c) e^{st}, crosses their arcs and rays) against
// M(0) − s d |Ω| b t.
TEST(RadialLinear, InflowMassBalanceThroughPolarCells) {
  const double s = -1.0, b = 0.7;
  auto problem = radial_problem(2, s, {0.2, 0.1}, gaussian2(0.3), unit_disc());
  problem.boundary = {"constant", {{"value", b}}};
  auto u = make_exact<2>({"radial-linear", {}}, problem);
  const auto total = [&](double t) {
    double m = 0.0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 12; ++j) {
        PolarCell cell{{0.0, 0.0}, i / 8.0, (i + 1) / 8.0, 2 * pi * j / 12, 2 * pi * (j + 1) / 12};
        m += cell_integral_polar(*u, cell, t);
      }
    return m;
  };
  const double m0 = total(0.0);
  for (double t : {0.3, 0.8}) EXPECT_NEAR(total(t), m0 - s * 2 * pi * b * t, 1e-9) << t;
}

// 1D: the interval [0, 1] about c = 0.3, box cells split at the two front points.
TEST(RadialLinear, InflowMassBalanceOnAnInterval) {
  const double s = -2.0, b = -0.4;
  Problem p = radial_problem(1, s, {0.3}, {"gaussian", {{"center", std::vector<double>{0.5}}, {"width", 0.2}}},
                             {"interval", {{"lo", std::vector<double>{0}}, {"hi", std::vector<double>{1}}}});
  p.boundary = {"constant", {{"value", b}}};
  auto u = make_exact<1>({"radial-linear", {}}, p);
  const auto total = [&](double t) {
    double m = 0.0;
    for (int i = 0; i < 7; ++i) m += cell_integral<1>(*u, Box<1>{{i / 7.0}, {(i + 1) / 7.0}}, t);
    return m;
  };
  const double m0 = total(0.0);
  for (double t : {0.1, 0.6}) EXPECT_NEAR(total(t), m0 - s * b * t, 1e-10) << t;
}

// Burgers, constant data, outflow: u' = −s d u²/2 by RK4, and the lost datum's range.
TEST(RadialLinear, BurgersConstantDecays) {
  const double s = 1.0, u0 = 0.8;
  for (int dim : {1, 2}) {
    Spec dom = dim == 1 ? Spec{"interval", {{"lo", std::vector<double>{-1}}, {"hi", std::vector<double>{1}}}} : unit_disc();
    Problem p = radial_problem(dim, s, std::vector<double>(dim, 0.0), {"constant", {{"value", u0}}}, dom, "burgers");
    double v = u0;
    const int n = 1000;
    const double T = 1.5, dt = T / n;
    const auto f = [&](double w) { return -s * dim * w * w / 2; };
    for (int k = 0; k < n; ++k) {
      const double k1 = f(v), k2 = f(v + dt / 2 * k1), k3 = f(v + dt / 2 * k2), k4 = f(v + dt * k3);
      v += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if (dim == 1) {
      auto u = make_exact<1>({"radial-linear", {}}, p);
      EXPECT_NEAR((*u)({0.4}, T), v, 1e-12);
    } else {
      auto u = make_exact<2>({"radial-linear", {}}, p);
      EXPECT_NEAR((*u)({0.4, -0.3}, T), v, 1e-12);
    }
  }
  // b = −0.3 stays lost while |u(t)| >= 0.3: u = 0.8/(1 + 0.8 t) in 2D, t <= 25/12.
  Problem p = radial_problem(2, s, {0.0, 0.0}, {"constant", {{"value", u0}}}, unit_disc(), "burgers");
  p.boundary = {"constant", {{"value", -0.3}}};
  p.t_end = 2.0;
  auto u = make_exact<2>({"radial-linear", {}}, p);
  EXPECT_NEAR((*u)({0.0, 0.0}, 2.0), 0.8 / 2.6, 1e-15);
  EXPECT_THROW((*u)({0.0, 0.0}, 2.1), std::domain_error);
  p.t_end = 2.1;
  EXPECT_THROW(make_exact<2>({"radial-linear", {}}, p), ParameterError);
  // s u0 < 0: inflow, u not constant in space: refused.
  Problem q = radial_problem(2, -1.0, {0.0, 0.0}, {"constant", {{"value", u0}}}, unit_disc(), "burgers");
  EXPECT_THROW(make_exact<2>({"radial-linear", {}}, q), ParameterError);
}

Problem unit_radial(double scale, std::vector<double> center) {
  Problem p = radial_problem(2, scale, std::move(center), gaussian2(0.3), unit_disc());
  p.velocity_field.kind = "radial";
  return p;
}

TEST(Radial, OutflowSolvesThePdeAndEmptiesTheCentre) {
  const double s = 0.8, t = 0.3;
  const Point<2> c{0.1, -0.2};
  auto u = make_exact<2>({"radial", {}}, unit_radial(s, {c[0], c[1]}));
  // u_t + div(s x̂ u) by central differences, away from c and the kink r = s t.
  const auto F = [&](Point<2> y, int i, double tt) {
    const double r = std::hypot(y[0] - c[0], y[1] - c[1]);
    return s * (y[i] - c[i]) / r * (*u)(y, tt);
  };
  std::mt19937 g(9);
  std::uniform_real_distribution<double> U(-0.7, 0.7);
  int outside = 0;
  for (int k = 0; k < 80; ++k) {
    const Point<2> x{U(g), U(g)};
    const double r = std::hypot(x[0] - c[0], x[1] - c[1]);
    if (std::abs(r - s * t) < 0.02) continue;
    const double d = 1e-5;
    double res = ((*u)(x, t + d) - (*u)(x, t - d)) / (2 * d);
    for (int i = 0; i < 2; ++i) {
      Point<2> a = x, b = x;
      a[i] -= d, b[i] += d;
      res += (F(b, i, t) - F(a, i, t)) / (2 * d);
    }
    EXPECT_NEAR(res, 0.0, 1e-5) << x[0] << " " << x[1];
    if (r < s * t) EXPECT_EQ((*u)(x, t), 0.0);
    else ++outside;
  }
  EXPECT_GT(outside, 40);
  // Inflow (s < 0) and discontinuous data are refused.
  EXPECT_THROW(make_exact<2>({"radial", {}}, unit_radial(-1.0, {0.0, 0.0})), ParameterError);
  Problem q = unit_radial(1.0, {0.0, 0.0});
  q.initial = {"riemann", {{"u_left", 1.0}, {"u_right", 0.0}}};
  EXPECT_THROW(make_exact<2>({"radial", {}}, q), ParameterError);
}

// Along a ray, r u is carried at speed s: the mass inside B(c, R) at t is
// that of u0 inside B(c, R − s t), both through polar cells (at t the kink
// circle r = s t crosses the rings).
TEST(Radial, MassLeftIsTheDataInsideTheShrunkenDisc) {
  const double s = 1.0;
  auto u = make_exact<2>({"radial", {}}, unit_radial(s, {0.0, 0.0}));
  auto u0 = make_initial<2>(gaussian2(0.3));
  const auto mass = [](const Field<2>& f, double R, double t) {
    double m = 0.0;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 10; ++j)
        m += cell_integral_polar(f, PolarCell{{0.0, 0.0}, R * i / 7, R * (i + 1) / 7, 2 * pi * j / 10, 2 * pi * (j + 1) / 10}, t);
    return m;
  };
  for (double t : {0.25, 0.6}) EXPECT_NEAR(mass(*u, 1.0, t), mass(*u0, 1.0 - s * t, 0.0), 1e-10) << t;
  // The kink is listed where it is (a kink costs the adaptive rule time, not
  // accuracy, so the masses above do not see a missing one): along a ray from
  // c at r = s t, on the axis line y = 0.1 at x = ±√((s t)² − 0.01), on the
  // arc of radius 0.5 about (0.5, 0) where it crosses r = s t.
  const double t = 0.4;
  const auto ray = u->line_breaks({0.0, 0.0}, {0.6, 0.8}, 0.0, 1.0, t);
  ASSERT_EQ(ray.size(), 1u);
  EXPECT_NEAR(ray[0], s * t, 1e-15);
  const auto line = u->breaks({0.0, 0.1}, 0, -1.0, 1.0, t);
  ASSERT_EQ(line.size(), 2u);
  EXPECT_NEAR(line[1], std::sqrt(s * t * s * t - 0.01), 1e-15);
  for (double th : u->arc_breaks({0.5, 0.0}, 0.5, -pi, pi, t))
    EXPECT_NEAR(std::hypot(0.5 + 0.5 * std::cos(th), 0.5 * std::sin(th)), s * t, 1e-14);
  EXPECT_EQ(u->arc_breaks({0.5, 0.0}, 0.5, -pi, pi, t).size(), 2u);
}

}  // namespace
}  // namespace sphconv::reference
