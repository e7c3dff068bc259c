// Modelling only what the scene requires: without advection the solver
// builds the cell list, the pairs, their coefficients, Σ_l Γ_kl and the
// boundary terms once (lib/method/solver.hpp).  Forcing all of it to be rebuilt
// after every step, as moving particles would, must give bitwise the same
// particles: the static path leaves nothing out that the step needs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lib/harness/run.hpp"

namespace sphconv {
namespace {

RunResult run_text(const std::string& text, const std::vector<std::string>& overrides, bool rebuild) {
  toml::table t = toml::parse(text);
  for (const auto& a : overrides) apply_override(t, a, "<static path>");
  RunOptions options;
  options.rebuild_every_step = rebuild;
  options.threads = 1;
  return run_scene(parse_scene(std::move(t), "<static path>"), options);
}

void expect_static_equals_rebuilt(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const RunResult once = run_text(text, overrides, false), every = run_text(text, overrides, true);
  ASSERT_GT(once.steps, 3);
  EXPECT_EQ(once.steps, every.steps);
  EXPECT_EQ(once.tau_min, every.tau_min);
  EXPECT_EQ(once.tau_max, every.tau_max);
  ASSERT_EQ(once.u.size(), every.u.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < once.u.size(); ++k) differ += once.u[k] != every.u[k];
  EXPECT_EQ(differ, 0u) << "of " << once.u.size() << " particles";
  EXPECT_EQ(once.boundary_outflow, every.boundary_outflow);
  EXPECT_EQ(once.mass_final, every.mass_final);
}

// Manufactured 2D Burgers with V = sin(2πx) e_0 (V depends on x, not on t)
// and a t-dependent source, b = u_ex on the walls.
const std::string kManufactured = R"(dimension = 2
t_end = 0.1
[domain]
shape = "box"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
[model]
flux = "burgers"
velocity_field = "sine"
velocity_field_parameters = { amplitude = 1.0 }
source = "manufactured"
[initial]
kind = "exact"
[boundary]
method = "forces"
data = "exact-trace"
[discretization]
h = 0.05
eps = 0.18
kappa_prime = 0.18
[exact]
kind = "manufactured"
)";

TEST(StaticPath, BoundaryForcesOnABox) { expect_static_equals_rebuilt(kManufactured); }

TEST(StaticPath, GhostParticlesOnADisc) {
  std::string text = kManufactured;
  const std::string box = "shape = \"box\"\nlo = [0.0, 0.0]\nhi = [1.0, 1.0]";
  text.replace(text.find(box), box.size(), "shape = \"disc\"\ncenter = [0.5, 0.5]\nradius = 0.5");
  expect_static_equals_rebuilt(text, {"boundary.method=\"ghost\""});
}

// Periodic 2D Burgers with pairs on the fly and the global Lax–Friedrichs
// viscosity (recomputed from the pair directions at every rebuild).
TEST(StaticPath, PeriodicPairsOnTheFly) {
  const std::string text = R"(dimension = 2
t_end = 0.1
[domain]
shape = "box"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
periodic = true
[model]
flux = "burgers"
[initial]
kind = "sine"
wavenumber = [1, 1]
[discretization]
h = 0.04
eps = 0.14
pairs = "on-the-fly"
numerical_flux = "lax-friedrichs"
)";
  expect_static_equals_rebuilt(text);
  expect_static_equals_rebuilt(text, {"discretization.pairs=\"stored\"", "discretization.numerical_flux=\"godunov\""});
}

}  // namespace
}  // namespace sphconv
