// BLN (2): the Dubois–LeFloch trace satisfies the inequality for every k on a
// dense set; the admissible set matches its closed form for Burgers; and the
// 1D initial–boundary solutions of the issue match their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reference/bln.hpp"
#include "reference/catalogue.hpp"

namespace sphconv::reference {
namespace {

double sgn(double v) { return (v > 0) - (v < 0); }

TEST(BLN, TraceSatisfiesTheInequalityForAllK) {
  for (const Spec& fs : {Spec{"burgers", {}}, Spec{"cubic", {}}, Spec{"linear", {}},
                         Spec{"buckley-leverett", {{"a", 0.5}}}}) {
    const auto f = make_flux(fs);
    for (Side side : {Side::left, Side::right}) {
      const double n = side == Side::left ? -1.0 : 1.0;
      for (int ib = 0; ib <= 12; ++ib)
        for (int iu = 0; iu <= 12; ++iu) {
          const double b = -1.2 + 2.4 * ib / 12, u = -1.2 + 2.4 * iu / 12;
          const double g = bln_trace(f, b, u, side);
          EXPECT_TRUE(bln_admissible(f, b, g, side)) << fs.kind << " b=" << b << " u=" << u;
          // (2) on a dense set of k, including the states themselves; the
          // tolerance is round-off of f at |u| <= 1.2.
          for (int ik = 0; ik <= 600; ++ik) {
            const double k = -1.5 + 3.0 * ik / 600;
            const double lhs = (sgn(g - k) - sgn(b - k)) * (f.f(g) - f.f(k)) * n;
            ASSERT_GE(lhs, -1e-13) << fs.kind << " b=" << b << " u=" << u << " k=" << k
                                   << " trace=" << g;
          }
        }
    }
  }
}

TEST(BLN, BurgersAdmissibleSetClosedForm) {
  // Left boundary, b >= 0: E(b) = {b} ∪ (−∞, −b] (f increasing on [0, ∞)).
  const auto f = make_flux({"burgers", {}});
  const double b = 0.6;
  for (double g : {-2.0, -0.61, -0.6, 0.6}) EXPECT_TRUE(bln_admissible(f, b, g, Side::left)) << g;
  for (double g : {-0.59, 0.0, 0.3, 0.61, 1.0}) EXPECT_FALSE(bln_admissible(f, b, g, Side::left)) << g;
}

Problem interval_problem(Spec flux, double u0) {
  Problem p;
  p.flux = std::move(flux);
  p.velocity = {1.0};
  p.initial = {"constant", {{"value", u0}}};
  p.domain = {"interval", {{"lo", std::vector<double>{0.0}}, {"hi", std::vector<double>{1.0}}}};
  return p;
}

TEST(BoundaryRiemann, BurgersRarefactionShockAndMeeting) {
  const double t = 0.4;
  // u0 = 1, b(0) = 0: boundary rarefaction u = x/t for x < t.
  auto r = make_exact<1>({"boundary-riemann", {{"b_left", 0.0}}},
                         interval_problem({"burgers", {}}, 1.0));
  for (double x : {0.05, 0.2, 0.39, 0.5, 0.9})
    EXPECT_NEAR((*r)({x}, t), std::min(x / t, 1.0), 1e-14);
  // u0 = 0, b(0) = 1: entering shock at speed 1/2.
  auto s = make_exact<1>({"boundary-riemann", {{"b_left", 1.0}}},
                         interval_problem({"burgers", {}}, 0.0));
  EXPECT_EQ((*s)({0.19}, t), 1.0);
  EXPECT_EQ((*s)({0.21}, t), 0.0);
  const auto bs = s->breaks({0.0}, 0, 0.0, 1.0, t);
  ASSERT_EQ(bs.size(), 1u);
  EXPECT_NEAR(bs[0], 0.2, 1e-15);
  // Two entering shocks (b(0) = 1, b(1) = −1) meet at t = 1.
  auto m = make_exact<1>({"boundary-riemann", {{"b_left", 1.0}, {"b_right", -1.0}}},
                         interval_problem({"burgers", {}}, 0.0));
  EXPECT_EQ((*m)({0.9}, 0.9), -1.0);
  EXPECT_THROW((*m)({0.5}, 1.1), std::domain_error);
}

TEST(BoundaryRiemann, BuckleyLeverettInjection) {
  const double a = 0.5, t = 0.3;
  auto p = interval_problem({"buckley-leverett", {{"a", a}}}, 0.0);
  auto u = make_exact<1>({"boundary-riemann", {{"b_left", 1.0}}}, p);
  const auto f = make_flux({"buckley-leverett", {{"a", a}}});
  const double us = std::sqrt(a / (1 + a)), s = f.f(us) / us;
  const auto b = u->breaks({0.0}, 0, 0.0, 1.0, t);
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR(b.back(), s * t, 1e-14);
  EXPECT_EQ((*u)({s * t * 1.01}, t), 0.0);
  // Behind the front, a fan: f'(u) = x/t with u in [u*, 1].
  for (double x : {0.1 * s * t, 0.5 * s * t, 0.99 * s * t}) {
    const double v = (*u)({x}, t);
    EXPECT_GE(v, us - 1e-15);
    EXPECT_NEAR(f.df(v), x / t, 1e-13);
  }
}

TEST(BurgersLinearProfile, ClosedFormAndResidual) {
  const double alpha = 0.3;
  Problem p = interval_problem({"burgers", {}}, 0.0);
  p.initial = {"affine", {{"intercept", alpha}}};
  auto u = make_exact<1>({"burgers-linear-profile", {}}, p);
  // The boundary datum it attains at x = 0.
  EXPECT_NEAR((*u)({0.0}, 0.5), alpha / 1.5, 1e-16);
  // Central-difference residual of u_t + u u_x: the solution is a rational
  // function with O(1) derivatives, so the O(h²) truncation at h = 1e-4 is
  // about 1e-8 and round-off 1e-16/h ≈ 1e-12.
  const double h = 1e-4;
  for (double x : {0.1, 0.5, 0.9})
    for (double t : {0.2, 1.0}) {
      const double ut = ((*u)({x}, t + h) - (*u)({x}, t - h)) / (2 * h);
      const double ux = ((*u)({x + h}, t) - (*u)({x - h}, t)) / (2 * h);
      EXPECT_NEAR(ut + (*u)({x}, t) * ux, 0.0, 1e-7);
    }
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

TEST(BoundaryRiemann, BoxIn2DIsTheSameSolutionInX0) {
  Problem p = interval_problem({"burgers", {}}, 0.0);
  auto u1 = make_exact<1>({"boundary-riemann", {{"b_left", 1.0}}}, p);
  p.domain = {"box", {{"lo", std::vector<double>{0.0, 0.0}}, {"hi", std::vector<double>{1.0, 2.0}}}};
  p.velocity = {1.0, 0.0};
  auto u2 = make_exact<2>({"boundary-riemann", {{"b_left", 1.0}}}, p);
  for (double x : {0.1, 0.19, 0.21, 0.7})
    EXPECT_EQ((*u2)({x, 1.3}, 0.4), (*u1)({x}, 0.4));
  p.velocity = {1.0, 1.0};  // the y walls would carry flux: not this solution
  EXPECT_THROW(make_exact<2>({"boundary-riemann", {{"b_left", 1.0}}}, p), ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
