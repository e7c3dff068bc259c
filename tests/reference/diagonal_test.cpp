// The exact kind "diagonal" (reference/diagonal.hpp): F = (f(u), f(u)) solved
// line by line along x − y = c, on four-quadrant data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "reference/catalogue.hpp"
#include "reference/diagonal.hpp"
#include "reference/flux.hpp"
#include "reference/initial_fields.hpp"
#include "reference/lax_oleinik.hpp"
#include "reference/quadrature.hpp"
#include "reference/riemann.hpp"

namespace sphconv::reference {
namespace {

Problem quadrant_problem(const std::string& flux, double ne, double nw, double sw, double se,
                         double cx = 0.5, double cy = 0.5) {
  Problem p;
  p.flux = {flux, {}};
  p.velocity = {1.0, 1.0};
  p.initial = {"quadrants",
               {{"ne", ne}, {"nw", nw}, {"sw", sw}, {"se", se},
                {"center", std::vector<double>{cx, cy}}}};
  return p;
}

// ne = nw and se = sw is the plane Riemann problem along y (normal (0, 1));
// ne = se and nw = sw along x.  Both must equal the plane-wave kind riemann
// (flux (n·V) f = f), in values and cell averages, for a convex and a
// nonconvex flux (one of the two jumps of each line is trivial: no
// interaction).
TEST(Diagonal, EqualsThePlaneWaveOnPlaneData) {
  const double t = 0.4, cx = 0.45, cy = 0.55;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (const std::string flux : {"burgers", "cubic"})
    for (auto [lo, hi] : {std::pair{1.0, -0.5}, {-0.5, 1.0}, {0.2, 0.9}})
      for (int axis = 0; axis < 2; ++axis) {
        auto p = axis == 1 ? quadrant_problem(flux, hi, hi, lo, lo, cx, cy)
                           : quadrant_problem(flux, hi, lo, lo, hi, cx, cy);
        auto u = make_exact<2>({"diagonal", {}}, p);
        Problem plane = p;
        plane.initial = {"riemann", {{"u_left", lo}, {"u_right", hi},
                                     {"position", axis == 1 ? cy : cx},
                                     {"normal", std::vector<double>{axis == 0 ? 1.0 : 0.0,
                                                                     axis == 1 ? 1.0 : 0.0}}}};
        auto w = make_exact<2>({"riemann", {}}, plane);
        for (int i = 0; i < 400; ++i) {
          const Point<2> x{U(rng), U(rng)};
          EXPECT_NEAR((*u)(x, t), (*w)(x, t), 1e-12) << flux << " " << x[0] << " " << x[1];
        }
        for (double x0 : {0.3, 0.4, 0.5})
          for (double y0 : {0.4, 0.5, 0.6}) {
            const Box<2> cell{{x0, y0}, {x0 + 0.1, y0 + 0.1}};
            EXPECT_NEAR(cell_average<2>(*u, cell, t), cell_average<2>(*w, cell, t), 1e-11);
          }
      }
}

// Burgers four-quadrant data covering every interaction: two shocks that
// merge, a fan overtaken by a shock with and without the fan being eaten
// whole, and a shock running into a fan (both orders).  Each entry:
// ne, nw, sw, se.
const std::vector<std::array<double, 4>> kBurgersCases = {
    {-1.0, 0.5, 1.0, 0.0},   // g > 0: 1 | 0 | −1 two shocks; g < 0: 1 | 0.5 | −1 two shocks
    {0.0, 1.0, -0.5, 0.6},   // fan then shock, sw = −0.5 < ne = 0: the shock weakens for ever
    {-0.8, 1.0, 0.3, 0.9},   // fan then shock, a = 0.3 > b = −0.8: fan eaten whole
    {0.6, -0.7, 1.0, -0.2},  // shock then fan, b = 0.6 < a = 1: fan eaten
    {1.2, 0.0, 0.5, -0.4},   // shock then fan, b = 1.2 > a: shock weakens for ever
};

// The independent evaluation: the line through x, its data a | m | b with
// jumps at s = sm ∓ γ/2, solved by Lax–Oleinik (its own minimisation, no
// closed form), and on the diagonal γ = 0 by the Riemann engine alone.
double line_by_lax_oleinik(const std::array<double, 4>& q, Point<2> x, double t) {
  const double cx = 0.5, cy = 0.5;
  const double g = x[0] - x[1] - (cx - cy), z = 0.5 * (x[0] + x[1]) - 0.5 * (cx + cy);
  const double a = q[2], b = q[0], m = g > 0 ? q[3] : q[1];
  const double gam = std::abs(g);
  auto data = std::make_shared<PiecewiseConstantProfile>(std::vector<double>{-0.5 * gam, 0.5 * gam},
                                                         std::vector<double>{a, m, b});
  const double lo = std::min({a, m, b}), hi = std::max({a, m, b});
  LaxOleinikProfile lo_sol(data, make_flux({"burgers", {}}), lo, hi, 0.0, 0.0);
  return lo_sol.value(z, t);
}

TEST(Diagonal, BurgersQuadrantsAgreeWithLaxOleinikOnSampledLines) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (const auto& q : kBurgersCases) {
    auto u = make_exact<2>({"diagonal", {}}, quadrant_problem("burgers", q[0], q[1], q[2], q[3]));
    for (double t : {0.1, 0.35}) {
      for (int i = 0; i < 300; ++i) {
        // Half the samples near the diagonal, where the waves interact.
        Point<2> x{U(rng), U(rng)};
        if (i % 2) x[1] = std::clamp(x[0] + (U(rng) - 0.5) * t, 0.0, 1.0);
        EXPECT_NEAR((*u)(x, t), line_by_lax_oleinik(q, x, t), 1e-10)
            << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " at " << x[0] << ", "
            << x[1] << ", t = " << t;
      }
      // The diagonal through the centre carries sw | ne alone.
      const auto rp = solve_riemann(make_flux({"burgers", {}}), q[2], q[0]);
      for (int i = 0; i < 50; ++i) {
        const double s = U(rng) - 0.5;
        EXPECT_NEAR((*u)(Point<2>{0.5 + s, 0.5 + s}, t), rp.value(s / t), 1e-12);
      }
    }
  }
}

// Far from the diagonal (γ ≥ γ1 t) the lines are the two Riemann problems of
// their jumps, solved by the Riemann engine directly.
TEST(Diagonal, BeforeTheWavesMeetEachLineIsTwoRiemannProblems) {
  const auto f = make_flux({"burgers", {}});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double t = 0.2;
  for (const auto& q : kBurgersCases) {
    auto u = make_exact<2>({"diagonal", {}}, quadrant_problem("burgers", q[0], q[1], q[2], q[3]));
    for (int i = 0; i < 300; ++i) {
      const Point<2> x{U(rng), U(rng)};
      const double g = x[0] - x[1], z = 0.5 * (x[0] + x[1]) - 0.5;
      // Lines whose waves (speeds within [−2, 2]) cannot have met by t.
      if (std::abs(g) < 4 * t) continue;
      const double a = q[2], b = q[0], m = g > 0 ? q[3] : q[1], gam = std::abs(g);
      const double v = z < 0 ? solve_riemann(f, a, m).value((z + 0.5 * gam) / t)
                             : solve_riemann(f, m, b).value((z - 0.5 * gam) / t);
      EXPECT_NEAR((*u)(x, t), v, 1e-12);
    }
  }
}

// The breaks along lines are complete: between two listed breaks the
// restriction has no jump (sampled finely, no step above what the fans'
// slope 1/t allows over one sample).
TEST(Diagonal, LineBreaksListEveryJump) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double t = 0.3;
  for (const auto& q : kBurgersCases) {
    auto u = make_exact<2>({"diagonal", {}}, quadrant_problem("burgers", q[0], q[1], q[2], q[3]));
    for (int line = 0; line < 40; ++line) {
      const double th = 2 * std::numbers::pi * U(rng);
      Point<2> d{std::cos(th), std::sin(th)};
      if (line < 8) d = line % 2 ? Point<2>{0.0, 1.0} : Point<2>{1.0, 0.0};
      const Point<2> p{0.3 + 0.4 * U(rng), 0.3 + 0.4 * U(rng)};
      auto br = u->line_breaks(p, d, -0.5, 0.5, t);
      br.insert(br.begin(), -0.5);
      br.push_back(0.5);
      for (std::size_t k = 0; k + 1 < br.size(); ++k) {
        const double lo = br[k], hi = br[k + 1];
        if (hi - lo < 1e-9) continue;
        const int n = 400;
        const double h = (hi - lo) / n;
        double prev = (*u)({p[0] + (lo + 1e-10) * d[0], p[1] + (lo + 1e-10) * d[1]}, t);
        for (int j = 1; j <= n; ++j) {
          const double r = j == n ? hi - 1e-10 : lo + j * h;
          const double v = (*u)({p[0] + r * d[0], p[1] + r * d[1]}, t);
          EXPECT_LE(std::abs(v - prev), 2.0 * h / t + 1e-12) << "unlisted jump near r = " << r;
          prev = v;
        }
      }
    }
  }
}

