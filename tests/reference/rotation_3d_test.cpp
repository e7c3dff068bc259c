// The exact kind "rotation" in 3D, u(x, t) = u0(R(−ωt)(x − c) + c) with R
// the rotation about the unit axis n (Rodrigues' formula in
// reference/rotation_exact.cpp): a whole turn is the identity, about e_z on
// z-independent data it is the 2D kind, and a rotated Gaussian sits where a
// rotation matrix built another way (an orthonormal frame whose third vector
// is n, times the turn about e_z) takes its centre.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;
using V3 = std::array<double, 3>;

// The rotation advected by V = ω n × (x − c) (flux linear), or by the
// particles' advection (F = 0): both name the same equation.
Problem ball_problem(Spec initial, const V3& axis, double omega, const V3& c, bool advection = false) {
  Problem p;
  Spec rot{"rotation", {{"omega", omega}, {"center", std::vector<double>(c.begin(), c.end())},
                        {"axis", std::vector<double>(axis.begin(), axis.end())}}};
  p.flux = {"linear", {}};
  if (advection) {
    p.velocity = {0.0, 0.0, 0.0};
    p.advection = rot;
  } else {
    p.velocity_field = rot;
  }
  p.initial = std::move(initial);
  p.domain = {"ball", {{"center", std::vector<double>{0, 0, 0}}, {"radius", 1.0}}};
  return p;
}

const Spec gaussian{"gaussian", {{"center", std::vector<double>{0.3, -0.2, 0.4}}, {"width", 0.3}, {"base", 0.5}}};
const V3 oblique{1.0, 2.0, -0.5};  // not normalised: the kind normalises it
const V3 c0{0.1, -0.05, 0.05};

TEST(Rotation3D, WholeTurnIsTheIdentity) {
  for (bool advection : {false, true}) {
    auto u = make_exact<3>({"rotation", {}}, ball_problem(gaussian, oblique, 1.0, c0, advection));
    double moved = 0.0, quarter = 0.0;
    for (const Point<3>& x : {Point<3>{0.3, -0.2, 0.4}, {0.5, 0.0, 0.2}, {-0.3, 0.6, -0.1}, {0.0, 0.0, 0.9}}) {
      moved = std::max(moved, std::abs((*u)(x, 2 * pi) - (*u)(x, 0.0)));
      quarter = std::max(quarter, std::abs((*u)(x, pi / 2) - (*u)(x, 0.0)));
    }
    // sin 2π = −2.4e-16: the turn's defect is a few ulps of |x − c| |∇u|.
    EXPECT_LT(moved, 1e-14) << advection;
    EXPECT_GT(quarter, 0.1) << advection;  // the data do move in between
  }
}

TEST(Rotation3D, AboutTheZAxisIsThe2DKindOnZIndependentData) {
  // Affine u0 = s·(x − o) + 1 with s in the xy-plane, and a plane wave with
  // a jump along n = (1, 1, 0)/√2 (on a box: breaks are kept in 3D too).
  const Spec affine3{"affine", {{"slope", std::vector<double>{0.7, -0.3, 0.0}},
                                {"origin", std::vector<double>{0.2, 0.1, -0.4}}, {"intercept", 1.0}}};
  const Spec affine2{"affine", {{"slope", std::vector<double>{0.7, -0.3}},
                                {"origin", std::vector<double>{0.2, 0.1}}, {"intercept", 1.0}}};
  const Spec jump3{"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.1},
                               {"normal", std::vector<double>{1.0, 1.0, 0.0}}}};
  const Spec jump2{"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.1},
                               {"normal", std::vector<double>{1.0, 1.0}}}};
  for (const auto& [d3, d2] : {std::pair{affine3, affine2}, {jump3, jump2}}) {
    Problem p3 = ball_problem(d3, {0.0, 0.0, 1.0}, 1.3, c0);
    p3.domain = {"box", {{"lo", std::vector<double>{-1, -1, -1}}, {"hi", std::vector<double>{1, 1, 1}}}};
    Problem p2;
    p2.flux = {"linear", {}};
    p2.velocity_field = {"rotation", {{"omega", 1.3}, {"center", std::vector<double>{c0[0], c0[1]}}}};
    p2.initial = d2;
    p2.domain = {"box", {{"lo", std::vector<double>{-1, -1}}, {"hi", std::vector<double>{1, 1}}}};
    auto u3 = make_exact<3>({"rotation", {}}, p3);
    auto u2 = make_exact<2>({"rotation", {}}, p2);
    double diff = 0.0;
    int values = 0;
    for (double t : {0.0, 0.4, 1.7})
      for (double x = -0.9; x < 1.0; x += 0.3)
        for (double y = -0.9; y < 1.0; y += 0.3)
          for (double z : {-0.7, 0.0, 0.55}) {
            diff = std::max(diff, std::abs((*u3)({x, y, z}, t) - (*u2)({x, y}, t)));
            ++values;
          }
    EXPECT_LT(diff, 1e-14) << d3.kind;
    EXPECT_EQ(values, 3 * 7 * 7 * 3);
    // The jump's breaks along x through (x0, y0, z0) are the 2D kind's.
    for (double t : {0.3, 1.1}) {
      const auto b3 = u3->breaks({0.0, 0.25, -0.3}, 0, -1.0, 1.0, t);
      const auto b2 = u2->breaks({0.0, 0.25}, 0, -1.0, 1.0, t);
      ASSERT_EQ(b3.size(), b2.size()) << d3.kind;
      for (std::size_t i = 0; i < b3.size(); ++i) EXPECT_NEAR(b3[i], b2[i], 1e-14) << d3.kind;
      if (d3.kind == "riemann") {
        EXPECT_EQ(b3.size(), 1u);
      }
    }
  }
}

