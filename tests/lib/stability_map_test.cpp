// Stability maps ([sweep] regime = "map"): the grid of points, and the
// classes bounded / violating / blown up.  Where the paper proves the
// maximum principle (75 i) — the uniform lattice, cfl ≤ 1 — every point of a
// map must be bounded; off the lattice the classes must tell it apart.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "lib/harness/sweep.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

// Periodic linear advection of sin 2πx at h = 0.02 (50 particles), cfl 0.5.
std::string scene(const std::string& particles, double t_end = 0.3) {
  return test_scenes::periodic_sine_advection(t_end, 0.5, particles);
}

Study map_of(const std::string& particles, const std::string& sweep, const std::string& t_end = "0.3") {
  return parse_study(toml::parse(scene(particles, std::stod(t_end)) + "[sweep]\nregime = \"map\"\n" + sweep), "<map>");
}

TEST(StabilityMap, PointsRunOverTheGridRowByRow) {
  const Study s = map_of("jittered", "x = \"cfl\"\nx_values = [0.5, 1, 2]\ny = \"discretization.jitter\"\ny_values = [0, 0.25]\n");
  ASSERT_EQ(s.point_count(), 6u);
  EXPECT_TRUE(s.rate_axes().empty());
  const auto points = sweep_points(s);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(points[i].scene.discretization.cfl, s.map_x_values[i % 3]);
    EXPECT_EQ(points[i].scene.discretization.jitter, s.map_y_values[i / 3]);
    EXPECT_EQ(points[i].scene.discretization.eps, 0.08);
  }
  const Study e = map_of("lattice", "x = \"cfl\"\nx_values = [0.5]\ny = \"eps_over_h\"\ny_values = [2, 3]\n");
  const auto pe = sweep_points(e);
  EXPECT_DOUBLE_EQ(pe[0].scene.discretization.eps, 0.04);
  EXPECT_DOUBLE_EQ(pe[1].scene.discretization.eps, 0.06);
}

