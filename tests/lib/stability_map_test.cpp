// Stability maps ([sweep] regime = "map"): the grid of points, and the
// classes bounded / violating / blown up.  Where the paper proves the
// maximum principle (75 i) — the uniform lattice, cfl ≤ 1 — every point of a
// map must be bounded; off the lattice the classes must tell it apart.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "lib/harness/sweep.hpp"

namespace sphconv {
namespace {

// Periodic linear advection of sin 2πx at h = 0.02 (50 particles).
std::string scene(const std::string& particles) {
  return std::string(R"(dimension = 1
t_end = 0.3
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
cfl = 0.5
particles = ")") + particles + "\"\n" + (particles == "jittered" ? "jitter = 0.5\n" : "") + R"([exact]
kind = "linear-advection"
)";
}

Study map_of(const std::string& particles, const std::string& sweep, const std::string& t_end = "0.3") {
  std::string text = scene(particles);
  text.replace(text.find("t_end = 0.3"), 11, "t_end = " + t_end);
  return parse_study(toml::parse(text + "[sweep]\nregime = \"map\"\n" + sweep), "<map>");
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
