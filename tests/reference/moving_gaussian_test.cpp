// Gaussian data that stay Gaussian (moving_gaussian.hpp): a rigid rotation of
// an isotropic Gaussian and its radial-linear outflow are evaluated as the
// Gaussian about the moved centre.  Checked against the solutions composed
// here from their definitions, u0(R(−ωt)(x − c) + c) with R by Rodrigues'
// formula and e^{−d s t} u0(c + (x − c) e^{−st}), at random points and
// times; their closed-form box integrals against the adaptive path; and
// their values on a tensor grid (the product form) against the pointwise ones.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "reference/box_integral.hpp"
#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"
#include "reference/tensor_values.hpp"

namespace sphconv::reference {
namespace {

using V3 = std::array<double, 3>;

const V3 p0{0.3, -0.2, 0.4};  // the Gaussian's centre at t = 0
constexpr double width = 0.3, base = 0.5;
const Spec gaussian{"gaussian", {{"center", std::vector<double>(p0.begin(), p0.end())}, {"width", width}, {"base", base}}};

double u0(const V3& y) {
  double r2 = 0.0;
  for (int i = 0; i < 3; ++i) r2 += (y[i] - p0[i]) * (y[i] - p0[i]);
  return base + std::exp(-r2 / (width * width));
}

Problem ball(Spec field) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity_field = std::move(field);
  p.initial = gaussian;
  p.domain = {"ball", {{"center", std::vector<double>{0, 0, 0}}, {"radius", 1.0}}};
  p.t_end = 3.0;
  return p;
}

TEST(MovingGaussian, RotationEqualsTheRotatedData) {
  const V3 axis{1.0 / 3, 2.0 / 3, 2.0 / 3}, c{0.1, -0.05, 0.05};
  const double omega = 1.3;
  auto u = make_exact<3>({"rotation", {}}, ball({"rotation", {{"omega", omega},
                                                              {"center", std::vector<double>(c.begin(), c.end())},
                                                              {"axis", std::vector<double>(axis.begin(), axis.end())}}}));
  ASSERT_NE(dynamic_cast<const BoxIntegral<3>*>(u.get()), nullptr);
  std::mt19937 g(5);
  std::uniform_real_distribution<double> X(-0.6, 0.6), T(0.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const V3 x{X(g), X(g), X(g)};
    const double t = T(g), th = -omega * t, cs = std::cos(th), sn = std::sin(th);
    V3 d{}, y{};
    for (int i = 0; i < 3; ++i) d[i] = x[i] - c[i];
    const double nd = axis[0] * d[0] + axis[1] * d[1] + axis[2] * d[2];
    const V3 nxd{axis[1] * d[2] - axis[2] * d[1], axis[2] * d[0] - axis[0] * d[2], axis[0] * d[1] - axis[1] * d[0]};
    for (int i = 0; i < 3; ++i) y[i] = c[i] + cs * d[i] + sn * nxd[i] + (1 - cs) * nd * axis[i];
    EXPECT_NEAR((*u)({x[0], x[1], x[2]}, t), u0(y), 1e-15) << k;
  }
}

TEST(MovingGaussian, RadialOutflowEqualsTheCarriedData) {
  const V3 c{0.1, -0.05, 0.05};
  const double s = 0.8;
  auto u = make_exact<3>({"radial-linear", {}},
                         ball({"radial-linear", {{"center", std::vector<double>(c.begin(), c.end())}, {"scale", s}}}));
  ASSERT_NE(dynamic_cast<const BoxIntegral<3>*>(u.get()), nullptr);
  std::mt19937 g(7);
  std::uniform_real_distribution<double> X(-0.6, 0.6), T(0.0, 1.5);
  for (int k = 0; k < 200; ++k) {
    const V3 x{X(g), X(g), X(g)};
    const double t = T(g), q = std::exp(-s * t);
    V3 y{};
    for (int i = 0; i < 3; ++i) y[i] = c[i] + (x[i] - c[i]) * q;
    EXPECT_NEAR((*u)({x[0], x[1], x[2]}, t), std::exp(-3 * s * t) * u0(y), 1e-15) << k;
  }
  // The closed-form ∫u of a box cell against the adaptive path.
  for (double t : {0.2, 1.1}) {
    const Box<3> cell{{0.2, -0.1, 0.3}, {0.3, 0.0, 0.4}};
    EXPECT_NEAR(cell_integral<3>(*u, cell, t), cell_integral_adaptive<3>(*u, cell, t), 1e-15) << t;
  }
}

// The product form of a grid (tensor_values.hpp) against one value a point:
// two ulps of the value (the data's base 0.5 keeps every value above 0.5, so
// the tail's larger relative differences of the exps, out to e^{−40} here,
// stay below its rounding), on an anisotropic grid (different counts per
// axis) of a rotated Gaussian at several times.
TEST(MovingGaussian, TensorValuesAreThePointwiseValues) {
  auto u = make_exact<3>({"rotation", {}}, ball({"rotation", {{"omega", 1.0}, {"axis", std::vector<double>{1, 2, 2}}}}));
  const auto* tv = dynamic_cast<const TensorValues<3>*>(u.get());
  ASSERT_NE(tv, nullptr);
  std::array<std::vector<double>, 3> nodes{std::vector<double>{-1.9, -0.7, -0.1, 0.05, 0.6},
                                           std::vector<double>{-0.3, 0.2, 0.4},
                                           std::vector<double>{-0.9, -0.2, 0.0, 0.3, 0.8}};
  for (double t : {0.0, 0.5, 2.0}) {
    std::vector<double> f;
    tv->tensor_values(nodes, t, f);
    ASSERT_EQ(f.size(), 5u * 3u * 5u);
    std::size_t at = 0;
    for (double x : nodes[0])
      for (double y : nodes[1])
        for (double z : nodes[2]) {
          const double v = (*u)({x, y, z}, t);
          EXPECT_NEAR(f[at++], v, 4e-16 * std::abs(v)) << x << " " << y << " " << z << " t " << t;
        }
  }
}

}  // namespace
}  // namespace sphconv::reference
