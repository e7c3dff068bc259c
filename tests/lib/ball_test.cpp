// Balls (3D): lattice cells clipped to the ball are a quadrature rule of
// exact volume (4/3) π R³ whose cut cells' volumes and centroids agree with
// an independent quadrature; forces keep a uniform state at rest (32); the
// ghost layer has the weights w ((2R − r)/r)² of (20) and integrates the
// outer shell; the mass changes by the discrete boundary flux only.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "lib/method/boundary_model.hpp"
#include "lib/method/box_ball_intersection.hpp"
#include "lib/method/domain.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

// The volume and first moments of [lo, hi] ∩ {|x| < R} by another
// decomposition than the library's (sections in z): slices in x, each
// integrated over y in closed form.  The ball's chord along z through (x, y)
// is [max(z0, −t), min(z1, t)], t = √(q − y²), q = R² − x², and between the
// y where t = |z0| or |z1| each end is a side of the box or the sphere, so
// ∫ t dy = (y t + q asin(y/√q))/2, ∫ y t dy = −t³/3 and ∫ t² dy = q y − y³/3
// give every moment.  The outer integral over x is adaptive Gauss–Kronrod,
// split where those y meet the box's sides.
struct Moments {
  double volume = 0.0;
  Vec<3> first = Vec<3>::Zero();
};
std::array<double, 4> slice_moments(double x, const Vec<3>& lo, const Vec<3>& hi, double R) {
  std::array<double, 4> m{0.0, 0.0, 0.0, 0.0};
  const double q = R * R - x * x;
  if (!(q > 0.0)) return m;
  const double Y = std::sqrt(q), y0 = std::max(lo[1], -Y), y1 = std::min(hi[1], Y);
  if (!(y1 > y0)) return m;
  std::vector<double> cuts{y0, y1};
  for (double c : {lo[2], hi[2]})
    if (c * c < q)
      for (double y : {-std::sqrt(q - c * c), std::sqrt(q - c * c)})
        if (y > y0 && y < y1) cuts.push_back(y);
  std::sort(cuts.begin(), cuts.end());
  const auto t_of = [&](double y) { return std::sqrt(std::max(0.0, q - y * y)); };
  const auto T = [&](double y) { return 0.5 * (y * t_of(y) + q * std::asin(std::clamp(y / Y, -1.0, 1.0))); };
  const auto YT = [&](double y) { const double t = t_of(y); return -t * t * t / 3.0; };
  const auto TT = [&](double y) { return q * y - y * y * y / 3.0; };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (!(b > a)) continue;
    const double tm = t_of(0.5 * (a + b));
    const bool top_sphere = tm < hi[2], bottom_sphere = -tm > lo[2];
    if (!((top_sphere ? tm : hi[2]) > (bottom_sphere ? -tm : lo[2]))) continue;
    const double dy = b - a, iy = 0.5 * (b * b - a * a);
    const double it = T(b) - T(a), iyt = YT(b) - YT(a), itt = TT(b) - TT(a);
    const double L = (top_sphere ? it : hi[2] * dy) - (bottom_sphere ? -it : lo[2] * dy);
    m[0] += L;
    m[1] += x * L;
    m[2] += (top_sphere ? iyt : hi[2] * iy) - (bottom_sphere ? -iyt : lo[2] * iy);
    m[3] += 0.5 * ((top_sphere ? itt : hi[2] * hi[2] * dy) - (bottom_sphere ? itt : lo[2] * lo[2] * dy));
  }
  return m;
}
Moments moments_by_slices(const Vec<3>& lo, const Vec<3>& hi, double R) {
  using boost::math::quadrature::gauss_kronrod;
  std::vector<double> cuts{std::max(lo[0], -R), std::min(hi[0], R)};
  for (double c : {lo[2], hi[2], 0.0})
    for (double y : {lo[1], hi[1], 0.0}) {
      const double x2 = R * R - c * c - y * y;
      if (x2 > 0.0)
        for (double x : {-std::sqrt(x2), std::sqrt(x2)})
          if (x > cuts[0] && x < cuts[1]) cuts.push_back(x);
    }
  std::sort(cuts.begin(), cuts.end());
  Moments out;
  double v[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    for (int j = 0; j < 4; ++j)
      if (cuts[i + 1] > cuts[i])
        v[j] += gauss_kronrod<double, 61>::integrate([&](double x) { return slice_moments(x, lo, hi, R)[j]; }, cuts[i],
                                                     cuts[i + 1], 10, 1e-14);
  out.volume = v[0];
  out.first = Vec<3>(v[1], v[2], v[3]);
  return out;
}

TEST(Ball, CutCellsAgreeWithAnIndependentQuadrature) {
  // Random cells of side 0.1 straddling the sphere of radius 1 (centre 0).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int cut = 0;
  for (int trial = 0; trial < 24; ++trial) {
    Vec<3> d(unit(rng), unit(rng), unit(rng));
    d.normalize();
    const Vec<3> lo = d * (1.0 + 0.08 * unit(rng)) - Vec<3>::Constant(0.05), hi = lo + Vec<3>::Constant(0.1);
    const auto got = intersect_box_ball(lo, hi, Vec<3>::Zero(), 1.0);
    const Moments want = moments_by_slices(lo, hi, 1.0);
    // Relative to the cell's volume 1e-3 (measured: agreement to ~1e-14).
    EXPECT_NEAR(got.volume, want.volume, 1e-12 * 1e-3) << trial;
    if (want.volume > 1e-6) {
      ++cut;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(got.centroid[a], want.first[a] / want.volume, 1e-10) << trial << " axis " << a;
    }
  }
  EXPECT_GT(cut, 12);
  // A box inside: itself, exactly; a box outside: empty.
  const auto inside = intersect_box_ball(Vec<3>::Constant(-0.1), Vec<3>::Constant(0.1), Vec<3>::Zero(), 1.0);
  EXPECT_TRUE(inside.whole_box);
  EXPECT_EQ(inside.volume, (Vec<3>::Constant(0.2)).prod());
  EXPECT_EQ(intersect_box_ball(Vec<3>::Constant(0.9), Vec<3>::Constant(1.0), Vec<3>::Zero(), 1.0).volume, 0.0);
}

TEST(Ball, ClippedLatticeIsARuleOfExactVolumeAndCentroid) {
  for (double h : {0.1, 0.05}) {
    const Vec<3> c(0.3, -0.2, 0.1);
    const double R = 0.8;
    const auto p = make_disc_lattice<3>(c, R, h);
    double sum = 0.0;
    Vec<3> first = Vec<3>::Zero();
    for (std::size_t k = 0; k < p.size(); ++k) sum += p.w[k], first += p.w[k] * p.x[k];
    const double volume = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    // Round-off of a sum of N weights, as for the disc (measured: 1.2e-13
    // relative at h = 0.05, N = 8,000; a lost piece of a cut cell is ~h³).
    EXPECT_NEAR(sum, volume, 1e-14 * p.size()) << h;
    EXPECT_LT((first / sum - c).norm(), 1e-13) << h;  // the ball's centroid is its centre
    EXPECT_NEAR(DiscDomain<3>(c, R).volume(), volume, 1e-15 * volume);
  }
}

Solver<3> ball_solver(ParticleSet<3> p, double R, double eps, const std::string& model, double u0, double b) {
  SolverConfig<3> c;
  c.box.lo = Vec<3>::Constant(-R);
  c.box.hi = Vec<3>::Constant(R);
  c.box.periodic.fill(false);
  c.eps = eps;
  c.cfl = 0.9;
  c.velocity = std::make_shared<ConstantField<3>>(Vec<3>(1.0, -0.6, 0.3));
  const Kernel<3> kernel(c.kernel, eps);
  const auto domain = std::make_shared<DiscDomain<3>>(Vec<3>::Zero(), R);
  const auto data = [b](const Vec<3>&, double) { return b; };
  if (model == "forces") c.boundary = std::make_shared<BoundaryForces<3>>(domain, kernel, eps, data);
  else c.boundary = std::make_shared<GhostParticles<3>>(domain, kernel, data);
  std::fill(p.u.begin(), p.u.end(), u0);
  return Solver<3>(c, std::move(p), make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
}

TEST(Ball, ForcesKeepAUniformStateAtRestOnTheClippedLattice) {
  // (32) as on the disc: inside the cut-off zone θ_k ñ_k cancels the
  // interior sum; outside it every neighbour is a whole cell (κ' = ε > √3 h).
  const double h = 0.1;
  auto s = ball_solver(make_disc_lattice<3>(Vec<3>::Zero(), 1.0, h), 1.0, 3 * h, "forces", 0.7, 0.7);
  for (int n = 0; n < 5; ++n) s.step(1e9);
  double drift = 0.0;
  for (double u : s.particles().u) drift = std::max(drift, std::abs(u - 0.7));
  EXPECT_LT(drift, 1e-13);
  EXPECT_LT(s.config().boundary->equilibrium_defect(), 1e-10);
}

TEST(Ball, GhostLayerHasTheJacobianWeightsAndIntegratesTheOuterShell) {
  // Σ_G w̃ = Σ_{r_k > R − ε} w_k ((2R − r_k)/r_k)² ≈ |{R < r < R + ε}|.
  const double R = 1.0, eps = 0.2;
  const DiscDomain<3> ball(Vec<3>::Zero(), R);
  double previous = 1e9;
  for (double h : {0.1, 0.05, 0.025}) {
    const auto p = make_disc_lattice<3>(Vec<3>::Zero(), R, h);
    std::vector<MirrorImage<3>> images;
    double ghost_volume = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      images.clear();
      ball.mirror_images(p.x[k], eps, images);
      for (const auto& m : images) {
        const double r = p.x[k].norm(), q = (2 * R - r) / r;
        ghost_volume += p.w[k] * m.jacobian;
        EXPECT_NEAR(m.x.norm(), 2 * R - r, 1e-14);
        EXPECT_NEAR(m.jacobian, q * q, 1e-14);
      }
    }
    const double exact = 4.0 / 3.0 * std::numbers::pi * (std::pow(R + eps, 3) - R * R * R);
    const double error = std::abs(ghost_volume - exact) / exact;
    EXPECT_LT(error, previous) << h;
    previous = error;
  }
  EXPECT_LT(previous, 0.02);
}

TEST(Ball, GhostDefectIsMeasuredNotAssumedZero) {
  // Ghosts keep no uniform state exactly on a curved wall: the extended rule
  // (20) has a defect there, measured by equilibrium_defect() (measured:
  // 0.107 at h = 0.2 and 0.210 at h = 0.1, ε = 3h: it does not fall with h at
  // fixed ε/h, as the image cells are not the mirrored lattice's).  Forces
  // keep it to round-off on the same set (the test above).
  for (double h : {0.2, 0.1}) {
    auto s = ball_solver(make_disc_lattice<3>(Vec<3>::Zero(), 1.0, h), 1.0, 3 * h, "ghost", 0.7, 0.7);
    const double defect = s.config().boundary->equilibrium_defect();
    EXPECT_GT(defect, 1e-3) << h;
    EXPECT_LT(defect, 1.0) << h;
  }
}

TEST(Ball, MassChangesByTheDiscreteBoundaryFluxOnly) {
  // u0 = 0 inside, datum b = 1 on the sphere: mass enters where V·n < 0.
  for (const char* model : {"forces", "ghost"}) {
    auto s = ball_solver(make_disc_lattice<3>(Vec<3>::Zero(), 1.0, 0.1), 1.0, 0.3, model, 0.0, 1.0);
    const double m0 = s.particles().mass();
    double outflow = 0.0;
    for (int n = 0; n < 10; ++n) outflow += s.step(1e9).boundary_outflow;
    EXPECT_GT(s.particles().mass() - m0, 1e-3) << model;  // something entered
    EXPECT_NEAR(s.particles().mass() - m0 + outflow, 0.0, 1e-13) << model;
  }
}

// A scene on a ball: shape, centre and radius read; data with jumps refused.
TEST(Ball, SceneRunsWithForcesAndRefusesWhatIsNotImplemented) {
  const std::string scene = R"(dimension = 3
t_end = 0.05
[domain]
shape = "ball"
center = [0.0, 0.0, 0.0]
radius = 1.0
[model]
flux = "burgers"
velocity = [1.0, 0.5, 0.25]
[initial]
kind = "constant"
value = 0.7
[boundary]
method = "forces"
data = "constant"
value = 0.7
[discretization]
h = 0.1
eps = 0.3
kappa_prime = 0.3
)";
  const RunResult r = test_scenes::run_scene_text(scene);
  EXPECT_NEAR(r.weight_sum_initial, 4.0 / 3.0 * std::numbers::pi, 1e-14 * r.particles);
  EXPECT_LT(std::max(r.u_max - 0.7, 0.7 - r.u_min), 1e-13);
  EXPECT_THROW(test_scenes::run_scene_text(scene, {"initial.kind=\"riemann\"", "initial.u_left=1.0", "initial.u_right=0.0"}),
               SceneError);
  EXPECT_THROW(test_scenes::run_scene_text(scene, {"dimension=2"}), SceneError);
}

