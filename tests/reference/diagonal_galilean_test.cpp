// Galilean lines of exact kind "diagonal-lax-oleinik" (GalileanLines,
// reference/diagonal_lines.hpp): sine-product data with one wavenumber and
// Burgers' flux, every line the common profile's solution raised by a(c)
// and moved by a(c) t, each piece integrated in closed form over its feet.
// The oracle is the same field with lines of their own (each line's 1D
// problem solved and searched for shocks on its own, inner integrals by
// Gauss–Kronrod): values, ∫u and ∫|k − u|^p (p = 1, 2) on cells before the
// shocks form, just after, and later, with cells crossed by shocks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/diagonal_lines.hpp"
#include "reference/flux.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

Problem periodic_problem(const Spec& initial) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0, 1.0};
  p.initial = initial;
  p.domain = {"box", {{"lo", std::vector<double>{0.0, 0.0}}, {"hi", std::vector<double>{1.0, 1.0}}}};
  p.periodic = true;
  p.boundary = {"problem", {}};
  p.t_end = 0.5;
  return p;
}

struct Case {
  Spec data;
  double umin, umax;
  std::vector<double> times;  // before, just after and well after the first shocks
};

// The cells: random ones of width 0.04 and two that shocks cross at
// t = 0.25 for the first data (tests/reference/diagonal_lines_test.cpp).
std::vector<Box<2>> cells() {
  std::vector<Box<2>> out = {Box<2>{{0.3, 0.6}, {0.34, 0.64}}, Box<2>{{0.6, 0.2}, {0.64, 0.24}}};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0.0, 0.96);
  for (int i = 0; i < 6; ++i) {
    const double x = U(rng), y = U(rng);
    out.push_back(Box<2>{{x, y}, {x + 0.04, y + 0.04}});
  }
  return out;
}

TEST(GalileanLines, AgreeWithLinesOfTheirOwn) {
  // t* = 1/(2π) ≈ 0.1592 for the first data (t = 0.16: shocks 0.5 % of
  // t* old), 1/(0.8 · 4π) ≈ 0.0995 for the second.  (Closer to t* the
  // oracle is the obstacle: at t = 0.1593 one cell's ∫u by lines of their
  // own took more than five minutes, the Galilean lines 3 ms.)
  const std::vector<Case> cases = {
      {{"sine-product", {{"amplitude", 1.0}, {"offset", 0.5}}}, -0.5, 1.5, {0.1, 0.16, 0.17, 0.25, 0.4}},
      {{"sine-product",
        {{"amplitude", -0.8},
         {"offset", 0.2},
         {"wavenumber", std::vector<double>{2.0, 2.0}},
         {"lo", std::vector<double>{0.1, 0.3}}}},
       -0.6,
       1.0,
       {0.05, 0.11, 0.2}},
  };
  for (const auto& cs : cases) {
    const auto p = periodic_problem(cs.data);
    const auto fast = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
    const auto& lines = dynamic_cast<const DiagonalLines&>(*fast);
    ASSERT_TRUE(lines.galilean());
    const DiagonalLines own(std::shared_ptr<const Field<2>>(make_initial<2>(cs.data)), make_flux({"burgers", {}}),
                            cs.umin, cs.umax, {0.0, 0.0}, 1.0, true);
    ASSERT_FALSE(own.galilean());
    const double scale = std::max(std::abs(cs.umin), std::abs(cs.umax));
    for (double t : cs.times) {
      fast->prepare(t);
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(0.0, 1.0);
      for (int i = 0; i < 50; ++i) {
        const Point<2> x{U(rng), U(rng)};
        // Off shocks by more than rounding: the two sides' values differ.
        const double a = lines(x, t), b = own(x, t);
        if (std::abs(a - b) > 1e-3) {
          const Point<2> xe{x[0] + 1e-9, x[1] + 1e-9};
          EXPECT_NEAR(lines(xe, t), own(xe, t), 1e-12) << "t = " << t << " near a shock at " << x[0] << ", " << x[1];
        } else {
          EXPECT_NEAR(a, b, 1e-12) << "t = " << t << " at " << x[0] << ", " << x[1];
        }
      }
      for (const Box<2>& cell : cells()) {
        const double area = (cell.hi[0] - cell.lo[0]) * (cell.hi[1] - cell.lo[1]);
        const std::string where = "t = " + std::to_string(t) + ", cell at " + std::to_string(cell.lo[0]) + ", " +
                                  std::to_string(cell.lo[1]);
        EXPECT_NEAR(lines.own_cell_integral(cell, t), own.own_cell_integral(cell, t), 1e-13 * area * scale) << where;
        for (double k : {0.3, 0.97}) {
          const auto d = lines.own_cell_deviations(cell, t, k, {1.0, 2.0});
          const auto e = own.own_cell_deviations(cell, t, k, {1.0, 2.0});
          const double m = std::max(std::abs(k - cs.umin), std::abs(k - cs.umax));
          EXPECT_NEAR(d[0], e[0], 1e-13 * area * m) << where << ", k = " << k << ", p = 1";
          EXPECT_NEAR(d[1], e[1], 1e-13 * area * m * m) << where << ", k = " << k << ", p = 2";
        }
      }
    }
  }
}

