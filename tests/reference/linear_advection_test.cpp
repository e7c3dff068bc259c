// Linear advection against its closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

Problem periodic_1d(Spec initial, double V) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {V};
  p.initial = std::move(initial);
  p.domain = {"interval", {{"lo", std::vector<double>{0.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  return p;
}

TEST(LinearAdvection, SineClosedForm) {
  auto u = make_exact<1>({"linear-advection", {}}, periodic_1d({"sine", {}}, 0.7));
  for (double x : {0.0, 0.13, 0.5, 0.99})
    EXPECT_NEAR((*u)({x}, 2.3), std::sin(2 * pi * (x - 0.7 * 2.3)), 1e-13);
}

TEST(LinearAdvection, SquareWaveIsPeriodicAndItsAveragesExact) {
  auto u = make_exact<1>({"linear-advection", {}},
                         periodic_1d({"square", {{"start", 0.25}, {"end", 0.75}}}, 1.0));
  // At t = 0.6 the high part is [0.85, 1.35) mod 1 = [0.85, 1) ∪ [0, 0.35).
  EXPECT_EQ((*u)({0.9}, 0.6), 1.0);
  EXPECT_EQ((*u)({0.3}, 0.6), 1.0);
  EXPECT_EQ((*u)({0.5}, 0.6), 0.0);
  EXPECT_NEAR(cell_integral<1>(*u, {{0.0}, {1.0}}, 0.6), 0.5, 1e-15);
  EXPECT_NEAR(cell_integral<1>(*u, {{0.3}, {0.9}}, 0.6), 0.1, 1e-15);
}

TEST(LinearAdvection, PeriodicBoxIn2D) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {1.0, 0.5};
  p.initial = {"gaussian", {{"center", std::vector<double>{0.5, 0.5}}, {"width", 0.1}}};
  p.domain = {"box", {{"lo", std::vector<double>{0, 0}}, {"hi", std::vector<double>{1, 1}}}};
  p.periodic = true;
  auto u = make_exact<2>({"linear-advection", {}}, p);
  // After t = 2 the data is back (V t = (2, 1) is a lattice vector).
  for (double x : {0.2, 0.5, 0.55})
    EXPECT_NEAR((*u)({x, 0.45}, 2.0),
                std::exp(-((x - 0.5) * (x - 0.5) + 0.0025) / 0.01), 1e-13);
}

TEST(LinearAdvection, RejectsNonlinearFlux) {
  auto p = periodic_1d({"sine", {}}, 1.0);
  p.flux = {"burgers", {}};
  EXPECT_THROW(make_exact<1>({"linear-advection", {}}, p), ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
