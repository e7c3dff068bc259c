// A whole 1D SPH run with the polynomial flux f = u³ − 3u on Riemann data
// −1.5 | 1.5 (a shock of speed −1.3125 attached to a fan, reference/'s
// Riemann engine) converges to the entropy solution along the theory regime
// ε = ε0 (h/h0)^0.4: the L¹ error falls at every halving of h, for the
// Godunov and the Engquist–Osher fluxes (both need the extrema of f inside
// the state interval: f' vanishes at ±1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

const char* kCubicRiemann = R"(
dimension = 1
t_end = 0.2
[domain]
shape = "interval"
lo = [-1.0]
hi = [1.0]
[model]
flux = "polynomial"
coefficients = [0.0, -3.0, 0.0, 1.0]
[initial]
kind = "riemann"
u_left = -1.5
u_right = 1.5
position = 0.0
[boundary]
method = "ghost"
data = "exact-trace"
[discretization]
h = 0.008
eps = 0.06
cfl = 0.5
[exact]
kind = "riemann"
)";

TEST(PolynomialFlux, SphConvergesToTheCompoundWaveOfTheCubic) {
  for (const std::string nf : {"godunov", "engquist-osher"}) {
    double previous = INFINITY;
    for (double h : {0.008, 0.004, 0.002}) {
      const double eps = 0.06 * std::pow(h / 0.008, 0.4);
      const RunResult r = test_scenes::run_scene_text(
          kCubicRiemann, {"discretization.h=" + std::to_string(h), "discretization.eps=" + std::to_string(eps),
                          "discretization.numerical_flux=\"" + nf + "\""});
      ASSERT_TRUE(r.errors.has_value());
      // ε^0.4 → the error of a shock falls like ~ε; 0.9 leaves room for the
      // measured factors (0.8 per halving at these h).
      EXPECT_LT(r.errors->l1, 0.9 * previous) << nf << " h = " << h;
      previous = r.errors->l1;
    }
    EXPECT_LT(previous, 0.06) << nf;
  }
}

}  // namespace
}  // namespace sphconv
