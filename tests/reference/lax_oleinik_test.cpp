// Lax–Oleinik: equals characteristics before breaking (an independent Newton
// solve of u = u0(x − u t)), conserves the mean after, puts the shock where
// symmetry says, and equals the Riemann engine on Riemann data.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

// u0 = 1/2 + sin(πx), Burgers, periodic [−1, 1] (the public case).
Problem sine_problem() {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"sine", {{"offset", 0.5}, {"period", 2.0}}};
  p.domain = {"interval", {{"lo", std::vector<double>{-1.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  return p;
}

// The classical solution before breaking, by Newton on g(u) = u − u0(x − ut)
// (g' = 1 + t u0' > 0 for t < 1/π).
double characteristics(double x, double t) {
  double u = 0.5;
  for (int k = 0; k < 100; ++k) {
    const double y = x - u * t;
    const double g = u - 0.5 - std::sin(pi * y);
    const double dg = 1 + t * pi * std::cos(pi * y);
    u -= g / dg;
    if (std::abs(g) < 1e-16) break;
  }
  return u;
}

TEST(LaxOleinik, EqualsCharacteristicsBeforeBreaking) {
  auto u = make_exact<1>({"lax-oleinik", {}}, sine_problem());
  const double t = 0.5 / pi;
  for (int i = 0; i <= 40; ++i) {
    const double x = -1 + 2.0 * i / 40;
    EXPECT_NEAR((*u)({x}, t), characteristics(x, t), 1e-13) << x;
  }
  EXPECT_TRUE(u->breaks({0.0}, 0, -1.0, 1.0, t).empty());
}

TEST(LaxOleinik, ShockAfterBreakingWhereSymmetryPutsIt) {
  auto u = make_exact<1>({"lax-oleinik", {}}, sine_problem());
  const double t = 1.5 / pi;
  // In the frame moving at 1/2 the data is sin(πx), whose shock stays at
  // x = 1 (mod 2): x_s = −1 + t/2 on [−1, 1].
  const double xs = -1 + 0.5 * t;
  const auto b = u->breaks({0.0}, 0, -1.0, 1.0, t);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0], xs, 1e-13);
  // The two states are symmetric about 1/2 (Rankine–Hugoniot speed 1/2) and
  // the jump is a decreasing one (Lax's entropy condition).
  const double ul = (*u)({xs - 1e-9}, t), ur = (*u)({xs + 1e-9}, t);
  EXPECT_NEAR(0.5 * (ul + ur), 0.5, 1e-8);  // 1e-9 offsets times |u_x| ≈ 2
  EXPECT_GT(ul - ur, 1.0);
  // Away from the shock, characteristics still hold where they do not cross:
  // u = u0(x − ut) at the foot the minimiser picks.
  for (double x : {-0.3, 0.0, 0.4, 0.9}) {
    const double v = (*u)({x}, t);
    EXPECT_NEAR(v, 0.5 + std::sin(pi * (x - v * t)), 1e-13) << x;
  }
}

TEST(LaxOleinik, ConservesTheMean) {
  auto u = make_exact<1>({"lax-oleinik", {}}, sine_problem());
  for (double t : {0.5 / pi, 1.5 / pi, 3.0 / pi})
    EXPECT_NEAR(cell_integral<1>(*u, {{-1.0}, {1.0}}, t), 1.0, 1e-12) << t;
  // and over a window that straddles the periodic seam and the shock
  const double t = 1.5 / pi;
  EXPECT_NEAR(cell_integral<1>(*u, {{-1.5}, {0.5}}, t), 1.0, 1e-12);
}

TEST(LaxOleinik, EqualsTheRiemannEngineOnBurgersRiemannData) {
  for (auto [ul, ur] : {std::pair{1.0, 0.0}, {0.0, 1.0}, {-1.0, 1.0}, {2.0, -1.0}, {-0.5, -2.0}}) {
    Problem p;
    p.flux = {"burgers", {}};
    p.initial = {"riemann", {{"u_left", ul}, {"u_right", ur}, {"position", 0.2}}};
    auto lo = make_exact<1>({"lax-oleinik", {}}, p);
    auto rs = make_exact<1>({"riemann", {}}, p);
    const double t = 0.7;
    for (int i = 0; i <= 60; ++i) {
      const double x = -2.5 + 5.0 * i / 60;
      EXPECT_NEAR((*lo)({x}, t), (*rs)({x}, t), 1e-13) << ul << "|" << ur << " x=" << x;
    }
    const auto bl = lo->breaks({0.0}, 0, -3.0, 3.0, t);
    const auto br = rs->breaks({0.0}, 0, -3.0, 3.0, t);
    ASSERT_EQ(bl.size(), br.size()) << ul << "|" << ur;
    for (std::size_t k = 0; k < bl.size(); ++k) EXPECT_NEAR(bl[k], br[k], 1e-13);
  }
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// Burgers on a periodic square wave (0 | 1 on [1/4, 3/4)): a fan from 1/4 and
// a shock from 3/4 at speed 1/2; the fan's head (speed 1) meets the shock at
// t = 1, x = 5/4, where the next period's fan starts; from then on the shock
// x_s = 3/4 + t/2 separates u = (x − 1/4 − k)/t sawteeth (ODE
// ẋ_s = (u− + u+)/2 with u∓ = (x_s − 1/4)/t, (x_s − 5/4)/t).
TEST(LaxOleinik, SquareWaveShockMeetsFan) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"square", {{"start", 0.25}, {"end", 0.75}}};
  p.domain = {"interval", {{"lo", std::vector<double>{0.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  auto u = make_exact<1>({"lax-oleinik", {}}, p);
  // Before the interaction (t = 0.5): fan on (1/4, 3/4), shock at 1.
  for (double x : {0.3, 0.5, 0.74}) EXPECT_NEAR((*u)({x}, 0.5), (x - 0.25) / 0.5, 1e-14);
  EXPECT_EQ((*u)({0.9}, 0.5), 1.0);
  EXPECT_EQ((*u)({0.1}, 0.5), 0.0);
  // After (t = 2): the shock at 3/4 + 1 ≡ 3/4.
  const double t = 2.0;
  // On [0, 1): (x + 3/4)/t left of the shock, (x − 1/4)/t right of it.
  for (double x : {0.0, 0.3, 0.7, 0.8, 0.95}) {
    const double expect = x < 0.75 ? (x + 0.75) / t : (x - 0.25) / t;
    EXPECT_NEAR((*u)({x}, t), expect, 1e-13) << x;
  }
  EXPECT_NEAR((*u)({-0.2}, t), (*u)({0.8}, t), 1e-15);  // periodic
  const auto b = u->breaks({0.0}, 0, 0.0, 1.0, t);
  ASSERT_FALSE(b.empty());
  bool found = false;
  for (double v : b) found = found || std::abs(v - 0.75) < 1e-13;
  EXPECT_TRUE(found);
  EXPECT_NEAR(cell_integral<1>(*u, {{0.0}, {1.0}}, t), 0.5, 1e-13);  // the mean
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// The plane-wave reduction and the reflection used for c = w·V < 0, each
// checked against a 1D problem built independently.
TEST(LaxOleinik, PlaneWaveAndReflection) {
  Problem one = sine_problem();
  one.velocity = {2.0};  // w·V of the 2D problem below
  auto u1 = make_exact<1>({"lax-oleinik", {}}, one);
  Problem two = one;
  two.velocity = {1.0, 1.0};
  two.initial = {"sine", {{"offset", 0.5}, {"period", std::vector<double>{2.0, 2.0}},
                          {"wavenumber", std::vector<double>{1.0, 1.0}}}};
  two.domain = {"box", {{"lo", std::vector<double>{-1, -1}}, {"hi", std::vector<double>{1, 1}}}};
  auto u2 = make_exact<2>({"lax-oleinik", {}}, two);
  // ξ = (x + y)/2 carries period 1 in the 2D data; in 1D ξ = x/2.  So u2 at
  // (x, y) equals u1 at x + y.
  const double t = 0.75 / pi;  // after breaking for speed 2
  for (auto [x, y] : {std::pair{0.1, 0.2}, {-0.4, 0.9}, {0.7, -0.3}})
    EXPECT_NEAR((*u2)({x, y}, t), (*u1)({x + y}, t), 1e-13);
  // Reflection: V = −1 with u0 = ½ + sin(πx) equals V = +1 with
  // u0 = ½ − sin(πx), mirrored.
  Problem neg = sine_problem();
  neg.velocity = {-1.0};
  Problem mir = sine_problem();
  mir.initial = {"sine", {{"offset", 0.5}, {"period", 2.0}, {"amplitude", -1.0}}};
  auto un = make_exact<1>({"lax-oleinik", {}}, neg);
  auto um = make_exact<1>({"lax-oleinik", {}}, mir);
  for (double x : {-0.9, -0.3, 0.2, 0.8})
    EXPECT_NEAR((*un)({x}, 1.5 / pi), (*um)({-x}, 1.5 / pi), 1e-13) << x;
  const auto bn = un->breaks({0.0}, 0, -1.0, 1.0, 1.5 / pi);
  const auto bm = um->breaks({0.0}, 0, -1.0, 1.0, 1.5 / pi);
  ASSERT_EQ(bn.size(), 1u);
  ASSERT_EQ(bm.size(), 1u);
  EXPECT_NEAR(bn[0], -bm[0], 1e-13);
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// A narrow Gaussian on the line (data without closed-form bounds): before
// breaking (t < t_b = 1/max(−u0') = w √(e/2) / A) it equals characteristics,
// solved here by bisection on u = u0(x − u t) (monotone in u for t < t_b).
TEST(LaxOleinik, NarrowGaussianOnTheLine) {
  const double A = 1.0, w = 0.05, tb = w * std::sqrt(std::exp(1.0) / 2) / A;
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"gaussian", {{"width", w}, {"amplitude", A}}};
  auto u = make_exact<1>({"lax-oleinik", {}}, p);
  const double t = 0.8 * tb;
  for (double x : {-0.05, 0.0, 0.02, 0.04, 0.06, 0.1}) {
    double lo = 0.0, hi = 1.0;  // g(u) = u − u0(x − ut) increases in u
    for (int k = 0; k < 200; ++k) {
      const double m = 0.5 * (lo + hi), y = x - m * t;
      (m - A * std::exp(-y * y / (w * w)) > 0 ? hi : lo) = m;
    }
    EXPECT_NEAR((*u)({x}, t), 0.5 * (lo + hi), 1e-13) << x;
  }
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// Two Burgers shocks merging: 2 | 1 | 0 with jumps at 0 and 1/2.  Speeds 3/2
// and 1/2 meet at t = 1/2, x = 3/4; the merged shock 2 | 0 moves at speed 1.
TEST(LaxOleinik, ShocksMerge) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"piecewise-constant", {{"points", std::vector<double>{0.0, 0.5}},
                                      {"values", std::vector<double>{2.0, 1.0, 0.0}}}};
  auto u = make_exact<1>({"lax-oleinik", {}}, p);
  const auto b0 = u->breaks({0.0}, 0, -1.0, 3.0, 0.25);
  ASSERT_EQ(b0.size(), 2u);
  EXPECT_NEAR(b0[0], 0.375, 1e-13);
  EXPECT_NEAR(b0[1], 0.625, 1e-13);
  const auto b1 = u->breaks({0.0}, 0, -1.0, 3.0, 1.0);
  ASSERT_EQ(b1.size(), 1u);
  EXPECT_NEAR(b1[0], 1.25, 1e-13);
  EXPECT_EQ((*u)({1.2}, 1.0), 2.0);
  EXPECT_EQ((*u)({1.3}, 1.0), 0.0);
  // Conservation on [−1, 3]: the initial mass 2·1 + 1·½ plus the inflow
  // f(2)·t = 2 at x = −1 (no wave reaches either end by t = 1).
  EXPECT_NEAR(cell_integral<1>(*u, {{-1.0}, {3.0}}, 1.0), 2.5 + 2.0, 1e-13);
}

// Lax–Oleinik for the new fluxes where they are convex on the data's range:
// u³ − 3u on [0.5, 2] (f'' = 6u > 0) and sin u on [−3, −0.2] (f'' = −sin u > 0)
// equal the Riemann engine on Riemann data.
TEST(LaxOleinik, EqualsTheRiemannEngineForConvexPolynomialAndSine) {
  const Spec cubic{"polynomial", {{"coefficients", std::vector<double>{0.0, -3.0, 0.0, 1.0}}}};
  for (auto [flux, ul, ur] : {std::tuple{cubic, 0.5, 2.0}, {cubic, 2.0, 0.5}, {Spec{"sine", {}}, -3.0, -0.2},
                              {Spec{"sine", {}}, -0.2, -3.0}}) {
    Problem p;
    p.flux = flux;
    p.initial = {"riemann", {{"u_left", ul}, {"u_right", ur}, {"position", 0.1}}};
    auto lo = make_exact<1>({"lax-oleinik", {}}, p);
    auto rs = make_exact<1>({"riemann", {}}, p);
    const double t = 0.3;
    for (int i = 0; i <= 60; ++i) {
      const double x = -3.0 + 6.0 * i / 60;
      EXPECT_NEAR((*lo)({x}, t), (*rs)({x}, t), 1e-12) << flux.kind << " " << ul << "|" << ur << " x=" << x;
    }
  }
}

// Refused where f is not strictly convex on the data's range, with the
// [model] flux named — also where f'' < 0 only on a stretch narrower than the
// 1/64 of the range that sampling f'' would see: f'' = (u − a)² − η² with
// a = 1/2 + 1/128 (half-way between samples of [0, 1]) and η = 10⁻³.
TEST(LaxOleinik, RefusesAPolynomialNotConvexOnTheData) {
  const double a = 0.5 + 1.0 / 128, eta = 1e-3;
  // f = u⁴/12 − a u³/3 + (a² − η²) u²/2
  const std::vector<double> dip{0.0, 0.0, 0.5 * (a * a - eta * eta), -a / 3, 1.0 / 12};
  for (auto [c, ul, ur] : {std::tuple{std::vector<double>{0.0, -3.0, 0.0, 1.0}, -1.5, 1.5}, {dip, 0.0, 1.0}}) {
    Problem p;
    p.flux = {"polynomial", {{"coefficients", c}}};
    p.initial = {"riemann", {{"u_left", ul}, {"u_right", ur}, {"position", 0.0}}};
    try {
      make_exact<1>({"lax-oleinik", {}}, p);
      ADD_FAILURE() << "accepted a flux that is not convex on [" << ul << ", " << ur << "]";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key(), "flux");
    }
  }
  // The same dip outside the data's range is no obstacle.
  Problem p;
  p.flux = {"polynomial", {{"coefficients", dip}}};
  p.initial = {"riemann", {{"u_left", 0.6}, {"u_right", 1.0}, {"position", 0.0}}};
  EXPECT_NO_THROW(make_exact<1>({"lax-oleinik", {}}, p));
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// On a ball (cells cut by the sphere integrate solutions smooth in each
// cell) the kind is refused when t_end is past the first shock, and only
// there.  u0 = ½ + sin(2π ξ), ξ = (x + y)/2, Burgers with V = ±(1, 0.5, 0):
// the plane wave's flux is c f with c = w·V = ±0.75, so the data break at
// t_b = 1/(|c| max|u0'|) = 1/(1.5 π) on either side of the reflection.
TEST(LaxOleinik, OnABallRefusesAT_endPastTheFirstShock) {
  const double t_b = 1 / (1.5 * pi);
  for (double s : {1.0, -1.0}) {
    Problem p;
    p.flux = {"burgers", {}};
    p.velocity = {s, 0.5 * s, 0.0};
    p.initial = {"sine", {{"offset", 0.5}, {"wavenumber", std::vector<double>{1.0, 1.0, 0.0}},
                          {"period", std::vector<double>{2.0, 2.0, 2.0}}}};
    p.domain = {"ball", {{"center", std::vector<double>{0, 0, 0}}, {"radius", 1.0}}};
    p.t_end = 0.99 * t_b;
    EXPECT_NO_THROW(make_exact<3>({"lax-oleinik", {}}, p)) << s;
    p.t_end = 1.01 * t_b;
    try {
      make_exact<3>({"lax-oleinik", {}}, p);
      ADD_FAILURE() << "accepted t_end past the first shock on a ball, V = " << s << " (1, 0.5, 0)";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key(), "kind");
    }
    p.domain = {"box", {{"lo", std::vector<double>{-1, -1, -1}}, {"hi", std::vector<double>{1, 1, 1}}}};
    EXPECT_NO_THROW(make_exact<3>({"lax-oleinik", {}}, p)) << s;
  }
}

}  // namespace
}  // namespace sphconv::reference
