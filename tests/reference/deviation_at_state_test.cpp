// ∫_B |c − u|^p when c equals u on a piece of the cell (the normal case of an
// error norm: away from a shock the scheme's value equals the exact constant
// state to the last bit).  The value is the measure of the other states'
// region times the jump^p, in closed form for steps; and the cost, counted in
// field evaluations (deterministic, not timed), stays within a small factor of
// the cost for a generic c.  Before the fix every sample of a piece with
// u ≡ c was taken for a root of u − c and split the piece 16-fold per corner
// line and axis: ~57× the evaluations in 2D, ~1000× in 3D.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/polar.hpp"
#include "reference/quadrature.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

using test_support::Counting;

// The area of {n·x < p} ∩ [lo, hi]² by one Sutherland–Hodgman step and the
// shoelace formula (independent of the quadrature).
double area_below(double nx, double ny, double p, std::array<double, 2> lo,
                  std::array<double, 2> hi) {
  std::vector<std::array<double, 2>> sq = {
      {lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}}, poly;
  auto g = [&](const std::array<double, 2>& q) { return nx * q[0] + ny * q[1] - p; };
  for (std::size_t i = 0; i < sq.size(); ++i) {
    const auto& a = sq[i];
    const auto& b = sq[(i + 1) % sq.size()];
    if (g(a) < 0) poly.push_back(a);
    if ((g(a) < 0) != (g(b) < 0)) {
      const double l = g(a) / (g(a) - g(b));
      poly.push_back({a[0] + l * (b[0] - a[0]), a[1] + l * (b[1] - a[1])});
    }
  }
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  return area;
}

// The oblique Burgers shock of the studies (u_left = 1, u_right = 0, 30°,
// V = (1, 1)): at time t it sits at n·x = x0 + (n·V)(1 + 0)/2 t.
std::unique_ptr<Field<2>> oblique_shock(double ul, double ur, double x0) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0, 1.0};
  p.initial = {"riemann", {{"u_left", ul}, {"u_right", ur}, {"position", x0},
                           {"normal", std::vector<double>{std::cos(pi / 6), std::sin(pi / 6)}}}};
  return make_exact<2>({"riemann", {}}, p);
}

TEST(DeviationAtState, StepIn1DIsTheOtherStatesLengthTimesJumpToP) {
  auto u = make_initial<1>({"riemann", {{"u_left", 1.0}, {"u_right", -0.5},
                                        {"position", 0.3}}});
  for (double p : {1.0, 2.0, 3.0}) {
    const double j = std::pow(1.5, p);
    EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, 1.0, p), 0.7 * j, 1e-14) << p;
    EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, -0.5, p), 0.3 * j, 1e-14) << p;
    // A cell entirely on one state: exactly 0.
    EXPECT_EQ(cell_deviation<1>(*u, {{0.31}, {0.32}}, 0.0, -0.5, p), 0.0) << p;
  }
}

TEST(DeviationAtState, ObliqueBurgersShockIn2D) {
  const double cs = std::cos(pi / 6), sn = std::sin(pi / 6), t = 0.3, x0 = 0.4;
  const double shock = x0 + (cs + sn) * 0.5 * t;  // Rankine–Hugoniot, ul = 1, ur = 0
  auto u = oblique_shock(1.0, 0.0, x0);
  // Cells cut by the shock, and the whole unit square.
  const std::vector<Box<2>> cells = {
      {{0, 0}, {1, 1}}, {{0.5, 0.2}, {0.6, 0.3}}, {{0.29, 0.7}, {0.3, 0.71}}};
  for (const auto& b : cells) {
    const double vol = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]);
    const double left = area_below(cs, sn, shock, b.lo, b.hi);
    ASSERT_GT(left, 0.0);
    ASSERT_LT(left, vol);
    for (double p : {1.0, 2.0}) {
      // c = 1 = u_left: |1 − u|^p = 1 right of the shock; c = 0: 1 left of it.
      EXPECT_NEAR(cell_deviation<2>(*u, b, t, 1.0, p), vol - left, 1e-14)
          << b.lo[0] << "," << b.lo[1] << " p=" << p;
      EXPECT_NEAR(cell_deviation<2>(*u, b, t, 0.0, p), left, 1e-14)
          << b.lo[0] << "," << b.lo[1] << " p=" << p;
    }
  }
  // A cell on the left state only, and one on the right state only.
  EXPECT_EQ(cell_deviation<2>(*u, {{0.0, 0.0}, {0.01, 0.01}}, t, 1.0, 1.0), 0.0);
  EXPECT_EQ(cell_deviation<2>(*u, {{0.99, 0.99}, {1.0, 1.0}}, t, 0.0, 2.0), 0.0);
}

TEST(DeviationAtState, ObliqueStepIn3D) {
  // n·x < 0 through the centre of the cube: each state fills half of it.
  auto u = make_initial<3>({"riemann", {{"u_left", 1.0}, {"u_right", -1.0},
                                        {"normal", std::vector<double>{1, 2, 3}}}});
  for (double p : {1.0, 2.0}) {
    EXPECT_NEAR(cell_deviation<3>(*u, {{-1, -1, -1}, {1, 1, 1}}, 0.0, 1.0, p),
                4.0 * std::pow(2.0, p), 1e-13) << p;
    EXPECT_NEAR(cell_deviation<3>(*u, {{-1, -1, -1}, {1, 1, 1}}, 0.0, -1.0, p),
                4.0 * std::pow(2.0, p), 1e-13) << p;
  }
}

