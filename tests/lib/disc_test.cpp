// Discs: ring particle sets are quadrature rules of exact area, and the ghost
// layer across the curved wall has the weights w (2R − r)/r of (20), so that
// it integrates the annulus R < r < R + ε.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/domain.hpp"
#include "lib/particles.hpp"

namespace sphconv {
namespace {

TEST(Disc, RingWeightsSumToTheDiscArea) {
  for (double h : {0.1, 0.03, 0.01}) {
    const auto p = make_rings<2>(Vec<2>(0.3, -0.2), 1.5, h);
    EXPECT_NEAR(p.total_weight(), std::numbers::pi * 1.5 * 1.5, 1e-13 * p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto& c = p.polar_cell[k];
      EXPECT_NEAR(p.w[k], 0.5 * (c[3] - c[2]) * (c[1] * c[1] - c[0] * c[0]), 1e-15);
      const double r = (p.x[k] - Vec<2>(0.3, -0.2)).norm();
      EXPECT_GE(r, c[0] - 1e-15);  // the particle lies in its sector
      EXPECT_LE(r, c[1] + 1e-15);
    }
  }
}

TEST(Disc, GhostLayerIntegratesTheOuterAnnulus) {
  // Σ_G w̃ = Σ_{r_k > R − ε} w_k (2R − r_k)/r_k ≈ |{R < r < R + ε}| = π((R+ε)² − R²):
  // a midpoint-type rule of the image annulus, O(h) in the ring width.
  const double R = 1.0, eps = 0.1;
  const DiscDomain<2> disc(Vec<2>::Zero(), R);
  double previous = 1e9;
  for (double h : {0.02, 0.01, 0.005}) {
    const auto p = make_rings<2>(Vec<2>::Zero(), R, h);
    std::vector<MirrorImage<2>> images;
    double ghost_area = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      images.clear();
      disc.mirror_images(p.x[k], eps, images);
      for (const auto& m : images) {
        ghost_area += p.w[k] * m.jacobian;
        EXPECT_NEAR((m.x).norm(), 2 * R - p.x[k].norm(), 1e-14);  // M(x) = x̄ + y n
        EXPECT_NEAR(m.jacobian, (2 * R - p.x[k].norm()) / p.x[k].norm(), 1e-14);
      }
    }
    const double exact = std::numbers::pi * ((R + eps) * (R + eps) - R * R);
    const double error = std::abs(ghost_area - exact) / exact;
    EXPECT_LT(error, previous);
    previous = error;
  }
  EXPECT_LT(previous, 0.05);
}

TEST(Disc, LocalCoordinates) {
  const DiscDomain<2> disc(Vec<2>(1.0, 2.0), 0.5);
  const auto b = disc.nearest_boundary(Vec<2>(1.3, 2.0));
  EXPECT_NEAR(b.y, 0.2, 1e-15);
  EXPECT_NEAR((b.xbar - Vec<2>(1.5, 2.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.normal - Vec<2>(1.0, 0.0)).norm(), 0.0, 1e-15);
  // fold_back is M^-1 = M for points outside.
  EXPECT_NEAR((disc.fold_back(Vec<2>(1.7, 2.0)) - Vec<2>(1.3, 2.0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace sphconv

#include "lib/run.hpp"

namespace sphconv {
namespace {

// Rotation a = ω(−y, x) on the unit disc (a·n = 0), a Gaussian carried rigidly
// (reference/'s rotation solution), run Lagrangian (a moves the particles,
// F = 0) and Eulerian (a = 0, F(u, x) = ω(−y, x) u on fixed particles, which
// exercises the flux across the curved wall), with both boundary models: the
// L¹ error decreases under refinement and the mass balance holds.
RunResult run_disc(bool lagrangian, const std::string& method, double h) {
  std::string text = R"(dimension = 2
t_end = 0.5
[domain]
shape = "disc"
center = [0.0, 0.0]
radius = 1.0
[model]
flux = "linear"
)";
  text += lagrangian ? "velocity = [0.0, 0.0]\nadvection = \"rotation\"\nadvection_parameters = { omega = 1.0 }\n"
                     : "velocity_field = \"rotation\"\nvelocity_field_parameters = { omega = 1.0 }\n";
  text += R"([initial]
kind = "gaussian"
center = [0.0, 0.5]
width = 0.2
[boundary]
data = "exact-trace"
[exact]
kind = "rotation"
[discretization]
)";
  const double eps = 0.18 * std::pow(h / 0.05, 0.4);
  text += "h = " + std::to_string(h) + "\neps = " + std::to_string(eps) + "\nkappa_prime = " + std::to_string(eps) +
          "\n[boundary.x]\n";
  text.resize(text.size() - std::string("[boundary.x]\n").size());
  toml::table t = toml::parse(text);
  apply_override(t, "boundary.method=\"" + method + "\"", "<disc>");
  return run_scene(parse_scene(std::move(t), "<disc>"));
}

TEST(Disc, RotationConvergesLagrangianAndEulerianForBothModels) {
  for (bool lagrangian : {true, false})
    for (const std::string method : {"forces", "ghost"}) {
      double previous = 1e9;
      for (double h : {0.05, 0.025}) {
        const RunResult r = run_disc(lagrangian, method, h);
        ASSERT_TRUE(r.errors);
        EXPECT_LT(r.errors->l1, 0.9 * previous) << (lagrangian ? "Lagrangian " : "Eulerian ") << method << " h " << h;
        previous = r.errors->l1;
        EXPECT_NEAR(r.mass_final - r.mass_initial + r.boundary_outflow, 0.0, 1e-13);
      }
    }
}

}  // namespace
}  // namespace sphconv