TEST(Rotation3D, GaussianCentreFollowsARotationMatrix) {
  // R(θ) = Q R_z(θ) Qᵀ, Q = [e1 e2 n] orthonormal and right-handed: the
  // Gaussian of centre p0 is at time t the Gaussian of centre c + R(ωt)(p0 − c).
  const double norm = std::sqrt(1.0 + 4.0 + 0.25);
  const V3 n{oblique[0] / norm, oblique[1] / norm, oblique[2] / norm};
  // e1 ⟂ n by Gram–Schmidt on e_x, e2 = n × e1.
  V3 e1{1.0 - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& v : e1) v /= l;
  const V3 e2{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
  const double omega = 0.8, width = 0.3;
  const V3 p0{0.3, -0.2, 0.4};
  auto u = make_exact<3>({"rotation", {}}, ball_problem(gaussian, oblique, omega, c0));
  for (double t : {0.37, 1.0, 2.9}) {
    const double a = omega * t;
    V3 d{p0[0] - c0[0], p0[1] - c0[1], p0[2] - c0[2]};
    // Coordinates in the frame, turned about its third axis, and back.
    const double q1 = e1[0] * d[0] + e1[1] * d[1] + e1[2] * d[2];
    const double q2 = e2[0] * d[0] + e2[1] * d[1] + e2[2] * d[2];
    const double q3 = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const double r1 = std::cos(a) * q1 - std::sin(a) * q2, r2 = std::sin(a) * q1 + std::cos(a) * q2;
    V3 p{};
    for (int i = 0; i < 3; ++i) p[i] = c0[i] + r1 * e1[i] + r2 * e2[i] + q3 * n[i];
    for (const V3& off : {V3{0, 0, 0}, V3{0.1, -0.05, 0.2}, V3{-0.2, 0.1, 0.0}}) {
      const Point<3> x{p[0] + off[0], p[1] + off[1], p[2] + off[2]};
      const double r2sq = off[0] * off[0] + off[1] * off[1] + off[2] * off[2];
      EXPECT_NEAR((*u)(x, t), 0.5 + std::exp(-r2sq / (width * width)), 1e-14) << t;
    }
  }
}

TEST(Rotation3D, RefusesDataWithBreaksOnABallAndOtherFluxes) {
  const Spec square{"riemann", {{"u_left", 1.0}, {"u_right", 0.0}}};
  try {
    make_exact<3>({"rotation", {}}, ball_problem(square, oblique, 1.0, c0));
    ADD_FAILURE() << "riemann data on a ball were accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "kind");
  }
  Problem burgers = ball_problem(gaussian, oblique, 1.0, c0);
  burgers.flux = {"burgers", {}};
  EXPECT_THROW(make_exact<3>({"rotation", {}}, burgers), ParameterError);
  EXPECT_THROW(make_exact<3>({"rotation", {}}, ball_problem(gaussian, {0.0, 0.0, 0.0}, 1.0, c0)), ParameterError);
  EXPECT_NO_THROW(make_exact<3>({"rotation", {}}, ball_problem({"sine", {}}, oblique, 1.0, c0)));
}

}  // namespace
}  // namespace sphconv::reference