TEST(StabilityMap, BadAxesAreRefusedWithTheKey) {
  auto message = [](const std::string& sweep) {
    try {
      map_of("lattice", sweep);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("x = \"speed\"\nx_values = [1]\ny = \"cfl\"\ny_values = [1]\n").find("[sweep] x: expected"), std::string::npos);
  EXPECT_NE(message("x = \"cfl\"\nx_values = [0, 1]\ny = \"eps_over_h\"\ny_values = [2]\n").find("x_values"), std::string::npos);
  EXPECT_NE(message("x = \"cfl\"\nx_values = [1]\ny = \"cfl\"\ny_values = [1]\n").find("[sweep] y"), std::string::npos);
  // A scene key is checked by the scene: jitter on lattice particles is refused.
  EXPECT_NE(message("x = \"cfl\"\nx_values = [1]\ny = \"discretization.jitter\"\ny_values = [0.5]\n").find("jitter"),
            std::string::npos);
  EXPECT_NE(message("x = \"cfl\"\nx_values = [1]\ny = \"eps_over_h\"\ny_values = [2]\nh = [0.01]\n").find("[sweep] h"),
            std::string::npos);
}

TEST(StabilityMap, OnTheLatticeUnderTheCflBoundEveryPointIsBounded) {
  const Study s = map_of("lattice", "x = \"cfl\"\nx_values = [0.25, 0.5, 1]\ny = \"eps_over_h\"\ny_values = [2, 4, 6]\n");
  const SweepOutcome o = run_sweep(s, {});
  ASSERT_EQ(o.points.size(), 9u);
  for (const auto& p : o.points) {
    EXPECT_EQ(stability_class(p), "bounded") << "cfl " << p.map_x << ", ε/h " << p.map_y << ": excess "
                                             << (p.result ? p.result->max_principle_violation : -1.0);
    ASSERT_TRUE(p.result);
    EXPECT_LE(p.result->max_principle_violation, 1e-14);
  }
}

TEST(StabilityMap, TheTheoryAxesSetEpsAndAFixedTimeStep) {
  // h/ε² sets ε = √(h / value); ε/√τ then sets the fixed τ = (ε / value)²
  // in place of the scene's CFL number.
  const Study s = map_of("lattice", "x = \"eps_over_sqrt_tau\"\nx_values = [2, 10]\ny = \"h_over_eps2\"\ny_values = [0.5, 8]\n");
  const auto points = sweep_points(s);
  ASSERT_EQ(points.size(), 4u);
  for (const auto& p : points) {
    const auto& z = p.scene.discretization;
    const double x = s.map_x_of(static_cast<std::size_t>(p.index)), y = s.map_y_of(static_cast<std::size_t>(p.index));
    EXPECT_NEAR(z.h / (z.eps * z.eps), y, 1e-13 * y);
    EXPECT_NEAR(z.eps / std::sqrt(z.tau), x, 1e-13 * x);
    EXPECT_GT(z.tau, 0.0);
  }
  const SweepOutcome o = run_sweep(map_of("lattice", "x = \"eps_over_sqrt_tau\"\nx_values = [10]\ny = \"h_over_eps2\"\ny_values = [2]\n"), {});
  ASSERT_TRUE(o.points[0].result);
  EXPECT_TRUE(std::isnan(o.points[0].cfl));  // a fixed τ: no CFL number
  EXPECT_DOUBLE_EQ(o.points[0].tau(), o.points[0].tau_fixed);
  EXPECT_DOUBLE_EQ(o.points[0].result->tau_max, o.points[0].tau_fixed);
  // The table shows the theory quantities and the CFL number the run reached.
  const std::string table = sweep_table_markdown(map_of("lattice", "x = \"eps_over_sqrt_tau\"\nx_values = [10]\ny = \"h_over_eps2\"\ny_values = [2]\n"), o);
  EXPECT_NE(table.find("| h/ε² | ε/√τ |"), std::string::npos);
  EXPECT_NE(table.find("CFL reached"), std::string::npos);
  EXPECT_NE(table.find("a fixed τ = (ε / (ε/√τ))²"), std::string::npos);
}

TEST(StabilityMap, AxesThatSetTheSameThingTwiceAreRefused) {
  auto message = [](const std::string& sweep) {
    try {
      map_of("lattice", sweep);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("x = \"eps_over_h\"\nx_values = [2]\ny = \"h_over_eps2\"\ny_values = [1]\n").find("[sweep] y: expected an axis that does not set ε"),
            std::string::npos);
  EXPECT_NE(message("x = \"cfl\"\nx_values = [1]\ny = \"eps_over_sqrt_tau\"\ny_values = [1]\n").find("[sweep] y: expected an axis that does not set the time step"),
            std::string::npos);
  EXPECT_NE(message("x = \"eps_over_sqrt_tau\"\nx_values = [1]\ny = \"eps_over_h\"\ny_values = [2]\ntau0 = 0.001\ngamma = 2\n").find("[sweep] tau0"),
            std::string::npos);
  EXPECT_NE(message("x = \"h_over_eps2\"\nx_values = [0]\ny = \"cfl\"\ny_values = [1]\n").find("x_values"), std::string::npos);
}

// The new maps where the theorem's hypotheses hold: the CFL bound (54)
// reached (the largest max_k τ (θ_k + ΣΓ_kl) C_k of any step ≤ 1), an
// E-flux, and the uniform-state equilibrium (32) exact — the lattice without
// a boundary, the forces model (θ_k n_k built from (32)), and ghost
// particles on a box, whose mirror images continue the lattice.  There
// every point must keep (75 i) to round-off.  Each map also has points
// beyond the bound, and some of them must leave it (or blow up): the classes
// tell the two sides apart, and the filter on the CFL number is needed.
void expect_bounded_where_cfl_holds(const Study& s, std::size_t at_least) {
  const SweepOutcome o = run_sweep(s, {});
  std::size_t checked = 0, beyond_and_not_bounded = 0;
  for (const auto& p : o.points) {
    if (!p.result || p.result->cfl_max > 1.0) {
      beyond_and_not_bounded += stability_class(p) != "bounded";
      continue;
    }
    ++checked;
    EXPECT_EQ(stability_class(p), "bounded") << s.title << ": x " << p.map_x << ", y " << p.map_y << ", CFL reached "
                                             << p.result->cfl_max << ": excess " << class_excess(*p.result);
    EXPECT_LE(class_excess(*p.result), 1e-14);
  }
  EXPECT_GE(checked, at_least) << s.title << ": too few points under the CFL bound to test anything";
  EXPECT_GE(beyond_and_not_bounded, 1u) << s.title << ": no point beyond the CFL bound leaves (75 i)";
}

TEST(StabilityMap, UnderTheCflBoundTheNewMapsKeepTheMaximumPrincipleWhereItIsProved) {
  // τ ≪ ε² with a fixed τ (ε/√τ up to 20) and h/ε² up to 12 (ε ≈ 2 h at
  // h = 0.02, three neighbours).
  Study fixed_tau = map_of("lattice", "x = \"eps_over_sqrt_tau\"\nx_values = [0.5, 1, 5, 20]\ny = \"h_over_eps2\"\ny_values = [0.3, 3, 12]\n");
  fixed_tau.title = "fixed τ, lattice";
  expect_bounded_where_cfl_holds(fixed_tau, 8);
  // A jump in the wall data that runs along the wall (the exact trace of an
  // oblique step), 2D box, forces and ghost particles.
  const std::string wall = R"(dimension = 2
t_end = 0.2
[domain]
shape = "box"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
[model]
flux = "linear"
velocity = [1.0, 0.5]
[initial]
kind = "riemann"
u_left = 1.0
u_right = 0.0
position = 0.3
normal = [1.0, 1.0]
[boundary]
method = "METHOD"
data = "exact-trace"
[discretization]
h = 0.05
eps = 0.1
cfl = 0.5
[exact]
kind = "linear-advection"
[sweep]
regime = "map"
x = "cfl"
x_values = [0.5, 1, 4]
y = "eps_over_h"
y_values = [2, 3]
)";
  // Polygon corners π/2, π/3, π/6 (the 30°–60°–90° triangle), forces, a
  // constant datum b = 1 entering into u0 = 0.
  const std::string polygon = R"(dimension = 2
t_end = 0.2
[domain]
shape = "polygon"
vertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.7320508075688772]]
[model]
flux = "linear"
velocity = [1.0, 0.5]
[initial]
kind = "constant"
value = 0.0
[boundary]
method = "forces"
data = "constant"
value = 1.0
[discretization]
h = 0.05
eps = 0.1
cfl = 0.5
[sweep]
regime = "map"
x = "cfl"
x_values = [0.5, 1, 4]
y = "eps_over_h"
y_values = [2, 3]
kappa_ratio = 1.0
)";
  for (const std::string method : {"forces", "ghost"}) {
    std::string text = wall;
    text.replace(text.find("METHOD"), 6, method);
    if (method == "forces") text += "kappa_ratio = 1.0\n";
    Study s = parse_study(toml::parse(text), "<wall jump>");
    s.title = "wall jump, " + method;
    expect_bounded_where_cfl_holds(s, 4);
  }
  Study corners = parse_study(toml::parse(polygon), "<polygon corners>");
  corners.title = "polygon corners, forces";
  expect_bounded_where_cfl_holds(corners, 4);
  // Particles moved by a = A sin 2πx with A = 0 stay on the lattice: the
  // moving path (judged on ũ) must keep (75 i) as the fixed one does.
  Study still = parse_study(
      toml::parse(scene("lattice").replace(scene("lattice").find("velocity = [1.0]"), 16,
                                           "velocity = [1.0]\nadvection = \"sine\"\nadvection_parameters = { amplitude = 0.0 }") +
                  "[sweep]\nregime = \"map\"\nx = \"cfl\"\nx_values = [0.5, 1, 4]\ny = \"model.advection_parameters.amplitude\"\ny_values = [0]\n"),
      "<still>");
  still.title = "advection with A = 0";
  expect_bounded_where_cfl_holds(still, 2);
}

