// Lax–Oleinik next to the edges of a fan: the Burgers sonic fan −1 | 1 of the
// cfl-alone study (square wave −1 on [−1, 0), 1 on [0, 1), period 2).  Its
// exact solution for t < 1 is −1 on (−1, −t), x/t on the fan [−t, t], 1 on
// (t, 1), with stationary shocks at ±1.  Points within ~1e-12 outside the fan
// edges have their foot in the δ-gap next to the jump at 0, which the search
// did not cover ("no foot found" at t = 0.1, 0.3, 0.35).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

Problem sonic_problem() {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"square", {{"high", -1.0}, {"low", 1.0}, {"start", -1.0}, {"end", 0.0}, {"period", 2.0}}};
  p.domain = {"interval", {{"lo", std::vector<double>{-1.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  return p;
}

double sonic_exact(double x, double t) { return std::clamp(x / t, -1.0, 1.0); }

TEST(LaxOleinikFanEdge, EqualsTheRiemannFanNextToItsEdges) {
  auto u = make_exact<1>({"lax-oleinik", {}}, sonic_problem());
  for (double t : {0.1, 0.3, 0.35, 0.4}) {
    int checked = 0;
    for (double edge : {-t, t})
      for (double d : {1e-15, 1e-14, 1e-13, 3e-13, 7e-13, 1e-12, 1.5e-12, 3e-12, 1e-10})
        for (double x : {edge - d, edge + d}) {
          // Outside the fan the value is the constant state exactly; inside it,
          // x/t to round-off.  Within d of the edge both are 1 ± d/t.
          EXPECT_NEAR((*u)({x}, t), sonic_exact(x, t), 1e-14 + 2.0 * d / t) << "x = " << x << ", t = " << t;
          ++checked;
        }
    // Away from the edges, to round-off.
    for (double x : {-0.9, -0.5 * t, 0.0, 0.25 * t, 0.9}) EXPECT_NEAR((*u)({x}, t), sonic_exact(x, t), 1e-14) << x;
    EXPECT_EQ(checked, 36);
    // The cell averages the error norms use, over cells that straddle the edges.
    for (double edge : {-t, t}) {
      const double a = edge - 1e-3, b = edge + 1e-3;
      const double exact = edge > 0 ? (0.5 * (t * t - a * a) / t + (b - t)) : (-(-t - a) + 0.5 * (b * b - t * t) / t);
      EXPECT_NEAR(cell_integral<1>(*u, {{a}, {b}}, t), exact, 1e-15) << edge;
    }
  }
}

}  // namespace
}  // namespace sphconv::reference
