// Whole runs from scene text, for the tests that check a property through
// run_scene (what `sphconv run` does): the text is parsed, the overrides
// ("key=value", as --set) applied before the scene checks, and the run's
// result returned.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lib/harness/run.hpp"

namespace sphconv::test_scenes {

inline RunResult run_scene_text(const std::string& text, const std::vector<std::string>& overrides = {},
                                const std::string& name = "<test scene>") {
  toml::table t = toml::parse(text);
  for (const auto& a : overrides) apply_override(t, a, name);
  return run_scene(parse_scene(std::move(t), name));
}

// Periodic linear advection of sin 2πx on [0, 1) (V = 1, |u0| ≤ 1), h = 0.02
// (50 particles), ε = 0.08, with its exact solution: the small scene of the
// stability, instability and critical-CFL tests.  `particles` is "lattice"
// or "jittered" (jitter 0.5).
inline std::string periodic_sine_advection(double t_end, double cfl, const std::string& particles = "lattice") {
  return "dimension = 1\nt_end = " + std::to_string(t_end) + R"(
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true
[model]
flux = "linear"
velocity = [1.0]
[initial]
kind = "sine"
[discretization]
h = 0.02
eps = 0.08
cfl = )" + std::to_string(cfl) + "\nparticles = \"" + particles + "\"\n" +
         (particles == "jittered" ? "jitter = 0.5\n" : "") + R"([exact]
kind = "linear-advection"
)";
}

// reference/'s manufactured 2D problem (Burgers with V = sin(2πx) e_0, the
// source that makes u exact, b = u on ∂Ω, t = 0.2) on the domain given as a
// [domain] table, at one point of the theory regime ε = 0.16 (h/0.04)^0.4,
// κ' = ε, with boundary model `method`.
inline RunResult run_manufactured(const std::string& domain_table, const std::string& method, double h) {
  const std::string scene = "dimension = 2\nt_end = 0.2\n[domain]\n" + domain_table + R"(
[model]
flux = "burgers"
velocity_field = "sine"
velocity_field_parameters = { amplitude = 1.0 }
source = "manufactured"
[initial]
kind = "exact"
[boundary]
data = "exact-trace"
[discretization]
h = 0.04
eps = 0.16
[exact]
kind = "manufactured"
[errors]
loc_distance = 0.1
)";
  const double eps = 0.16 * std::pow(h / 0.04, 0.4);
  return run_scene_text(scene,
                        {"boundary.method=\"" + method + "\"", "discretization.h=" + std::to_string(h),
                         "discretization.eps=" + std::to_string(eps), "discretization.kappa_prime=" + std::to_string(eps)},
                        "<manufactured>");
}

}  // namespace sphconv::test_scenes