// Cell averages of cells crossed by the shocks (straight and curved) against
// brute-force sums on an n × n subdivision (midpoints in x, a random
// stratified sample in y per column): about jump / n^1.5 ≈ 4e-6 at n = 4096,
// so a tolerance of 1e-5, well below the effect of a missing break or a
// wrong curve (1e-3 and more).
TEST(Diagonal, CellAveragesAgreeWithBruteForceSubdivision) {
  const double t = 0.3;
  for (const auto& q : {kBurgersCases[0], kBurgersCases[2], kBurgersCases[3]}) {
    auto u = make_exact<2>({"diagonal", {}}, quadrant_problem("burgers", q[0], q[1], q[2], q[3]));
    for (const Box<2>& cell : {Box<2>{{0.5, 0.5}, {0.56, 0.56}}, Box<2>{{0.62, 0.55}, {0.7, 0.63}},
                               Box<2>{{0.4, 0.58}, {0.47, 0.65}}}) {
      const int n = 4096;
      const double hx = (cell.hi[0] - cell.lo[0]) / n, hy = (cell.hi[1] - cell.lo[1]) / n;
      // Each column of samples shifted by its own random fraction of a
      // step: the shocks here are straight lines of rational slope, which a
      // plain lattice of midpoints meets in step with itself (a bias of
      // O(jump / n), 5e-5 at n = 4096, measured); shifted columns make the
      // errors of the columns independent.
      std::mt19937 rng(1);
      std::uniform_real_distribution<double> U(0.0, 1.0);
      double sum = 0.0;
      for (int i = 0; i < n; ++i) {
        const double shift = U(rng);
        for (int j = 0; j < n; ++j)
          sum += (*u)({cell.lo[0] + (i + 0.5) * hx, cell.lo[1] + (j + shift) * hy}, t);
      }
      EXPECT_NEAR(cell_average<2>(*u, cell, t), sum / (double(n) * n), 1e-5);
    }
  }
}

