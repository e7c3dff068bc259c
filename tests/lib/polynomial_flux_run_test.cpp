// A whole 1D SPH run with the polynomial flux f = u³ − 3u on Riemann data
// −1.5 | 1.5 (a shock of speed −1.3125 attached to a fan, reference/'s
// Riemann engine) converges to the entropy solution along the theory regime
// ε = ε0 (h/h0)^0.4: the L¹ error falls at every halving of h, for the
// Godunov and the Engquist–Osher fluxes (both need the extrema of f inside
// the state interval: f' vanishes at ±1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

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

// The generic path (critical points from the companion matrix, the quotient
// polynomial's divided difference) against the named fluxes it generalises:
// polynomial [0, 0, 0.5] is Burgers (whose Godunov pair flux is a separate
// closed form), [0, 0, 0, 1] the cubic, on the same Riemann data with every
// numerical flux, at a fixed τ (the CFL-chosen τ takes the incremental
// coefficients' limit form where |v − u| < 1e-9, which Burgers' closed form
// does not, and moves τ by 1e-9): the final states agree to round-off, and a
// wrong extremum or viscosity would move them by the scheme's O(1)
// differences.
TEST(PolynomialFlux, EqualsTheNamedFluxesItGeneralises) {
  const std::string base = kCubicRiemann;
  const auto without_coefficients = [&](const std::string& flux) {
    std::string t = base;
    t.replace(t.find("flux = \"polynomial\"\ncoefficients = [0.0, -3.0, 0.0, 1.0]"),
              std::string("flux = \"polynomial\"\ncoefficients = [0.0, -3.0, 0.0, 1.0]").size(),
              "flux = \"" + flux + "\"");
    return t;
  };
  for (const std::string nf : {"godunov", "rusanov", "lax-friedrichs", "engquist-osher"})
    for (const auto& [named, coefficients] : {std::pair{"burgers", "[0.0, 0.0, 0.5]"}, {"cubic", "[0.0, 0.0, 0.0, 1.0]"}}) {
      const std::string set_nf = "discretization.numerical_flux=\"" + nf + "\"";
      const std::vector<std::string> fixed_tau{set_nf, "discretization.tau=0.0005"};
      auto with_coefficients = fixed_tau;
      with_coefficients.push_back(std::string("model.coefficients=") + coefficients);
      const RunResult a = test_scenes::run_scene_text(without_coefficients(named), fixed_tau);
      const RunResult b = test_scenes::run_scene_text(base, with_coefficients);
      ASSERT_EQ(a.steps, b.steps) << named << " " << nf;
      ASSERT_EQ(a.u.size(), b.u.size());
      double worst = 0.0;
      for (std::size_t k = 0; k < a.u.size(); ++k) worst = std::max(worst, std::abs(a.u[k] - b.u[k]));
      EXPECT_LT(worst, 1e-13) << named << " " << nf;
    }
}

}  // namespace
}  // namespace sphconv