// At t = 0.1593, 0.09 % of t* after the shocks form (where lines of their
// own are too slow to serve as the oracle, above): each cell against the
// sum over its 2 × 2 sub-cells, whose diamonds put the young shocks in
// other places relative to their corners and sampled lines.
TEST(GalileanLines, JustAfterTheShocksFormSubCellsAgree) {
  const double t = 0.1593;
  const auto u = make_exact<2>({"diagonal-lax-oleinik", {}},
                               periodic_problem({"sine-product", {{"amplitude", 1.0}, {"offset", 0.5}}}));
  const auto& lines = dynamic_cast<const DiagonalLines&>(*u);
  ASSERT_TRUE(lines.galilean());
  u->prepare(t);
  for (const Box<2>& cell : cells()) {
    const double x0 = cell.lo[0], y0 = cell.lo[1], xm = x0 + 0.02, ym = y0 + 0.02;
    double sub = 0.0;
    std::vector<double> sub_dev(4, 0.0);
    for (const Box<2>& b : {Box<2>{{x0, y0}, {xm, ym}}, Box<2>{{xm, y0}, {x0 + 0.04, ym}},
                            Box<2>{{x0, ym}, {xm, y0 + 0.04}}, Box<2>{{xm, ym}, {x0 + 0.04, y0 + 0.04}}}) {
      sub += lines.own_cell_integral(b, t);
      const auto d = lines.own_cell_deviations(b, t, 0.3, {1.0, 2.0});
      const auto e = lines.own_cell_deviations(b, t, 0.97, {1.0, 2.0});
      sub_dev[0] += d[0], sub_dev[1] += d[1], sub_dev[2] += e[0], sub_dev[3] += e[1];
    }
    const double tol = 1e-13 * 0.04 * 0.04 * 1.5;
    const std::string where = "cell at " + std::to_string(x0) + ", " + std::to_string(y0);
    EXPECT_NEAR(lines.own_cell_integral(cell, t), sub, tol) << where;
    const auto d = lines.own_cell_deviations(cell, t, 0.3, {1.0, 2.0});
    const auto e = lines.own_cell_deviations(cell, t, 0.97, {1.0, 2.0});
    EXPECT_NEAR(d[0], sub_dev[0], tol) << where;
    EXPECT_NEAR(d[1], sub_dev[1], tol * 1.5) << where;
    EXPECT_NEAR(e[0], sub_dev[2], tol) << where;
    EXPECT_NEAR(e[1], sub_dev[3], tol * 1.5) << where;
  }
}

// Other data, or p other than 1 and 2, take the lines of their own: the
// same values as those (bitwise: the same computation).
TEST(GalileanLines, OnlyWhereTheyApply) {
  auto p = periodic_problem({"sine-product", {{"wavenumber", std::vector<double>{1.0, 2.0}}}});
  EXPECT_FALSE(dynamic_cast<const DiagonalLines&>(*make_exact<2>({"diagonal-lax-oleinik", {}}, p)).galilean());
  p = periodic_problem({"sine-product", {{"amplitude", 0.0}}});
  EXPECT_FALSE(dynamic_cast<const DiagonalLines&>(*make_exact<2>({"diagonal-lax-oleinik", {}}, p)).galilean());
  const Spec data{"sine-product", {{"amplitude", 1.0}, {"offset", 0.5}}};
  const auto fast = make_exact<2>({"diagonal-lax-oleinik", {}}, periodic_problem(data));
  const auto& lines = dynamic_cast<const DiagonalLines&>(*fast);
  const DiagonalLines own(std::shared_ptr<const Field<2>>(make_initial<2>(data)), make_flux({"burgers", {}}), -0.5,
                          1.5, {0.0, 0.0}, 1.0, true);
  const Box<2> cell{{0.3, 0.6}, {0.34, 0.64}};
  EXPECT_EQ(lines.own_cell_deviations(cell, 0.25, 0.3, {1.5}), own.own_cell_deviations(cell, 0.25, 0.3, {1.5}));
  // A Galilean spec for a flux that is not Burgers' is refused.
  GalileanLines g{[](double) { return 0.0; }, std::shared_ptr<const Profile>(), -1.0, 1.0, {}, {}, {}};
  EXPECT_THROW(DiagonalLines(std::shared_ptr<const Field<2>>(make_initial<2>(data)), make_flux({"burgers", {}}), -0.5,
                             1.5, {0.0, 0.0}, 1.0, true, g),
               std::invalid_argument);
}

}  // namespace
}  // namespace sphconv::reference