// A nonconvex flux on data whose line waves interact: exact away from the
// diagonal, a clear error where the waves have met.
TEST(Diagonal, NonconvexFluxThrowsPastTheInteraction) {
  auto u = make_exact<2>({"diagonal", {}}, quadrant_problem("cubic", -1.0, 0.5, 1.0, 0.0));
  EXPECT_NO_THROW((*u)({0.9, 0.1}, 0.05));
  EXPECT_THROW((*u)({0.51, 0.5}, 0.05), std::runtime_error);
}

// The four-quadrant initial data's cell averages are the states weighted by
// the areas of the cell's parts.
TEST(Quadrants, CellAverageIsAreaWeighted) {
  Spec s{"quadrants", {{"ne", 1.0}, {"nw", 2.0}, {"sw", 3.0}, {"se", 4.0},
                       {"center", std::vector<double>{0.3, 0.6}}}};
  auto u = make_initial<2>(s);
  const Box<2> cell{{0.2, 0.5}, {0.5, 0.7}};
  // x: 0.1 west, 0.2 east of 0.3; y: 0.1 south, 0.1 north of 0.6.
  const double expect = (1.0 * 0.2 * 0.1 + 2.0 * 0.1 * 0.1 + 3.0 * 0.1 * 0.1 + 4.0 * 0.2 * 0.1) / 0.06;
  EXPECT_NEAR(cell_average<2>(*u, cell, 0.0), expect, 1e-13);
  EXPECT_THROW(make_initial<2>({"quadrants", {{"ne", 1.0}, {"nw", 2.0}, {"sw", 3.0}, {"se", 4.0}}}),
               ParameterError);
}

}  // namespace
}  // namespace sphconv::reference