// Varying data on a ball: the initial cell averages of cells cut by the
// sphere come from reference/ball_cell, so Σ w_k ū_k = ∫_ball u0.  For the
// plane wave u0 = sin k·x on the ball of radius 1 about c that is
// sin(k·c) 4π j₁(|k|)/|k|, j₁(z) = sin z/z² − cos z/z (the weights are
// lib's, the averages reference's: their agreement to ~1e-13 of each cell is
// what the sum checks; the value at the centroid, what a ball scene took
// before, misses it by ~1e-3).  With [exact] radial-linear the norms over
// cube ∩ ball are taken (the scene was refused before).
TEST(Ball, VaryingDataAndNormsOnABall) {
  const std::string scene = R"(dimension = 3
t_end = 0.02
[domain]
shape = "ball"
center = [0.1, 0.0, 0.0]
radius = 1.0
[model]
flux = "linear"
velocity_field = "radial-linear"
velocity_field_parameters = { center = [0.1, 0.0, 0.0], scale = 1.0 }
[initial]
kind = "sine"
wavenumber = [1.0, 0.5, 0.0]
period = [2.0, 2.0, 2.0]
[boundary]
method = "forces"
data = "constant"
value = 5.0
[discretization]
h = 0.2
eps = 0.4
[exact]
kind = "radial-linear"
[errors]
loc_distance = 0.1
)";
  const RunResult r = test_scenes::run_scene_text(scene);
  const double pi = std::numbers::pi, k = pi * std::hypot(1.0, 0.5);
  const double j1 = std::sin(k) / (k * k) - std::cos(k) / k;
  EXPECT_NEAR(r.mass_initial, std::sin(pi * 0.1) * 4 * pi * j1 / k, 1e-12);
  ASSERT_TRUE(r.errors);
  EXPECT_GT(r.errors->l1, 0.0);
  EXPECT_LE(r.errors->l1_loc, r.errors->l1);
}

}  // namespace
}  // namespace sphconv
