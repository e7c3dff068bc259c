// Discs: ring particle sets are quadrature rules of exact area, and the ghost
// layer across the curved wall has the weights w (2R − r)/r of (20), so that
// it integrates the annulus R < r < R + ε.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/method/boundary_model.hpp"
#include "lib/method/domain.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"
#include "reference/clipped.hpp"
#include "reference/initial_fields.hpp"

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

TEST(Disc, ClippedLatticeIsARuleOfExactAreaAndCentroids) {
  // Each weight is |B_k ∩ Ω| and each position the centroid of B_k ∩ Ω: both
  // checked against reference/'s adaptive quadrature of the clipped cell (an
  // independent computation: split Gauss–Kronrod to 1e-12, not the closed
  // form).  Cells inside the disc keep the lattice's centre.
  const Vec<2> c(0.3, -0.2);
  const double R = 0.7;
  const auto shape = reference::disc_shape(c[0], c[1], R);
  // h = 0.2: 2R/h = 7 cells per axis, odd, so the middle column's end cells
  // have a side tangent to the circle (they held their whole area before the
  // tangency was handled: Σ w = πR² + 9.6e-4).
  for (double h : {0.1, 0.037, 0.2}) {
    Vec<2> dx;
    const auto p = make_disc_lattice<2>(c, R, h, &dx);
    EXPECT_NEAR(p.total_weight(), std::numbers::pi * R * R, 1e-14 * p.size());
    std::size_t clipped = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const reference::Box<2> box{{p.cell_lo[k][0], p.cell_lo[k][1]}, {p.cell_hi[k][0], p.cell_hi[k][1]}};
      const double area = reference::clipped_volume(box, shape);
      ASSERT_NEAR(p.w[k], area, 1e-11 * dx.prod()) << k;
      const reference::AffineField<2> x0({1.0, 0.0}, {0.0, 0.0}, 0.0), x1({0.0, 1.0}, {0.0, 0.0}, 0.0);
      const Vec<2> centroid(reference::cell_integral_clipped(x0, box, shape, 0.0) / area,
                            reference::cell_integral_clipped(x1, box, shape, 0.0) / area);
      ASSERT_LT((p.x[k] - centroid).norm(), 1e-9 * h) << k;
      ASSERT_LE((p.x[k] - c).norm(), R) << k;  // B_k ∩ Ω is convex: its centroid is in Ω
      if (p.w[k] < dx.prod()) ++clipped;
      else EXPECT_EQ(p.x[k], Vec<2>(0.5 * (p.cell_lo[k] + p.cell_hi[k])));
    }
    EXPECT_GT(clipped, 0u);
  }
}

