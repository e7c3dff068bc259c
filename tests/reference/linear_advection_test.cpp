// Linear advection against its closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/catalogue.hpp"
#include "reference/initial.hpp"
#include "reference/quadrature.hpp"
#include "reference/translated.hpp"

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

// Plane-wave data off a periodic box is carried as a plane wave (so that its
// box cells take the 1D rule): the same values, fronts and cell integrals
// as u0(x − V t) composed directly and integrated by the adaptive path.
TEST(LinearAdvection, PlaneWaveDataStayAPlaneWave) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {1.0, 0.5};
  p.initial = {"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.3},
                           {"normal", std::vector<double>{1.0, 1.0}}}};
  p.domain = {"box", {{"lo", std::vector<double>{0, 0}}, {"hi", std::vector<double>{1, 1}}}};
  auto u = make_exact<2>({"linear-advection", {}}, p);
  ASSERT_NE(dynamic_cast<const PlaneWave<2>*>(u.get()), nullptr);
  const Translated<2> direct(make_initial<2>(p.initial), {1.0, 0.5}, std::nullopt);
  const double t = 0.3;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const Point<2> x{i / 20.0, j / 20.0};
      const auto front = direct.breaks(x, 0, x[0] - 1e-9, x[0] + 1e-9, t);
      if (front.empty()) {
        EXPECT_EQ((*u)(x, t), direct(x, t)) << x[0] << ", " << x[1];
      }
    }
  for (double y : {0.0, 0.37, 1.0}) {
    const auto a = u->breaks({0.0, y}, 0, 0.0, 1.0, t), b = direct.breaks({0.0, y}, 0, 0.0, 1.0, t);
    ASSERT_EQ(a.size(), b.size()) << y;
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-15) << y;
  }
  // Cells across the front and beside it, against the adaptive path on
  // the direct composition.
  for (const Box<2> cell : {Box<2>{{0.2, 0.3}, {0.25, 0.35}}, Box<2>{{0.5, 0.1}, {0.55, 0.15}},
                            Box<2>{{0.0, 0.0}, {0.1, 0.1}}})
    for (double c : {0.0, 0.4, 1.0}) {
      const auto fast = cell_deviations<2>(*u, cell, t, c, {1.0, 2.0});
      EXPECT_NEAR(fast[0], cell_deviation_adaptive<2>(direct, cell, t, c, 1.0), 1e-15) << cell.lo[0] << " c = " << c;
      EXPECT_NEAR(fast[1], cell_deviation_adaptive<2>(direct, cell, t, c, 2.0), 1e-15) << cell.lo[0] << " c = " << c;
    }
}

// In a periodic box, a plane wave with the box's periods is carried as a
// plane wave too (values as the wrapped composition, to round-off); one
// without them (a sine of period 0.7 on the unit box) stays wrapped.
TEST(LinearAdvection, BoxPeriodicPlaneWavesStayPlaneWaves) {
  Problem p;
  p.flux = {"linear", {}};
  p.velocity = {1.0, 0.5};
  p.domain = {"box", {{"lo", std::vector<double>{0, 0}}, {"hi", std::vector<double>{1, 1}}}};
  p.periodic = true;
  p.initial = {"sine", {{"wavenumber", std::vector<double>{1.0, 2.0}}, {"offset", 0.5}}};
  auto u = make_exact<2>({"linear-advection", {}}, p);
  ASSERT_NE(dynamic_cast<const PlaneWave<2>*>(u.get()), nullptr);
  const Box<2> box{{0.0, 0.0}, {1.0, 1.0}};
  const Translated<2> wrapped(make_initial<2>(p.initial), {1.0, 0.5}, box);
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const Point<2> x{i / 10.0, j / 10.0};
      EXPECT_NEAR((*u)(x, 1.37), wrapped(x, 1.37), 1e-14) << x[0] << ", " << x[1];
    }
  p.initial = {"sine", {{"period", std::vector<double>{0.7, 1.0}}}};
  auto v = make_exact<2>({"linear-advection", {}}, p);
  EXPECT_EQ(dynamic_cast<const PlaneWave<2>*>(v.get()), nullptr);
}

TEST(LinearAdvection, RejectsNonlinearFlux) {
  auto p = periodic_1d({"sine", {}}, 1.0);
  p.flux = {"burgers", {}};
  EXPECT_THROW(make_exact<1>({"linear-advection", {}}, p), ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
