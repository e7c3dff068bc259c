// Rotation on the unit disc: closed forms of the rotated Gaussian, and the
// rotated slotted disc keeps its exact area in cell sums at an oblique angle
// (which exercises its breaks along both axes and its section breaks).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

Problem disc_problem(Spec initial) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {0.0, 0.0};
  p.advection = {"rotation", {{"omega", 2 * pi}}};  // one turn per unit time
  p.initial = std::move(initial);
  p.domain = {"disc", {{"center", std::vector<double>{0, 0}}, {"radius", 1.0}}};
  return p;
}

TEST(Rotation, GaussianQuarterTurn) {
  auto u = make_exact<2>({"rotation", {}},
                         disc_problem({"gaussian", {{"center", std::vector<double>{0, 0.5}},
                                                    {"width", 0.2}}}));
  // ω = 2π: a quarter turn at t = 1/4 takes (0, 0.5) to (−0.5, 0).
  for (auto [x, y] : {std::pair{-0.5, 0.0}, {-0.4, 0.1}, {0.0, 0.5}}) {
    const double r2 = (x + 0.5) * (x + 0.5) + y * y;
    EXPECT_NEAR((*u)({x, y}, 0.25), std::exp(-r2 / 0.04), 1e-14);
  }
}

TEST(Rotation, SlottedDiscPointsAndArea) {
  auto u = make_exact<2>({"rotation", {}}, disc_problem({"slotted-disc", {}}));
  // Quarter turn: body point (0, 0.4) (in the slot) goes to (−0.4, 0).
  EXPECT_EQ((*u)({-0.4, 0.0}, 0.25), 0.0);
  EXPECT_EQ((*u)({-0.4, 0.1}, 0.25), 1.0);  // from (0.1, 0.4): in the disc
  // Area πR² − slot (closed form as in the quadrature test), summed over a
  // 16 × 16 grid of cells at 30° (t = 1/12).
  const double R = 0.3, w = 0.1, d = 0.5, h = w / 2;
  const double slot = w * (d - R) + h * std::sqrt(R * R - h * h) + R * R * std::asin(h / R);
  double sum = 0.0;
  const int n = 16;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = -1 + 2.0 * i / n, y0 = -1 + 2.0 * j / n;
      sum += cell_integral<2>(*u, {{x0, y0}, {x0 + 2.0 / n, y0 + 2.0 / n}}, 1.0 / 12);
    }
  EXPECT_NEAR(sum, pi * R * R - slot, 1e-11);
}

TEST(Rotation, PlaneWaveRotates) {
  auto u = make_exact<2>({"rotation", {}},
                         disc_problem({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                                   {"position", 0.2}}}));
  // x < 0.2 rotated by 90° becomes y < 0.2.
  EXPECT_EQ((*u)({0.5, 0.1}, 0.25), 1.0);
  EXPECT_EQ((*u)({-0.5, 0.3}, 0.25), 0.0);
  const auto b = u->breaks({0.0, 0.0}, 1, -1.0, 1.0, 0.25);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0], 0.2, 1e-15);
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

TEST(Rotation, VelocityFieldFormAndItsChecks) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity_field = {"rotation", {{"center", std::vector<double>{0.1, 0.0}}}};  // ω = 1
  p.initial = {"gaussian", {{"center", std::vector<double>{0.6, 0.0}}, {"width", 0.2}}};
  auto u = make_exact<2>({"rotation", {}}, p);
  // After t = π/2 the centre (0.6, 0) has turned about (0.1, 0) to (0.1, 0.5).
  EXPECT_NEAR((*u)({0.1, 0.5}, std::numbers::pi / 2), 1.0, 1e-14);
  p.flux = {"burgers", {}};
  EXPECT_THROW(make_exact<2>({"rotation", {}}, p), ParameterError);
  Problem q;
  q.flux = {"linear", {}};
  q.advection = {"rotation", {}};
  q.initial = p.initial;  // velocity left empty = all ones: F ≠ 0
  q.velocity = {1.0, 1.0};
  EXPECT_THROW(make_exact<2>({"rotation", {}}, q), ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