TEST(DeviationAtState, SmoothFieldTouchingTheLevelAtOnePoint) {
  // c = max sin 2πx = 1 touches u at x = 1/4 only: ∫_0^1 (1 − sin) = 1,
  // ∫_0^1 (1 − sin)² = 1 + 1/2.
  auto u = make_initial<1>({"sine", {}});
  EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, 1.0, 1.0), 1.0, 1e-14);
  EXPECT_NEAR(cell_deviation<1>(*u, {{0.0}, {1.0}}, 0.0, 1.0, 2.0), 1.5, 1e-14);
}

// Evaluations for c equal to a state against those for a generic c between
// the states (0.3, not the mean 0.5, which would make |c − u| constant).
template <int dim>
void expect_cost_of_state_like_generic(const Field<dim>& u, const Box<dim>& cell,
                                       double t, const std::vector<double>& states,
                                       double generic) {
  Counting<dim> cu(u);
  for (double p : {1.0, 2.0}) {
    cu.count = 0;
    cell_deviation_adaptive<dim>(cu, cell, t, generic, p);
    const long base = cu.count;
    ASSERT_GT(base, 0);
    for (double c : states) {
      for (double d : {c, std::nextafter(c, 2.0), std::nextafter(c, -2.0)}) {
        cu.count = 0;
        cell_deviation_adaptive<dim>(cu, cell, t, d, p);
        EXPECT_LE(cu.count, 3 * base) << "dim " << dim << " c=" << d << " p=" << p
                                      << " (generic c: " << base << ")";
      }
    }
  }
}

TEST(DeviationAtState, CostIsThatOfAGenericLevel) {
  auto u1 = make_initial<1>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                         {"position", 0.3}}});
  expect_cost_of_state_like_generic<1>(*u1, {{0.25}, {0.35}}, 0.0, {1.0, 0.0}, 0.3);
  auto u2 = oblique_shock(1.0, 0.0, 0.4);
  for (const Box<2>& b : {Box<2>{{0.5, 0.2}, {0.6, 0.3}}, Box<2>{{0, 0}, {1, 1}},
                          Box<2>{{0.0, 0.0}, {0.01, 0.01}}})
    expect_cost_of_state_like_generic<2>(*u2, b, 0.3, {1.0, 0.0}, 0.3);
  auto u3 = make_initial<3>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                         {"position", 0.1},
                                         {"normal", std::vector<double>{1, 2, 3}}}});
  expect_cost_of_state_like_generic<3>(*u3, {{0, 0, 0}, {0.1, 0.1, 0.1}}, 0.0,
                                       {1.0, 0.0}, 0.3);
  // Polar cells share the level-crossing search.
  auto up = make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                         {"position", 0.3}}});
  Counting<2> cp(*up);
  const PolarCell pc{{0, 0}, 0.2, 0.5, 0.1, 1.2};
  cell_deviation_polar(cp, pc, 0.0, 0.3, 1.0);
  const long base = cp.count;
  for (double c : {1.0, 0.0}) {
    cp.count = 0;
    cell_deviation_polar(cp, pc, 0.0, c, 1.0);
    EXPECT_LE(cp.count, 3 * base) << "polar c=" << c;
  }
}

// A constant state known only to round-off: u = 1 ± a few ulps, scattered
// pseudo-randomly with x.  |1 − u| is noise that no relative tolerance can
// resolve; the cell's absolute accuracy ends the bisection at once, and the
// sign changes of the noise are no level crossings.
class NoisyOne final : public Field<2> {
 public:
  double operator()(const Point<2>& x, double) const override {
    std::uint64_t a, b;
    std::memcpy(&a, &x[0], 8);
    std::memcpy(&b, &x[1], 8);
    std::uint64_t h = (a * 0x9E3779B97F4A7C15ull) ^ (b + 0x632BE59BD9B4E019ull);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    const int k = static_cast<int>(h % 7) - 3;  // −3..3 ulps
    return 1.0 + k * std::numeric_limits<double>::epsilon();
  }
};

TEST(DeviationAtState, RoundOffNoiseAroundTheStateIsCheapAndNegligible) {
  const NoisyOne noisy;
  Counting<2> cu(noisy);
  const Box<2> cell{{0.2, 0.3}, {0.21, 0.31}};
  for (double p : {1.0, 2.0}) {
    cu.count = 0;
    const double v = cell_deviation<2>(cu, cell, 0.0, 1.0, p);
    EXPECT_LE(v, 4 * std::numeric_limits<double>::epsilon() * 1e-4) << p;
    // One Gauss–Kronrod rule per level plus the sampling of two corner lines
    // (the smooth generic case of a unit field costs the same).
    EXPECT_LE(cu.count, 3 * (21 * (21 + 17) + 2 * 17)) << p;
  }
}

}  // namespace
}  // namespace sphconv::reference