TEST(StabilityMap, MovingParticlesAreJudgedOnTheConvexPart) {
  // a = A sin 2πx gathers the particles at x = 1/2: u grows as w(0)/w(t)
  // (far outside [min u0, max u0]), which is the exact problem's behaviour,
  // not a violation; the class is judged on ũ before the weight ratio.  At
  // A = 0.25, cfl 0.5 (h = 0.02, t = 0.3) u exceeds max u0 by ~0.1, while ũ
  // leaves its step's bounds only by the O(τ) remainder of the non-uniform
  // particles.
  std::string text = scene("lattice");
  text.replace(text.find("velocity = [1.0]"), 16, "velocity = [1.0]\nadvection = \"sine\"\nadvection_parameters = { amplitude = 0.25 }");
  const Study s = parse_study(toml::parse(text + "[sweep]\nregime = \"map\"\nx = \"cfl\"\nx_values = [0.5]\n"
                                                 "y = \"model.advection_parameters.amplitude\"\ny_values = [0.25]\n"),
                              "<moving>");
  const SweepOutcome o = run_sweep(s, {});
  ASSERT_TRUE(o.points[0].result);
  const RunResult& r = *o.points[0].result;
  EXPECT_LT(r.w_ratio_min, 0.9);
  EXPECT_GT(r.w_ratio_max, 1.1);
  EXPECT_GT(r.max_principle_violation, 0.05);
  ASSERT_TRUE(std::isfinite(r.convex_step_violation));
  EXPECT_LT(r.convex_step_violation, 0.1 * r.max_principle_violation)
      << "excess of ũ " << r.convex_step_violation << ", of u " << r.max_principle_violation;
  EXPECT_DOUBLE_EQ(class_excess(r), r.convex_step_violation);
  // The table reports w(t)/w(0) and the excess of ũ.
  const std::string table = sweep_table_markdown(s, o);
  EXPECT_NE(table.find("| min w(t)/w(0) | max w(t)/w(0) | excess of ũ |"), std::string::npos);
  // Fixed particles measure no ũ (nothing to scale): NaN, and the class is
  // judged on the data's bounds.
  const SweepOutcome f = run_sweep(map_of("lattice", "x = \"cfl\"\nx_values = [0.5]\ny = \"eps_over_h\"\ny_values = [4]\n"), {});
  EXPECT_TRUE(std::isnan(f.points[0].result->convex_step_violation));
  EXPECT_DOUBLE_EQ(class_excess(*f.points[0].result), f.points[0].result->max_principle_violation);
}

TEST(StabilityMap, TheClassesSeparateJitterAndBlowUp) {
  // Jittered particles under the CFL bound: the O(τ h/ε²) remainder of (57)
  // accumulates (measured excess ~0.1 at ε = 4h), far above round-off but
  // far below the blow-up bound; cfl = 8 blows up on the lattice at ε = 2h
  // (after ~20 steps: t = 2).
  const Study j = map_of("jittered", "x = \"cfl\"\nx_values = [0.5]\ny = \"eps_over_h\"\ny_values = [4]\n");
  const SweepOutcome oj = run_sweep(j, {});
  EXPECT_EQ(stability_class(oj.points[0]), "violating");
  EXPECT_GT(oj.points[0].result->max_principle_violation, 1e-3);
  const Study b = map_of("lattice", "x = \"cfl\"\nx_values = [8]\ny = \"eps_over_h\"\ny_values = [2]\n", "2.0");
  const SweepOutcome ob = run_sweep(b, {});
  EXPECT_EQ(stability_class(ob.points[0]), "blown-up");
  EXPECT_GT(ob.points[0].unstable_step, 0);
}

}  // namespace
}  // namespace sphconv