// A uniform state u = 0.7 = b under boundary forces (36) on a disc, Burgers
// with Godunov, constant oblique V (inflow and outflow through the wall).
Solver<2> disc_forces_solver(ParticleSet<2> p, double R, double eps, double kappa_prime) {
  SolverConfig<2> c;
  c.box.lo = Vec<2>::Constant(-R);
  c.box.hi = Vec<2>::Constant(R);
  c.box.periodic.fill(false);
  c.eps = eps;
  c.cfl = 0.9;
  c.velocity = std::make_shared<ConstantField<2>>(Vec<2>(1.0, -0.6));
  const Kernel<2> kernel(c.kernel, eps);
  c.boundary = std::make_shared<BoundaryForces<2>>(std::make_shared<DiscDomain<2>>(Vec<2>::Zero(), R), kernel, kappa_prime,
                                                   [](const Vec<2>&, double) { return 0.7; });
  std::fill(p.u.begin(), p.u.end(), 0.7);
  return Solver<2>(c, std::move(p), make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
}

TEST(Disc, ForcesKeepAUniformStateAtRestOnTheClippedLattice) {
  // (32): inside the cut-off zone θ_k ñ_k cancels the interior sum; outside
  // it every neighbour is a whole lattice cell (κ' > √2 h), so Σ_l w_l A_kl
  // vanishes by the lattice's symmetry.  The curved wall changes nothing.
  for (double h : {0.05, 0.02}) {
    auto s = disc_forces_solver(make_disc_lattice<2>(Vec<2>::Zero(), 1.0, h), 1.0, 4 * h, 4 * h);
    for (int n = 0; n < 10; ++n) s.step(1e9);
    double drift = 0.0;
    for (double u : s.particles().u) drift = std::max(drift, std::abs(u - 0.7));
    EXPECT_LT(drift, 1e-13) << h;
    EXPECT_LT(s.config().boundary->equilibrium_defect(), 1e-10) << h;  // Σ w 2A ~ 1/ε: relative 1e-12
  }
}

TEST(Disc, OnRingSetsTheUniformStateMovesOnlyByTheInteriorSum) {
  // Ring sets are not lattices: Σ_l w_l A_kl ≠ 0 (the rings' counts differ,
  // so a particle's neighbourhood is not symmetric).  (32) then says exactly
  // how the uniform state moves in one step: not at all inside the cut-off
  // zone (θ_k ñ_k cancels it), and by −τ F(u)·Σ_l w_l 2 A_kl outside, the
  // sum taken here by brute force over all pairs.
  const double R = 1.0, h = 0.05, eps = 0.15, kappa_prime = 0.15;
  auto s = disc_forces_solver(make_rings<2>(Vec<2>::Zero(), R, h), R, eps, kappa_prime);
  const ParticleSet<2> before = s.particles();  // in the solver's order
  const double tau = s.step(1e9).tau;
  const auto& after = s.particles();
  const Kernel<2> W(KernelKind::wendland_c2, eps);
  const Vec<2> F = 0.5 * 0.7 * 0.7 * Vec<2>(1.0, -0.6);  // F(u) = V u²/2
  double largest_motion = 0.0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    ASSERT_EQ(after.id[k], before.id[k]);
    Vec<2> sum = Vec<2>::Zero();
    double scale = 0.0;
    for (std::size_t l = 0; l < before.size(); ++l)
      if (l != k && (before.x[k] - before.x[l]).norm() < eps) {
        sum += before.w[l] * 2.0 * W.gradient(before.x[k] - before.x[l]);
        scale += before.w[l] * 2.0 * W.gradient(before.x[k] - before.x[l]).norm();
      }
    const double y = R - before.x[k].norm();
    const double predicted = y < kappa_prime + eps ? 0.0 : -tau * F.dot(sum);
    ASSERT_NEAR(after.u[k] - 0.7, predicted, 1e-13 * tau * F.norm() * scale) << "particle " << before.id[k] << " y " << y;
    largest_motion = std::max(largest_motion, std::abs(predicted));
  }
  EXPECT_GT(largest_motion, 1e-6);  // the ring set's own defect, far above round-off
  RecordProperty("ring_uniform_state_motion_per_step", std::to_string(largest_motion));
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

#include "lib/harness/run.hpp"

namespace sphconv {
namespace {

// Rotation a = ω(−y, x) on the unit disc (a·n = 0), a Gaussian carried rigidly
// (reference/'s rotation solution), run Lagrangian (a moves the particles,
// F = 0) and Eulerian (a = 0, F(u, x) = ω(−y, x) u on fixed particles, which
// exercises the flux across the curved wall), with both boundary models: the
// L¹ error decreases under refinement and the mass balance holds.
RunResult run_disc(bool lagrangian, const std::string& method, double h, const std::string& particles = "rings") {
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
  text += "h = " + std::to_string(h) + "\neps = " + std::to_string(eps) + "\nkappa_prime = " + std::to_string(eps) + "\n";
  return test_scenes::run_scene_text(
      text, {"boundary.method=\"" + method + "\"", "discretization.particles=\"" + particles + "\""}, "<disc>");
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

TEST(Disc, EulerianRotationConvergesOnTheClippedLatticeForBothModels) {
  // The same problem on lattice cells clipped to the disc (the wall cuts
  // cells instead of following ring edges); Eulerian only, since a rotated
  // clipped cell is no longer a box ∩ disc.
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e9;
    for (double h : {0.05, 0.025}) {
      const RunResult r = run_disc(false, method, h, "lattice");
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1, 0.9 * previous) << method << " h " << h;
      previous = r.errors->l1;
      EXPECT_NEAR(r.mass_final - r.mass_initial + r.boundary_outflow, 0.0, 1e-13);
    }
  }
}

// Counts the builds of the ghost layer it wraps.
class CountingGhosts final : public BoundaryModel<2> {
 public:
  explicit CountingGhosts(std::shared_ptr<GhostParticles<2>> g) : g_(std::move(g)) {}
  std::string name() const override { return "counting ghosts"; }
  void build(const ParticleSet<2>& p, const PairGeometry<2>& pairs, PairTerms& terms, OneSidedTerms& one_sided) override {
    ++builds;
    g_->build(p, pairs, terms, one_sided);
  }
  void update(const VectorField<2>& V, double t, OneSidedTerms& one_sided) const override { g_->update(V, t, one_sided); }
  double equilibrium_defect() const override { return g_->equilibrium_defect(); }
  int builds = 0;

 private:
  std::shared_ptr<GhostParticles<2>> g_;
};

TEST(Disc, GhostsAreRebuiltWhenParticlesMoveAndKeptWhenTheyDoNot) {
  // Fixed particles: one build for the whole run.  Moving particles (the
  // rotation a = ω(−y, x)): one more build after every step, and the ghost
  // layer then equals that of a fresh solver on the moved particles — same
  // real–ghost pairs, same coefficients 2 w̃ |A| and directions (45).
  const double R = 1.0, eps = 0.2;
  const Kernel<2> kernel(KernelKind::wendland_c2, eps);
  auto make = [&](ParticleSet<2> p, bool moving, std::shared_ptr<CountingGhosts>* counter) {
    SolverConfig<2> c;
    c.box.lo = Vec<2>::Constant(-R);
    c.box.hi = Vec<2>::Constant(R);
    c.box.periodic.fill(false);
    c.eps = eps;
    c.cfl = 0.5;
    c.velocity = std::make_shared<ConstantField<2>>(Vec<2>(0.3, 0.1));
    if (moving) c.advection = std::make_shared<RotationField<2>>(1.0, Vec<2>::Zero());
    auto ghosts = std::make_shared<GhostParticles<2>>(std::make_shared<DiscDomain<2>>(Vec<2>::Zero(), R), kernel,
                                                      [](const Vec<2>& x, double) { return 0.5 + 0.2 * x[0]; });
    *counter = std::make_shared<CountingGhosts>(ghosts);
    c.boundary = *counter;
    return Solver<2>(c, std::move(p), make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
  };
  auto p0 = make_rings<2>(Vec<2>::Zero(), R, 0.05);
  for (std::size_t k = 0; k < p0.size(); ++k) p0.u[k] = 0.5 + 0.2 * p0.x[k][0];
  for (bool moving : {false, true}) {
    std::shared_ptr<CountingGhosts> counter;
    auto s = make(p0, moving, &counter);
    for (int n = 0; n < 5; ++n) s.step(1e9);
    EXPECT_EQ(counter->builds, moving ? 6 : 1) << (moving ? "moving" : "fixed");
    if (!moving) continue;
    // Per particle (by creation id): Σ over its ghost pairs of coef·s, s = V·n.
    auto per_particle = [](const Solver<2>& sv) {
      std::vector<double> v(sv.particles().size(), 0.0);
      const auto& t = sv.boundary_terms();
      for (std::size_t i = 0; i < t.size(); ++i) v[sv.particles().id[t.k[i]]] += t.coef[i] * t.s[i];
      return v;
    };
    std::shared_ptr<CountingGhosts> fresh_counter, initial_counter;
    auto fresh = make(s.particles(), true, &fresh_counter);
    auto initial = make(p0, true, &initial_counter);
    ASSERT_EQ(s.boundary_terms().size(), fresh.boundary_terms().size());
    const auto moved = per_particle(s), rebuilt = per_particle(fresh), before = per_particle(initial);
    double scale = 0.0, vs_fresh = 0.0, vs_initial = 0.0;
    for (std::size_t j = 0; j < moved.size(); ++j) {
      scale = std::max(scale, std::abs(rebuilt[j]));
      vs_fresh = std::max(vs_fresh, std::abs(moved[j] - rebuilt[j]));
      vs_initial = std::max(vs_initial, std::abs(moved[j] - before[j]));
    }
    EXPECT_LT(vs_fresh, 1e-12 * scale);
    // The layer moved with the particles: each particle's n turned by the
    // angle it turned (about 5 τ), so coef·V·n changed.
    EXPECT_GT(vs_initial, 1e-3 * scale);
    RecordProperty("ghost_layer_change_after_5_steps", std::to_string(vs_initial / scale));
  }
}

}  // namespace
}  // namespace sphconv
