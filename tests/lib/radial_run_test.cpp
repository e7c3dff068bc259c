// Runs with radial fluxes on the disc and with the rotating frame's exact
// solutions:
//  - outflow everywhere (V = x − c): the BLN datum is lost, so two runs with
//    different data should give the same particles.  With the Godunov flux a
//    wall term g(s, u_k, b) is s f(u_k) whatever b where its direction has
//    s > 0 (the upwind state); where every wall term has s > 0 the runs
//    agree to the last bit, with the CFL-chosen τ and with a fixed τ, and
//    where the discrete normals of some terms do not, b changes u in the
//    boundary layer only (the two tests below say which sets and why);
//  - inflow everywhere (V = −(x − c)): the datum is attained and the error
//    against reference/'s radial-linear solution falls with h;
//  - the unit radial field, a box, and radial terms: errors fall with h, and
//    two terms V/2 are the one-term run;
//  - the rotating frame F = R(ωt)(f, f): errors against rotating-translation
//    (f = u) and rotating-plane-wave (Burgers Riemann data) fall with h.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

std::string disc_scene(double scale, const std::string& method, const std::string& flux, const std::string& initial,
                       double b, const std::string& exact, const std::string& step = "cfl = 0.5") {
  return R"(dimension = 2
t_end = 0.3
[domain]
shape = "disc"
center = [0.0, 0.0]
radius = 1.0
[model]
flux = ")" + flux + R"("
velocity_field = "radial-linear"
velocity_field_parameters = { center = [0.1, -0.05], scale = )" + std::to_string(scale) + R"( }
[initial]
)" + initial + R"(
[boundary]
method = ")" + method + R"("
data = "constant"
value = )" + std::to_string(b) + R"(
[discretization]
h = 0.08
eps = 0.24
)" + step + R"(
numerical_flux = "godunov"
)" + exact + "\n";
}

const std::string gaussian = "kind = \"gaussian\"\ncenter = [0.2, 0.1]\nwidth = 0.3\nbase = 0.5";

// Two outflow runs whose data differ by 3.2, κ' = ε = 0.24, h = 0.08, t = 0.3.
struct LostPair {
  RunResult a, b;
};
LostPair lost_pair(const std::string& method, const std::string& particles, const std::string& flux,
                   const std::string& step) {
  const std::string disc = step + "\nparticles = \"" + particles + "\"\nkappa_prime = 0.24";
  // Burgers: u > 0 leaves through every wall (s u > 0), and b >= −u is
  // lost; b = −0.2 and 3 both are.
  return {test_scenes::run_scene_text(disc_scene(1.0, method, flux, gaussian, -0.2, "", disc)),
          test_scenes::run_scene_text(disc_scene(1.0, method, flux, gaussian, 3.0, "", disc))};
}

double wall_distance(const RunResult& r, std::size_t k) { return 1.0 - std::hypot(r.x[2 * k], r.x[2 * k + 1]); }

// Bitwise: every wall term sees V·n > 0.  Forces on the clipped lattice:
// each θ_k ñ_k of (32) points outward (the interior sums vanish by symmetry
// outside the cut-off zone, docs/boundaries.md), so V(x_k)·ñ_k > 0 and
// Godunov's g(V·ñ, u_k, b) is (V·ñ) f(u_k); ghosts on rings: every
// real–ghost pair has s_kl > 0 here.  The CFL τ then sees no b either.
TEST(RadialRun, LostDatumDoesNotChangeTheParticles) {
  for (const auto& [method, particles] : {std::pair<std::string, std::string>{"forces", "lattice"}, {"ghost", "rings"}})
    for (const std::string flux : {"linear", "burgers"})
      for (const std::string step : {"cfl = 0.5", "tau = 0.01"}) {
        const auto [a, b] = lost_pair(method, particles, flux, step);
        ASSERT_EQ(a.u.size(), b.u.size());
        EXPECT_EQ(a.steps, b.steps);
        std::size_t differ = 0;
        for (std::size_t k = 0; k < a.u.size(); ++k) differ += a.u[k] != b.u[k];
        EXPECT_EQ(differ, 0u) << method << " " << particles << " " << flux << " " << step;
      }
}

// The scheme's boundary-layer effect: forces on rings (the ring set's own
// defect Σ_l w_l A_kl ≠ 0 turns some ñ_k of (32) inward, V·ñ_k < 0 at 118 of
// the 529 particles here, and those terms take b in) and ghosts on the
// clipped lattice (27 particles within 0.04 of the wall: nearly tangential
// pairs with the ghosts of their neighbours, where s_kl = V·d/|d| < 0 since
// V, about c off the disc's centre, is not normal to the wall; with c at the
// centre these runs are bitwise equal).  The lost datum then changes u in
// the layer only (y < κ' + ε, resp. y < ε): outflow carries nothing inward,
// so with a fixed τ the particles beyond it are bitwise equal, and with the
// CFL τ (whose value moves by round-off) equal to 1e-14.  Burgers with the
// CFL τ is left out: the incremental coefficients of the terms with s < 0
// see b (sup |φ'| over [u, b]), so τ, hence every particle, changes (forces
// on rings: 10 against 29 steps for b = −0.2 and 3; ghosts on the lattice:
// the same 12 steps, u beyond the layer moved by 5e-7).
TEST(RadialRun, LostDatumChangesOnlyTheBoundaryLayer) {
  for (const auto& [method, particles, layer] :
       {std::tuple<std::string, std::string, double>{"forces", "rings", 0.48}, {"ghost", "lattice", 0.24}})
    for (const std::string flux : {"linear", "burgers"})
      for (const std::string step : {"cfl = 0.5", "tau = 0.01"}) {
        if (flux == "burgers" && step == "cfl = 0.5") continue;
        const auto [a, b] = lost_pair(method, particles, flux, step);
        ASSERT_EQ(a.u.size(), b.u.size());
        EXPECT_EQ(a.steps, b.steps);
        std::size_t in_layer = 0;
        double outside = 0.0;
        for (std::size_t k = 0; k < a.u.size(); ++k) {
          if (wall_distance(a, k) < layer) in_layer += a.u[k] != b.u[k];
          else outside = std::max(outside, std::abs(a.u[k] - b.u[k]));
        }
        EXPECT_GT(in_layer, 0u) << method << " " << particles;  // the effect is there (else the bitwise test applies)
        EXPECT_LE(outside, step == "tau = 0.01" ? 0.0 : 1e-14) << method << " " << particles << " " << flux << " " << step;
      }
}

// The datum is felt once it enters: inflow (s < 0) with b = −0.2 or 3.
TEST(RadialRun, AttainedDatumChangesTheParticles) {
  for (const std::string method : {"forces", "ghost"}) {
    const auto c = test_scenes::run_scene_text(disc_scene(-1.0, method, "linear", gaussian, -0.2, ""));
    const auto d = test_scenes::run_scene_text(disc_scene(-1.0, method, "linear", gaussian, 3.0, ""));
    std::size_t differ = 0;
    for (std::size_t k = 0; k < c.u.size(); ++k) differ += std::abs(c.u[k] - d.u[k]) > 0.1;
    EXPECT_GT(differ, c.u.size() / 4) << method;
  }
}

TEST(RadialRun, InflowConvergesToTheAttainedDatum) {
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e300;
    for (double h : {0.08, 0.04}) {
      const double eps = 0.24 * std::pow(h / 0.08, 0.4);
      const auto r = test_scenes::run_scene_text(disc_scene(-1.0, method, "linear", gaussian, 0.5, "[exact]\nkind = \"radial-linear\""),
                                                 {"discretization.h=" + std::to_string(h), "discretization.eps=" + std::to_string(eps),
                                                  "discretization.kappa_prime=" + std::to_string(eps)});
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1, 0.85 * previous) << method << " h = " << h;
      previous = r.errors->l1;
    }
  }
}

// Inflow grows u as e^{d t} (the wall's datum b = 0.5 amplified by
// (R/|x − c|)^d): a correct run to t = 1.5 reaches u ≈ 19 from data of size
// 1.5.  The blow-up bound counts the growth div V f(u) allows (solver.cpp);
// without that term both models were stopped at t ≈ 1.35 as blow-ups
// (u = 15.0 > 10 × 1.49).
TEST(RadialRun, CompressiveInflowGrowsWithoutBeingTakenForABlowUp) {
  for (const std::string method : {"forces", "ghost"}) {
    const auto r = test_scenes::run_scene_text(disc_scene(-1.0, method, "linear", gaussian, 0.5, ""),
                                               {"t_end=1.5", "discretization.h=0.04", "discretization.eps=0.12",
                                                "discretization.kappa_prime=0.12"});
    EXPECT_GT(r.u_max, 15.0) << method;
    EXPECT_GE(r.admissible_bound, r.u_max) << method;
  }
}

// The unit radial field V = (x − c)/|x − c| (outflow, b = 5 lost) against
// reference/'s radial solution, which empties the disc r < t about c: L¹
// 0.193 → 0.152 (forces) and 0.108 → 0.089 (ghosts) from h = 0.08 to 0.04
// (the field's jump at c and the kink r = t slow it).
TEST(RadialRun, UnitRadialOutflowConverges) {
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e300;
    for (double h : {0.08, 0.04}) {
      const double eps = 0.24 * std::pow(h / 0.08, 0.4);
      std::string scene = disc_scene(1.0, method, "linear", gaussian, 5.0, "[exact]\nkind = \"radial\"");
      scene.replace(scene.find("\"radial-linear\""), 15, "\"radial\"");
      const auto r = test_scenes::run_scene_text(scene, {"discretization.h=" + std::to_string(h), "discretization.eps=" + std::to_string(eps),
                                                         "discretization.kappa_prime=" + std::to_string(eps)});
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1, 0.9 * previous) << method << " h = " << h;
      previous = r.errors->l1;
    }
  }
}

// On a box: Burgers with constant data u0 = 0.7 under V = x − c, c = (0.2, 0.1)
// inside [−1, 1]², outflow at every wall with the lost datum b = −0.3:
// u = 0.7/(1 + 0.7 t) everywhere.  L¹ 0.0053 → 0.0021 (ghosts) and
// 0.148 → 0.067 (forces) from h = 0.1 to 0.05 (ε = κ' = 3h).
TEST(RadialRun, BurgersOnABoxConverges) {
  const std::string box = R"(dimension = 2
t_end = 0.3
[domain]
shape = "box"
lo = [-1.0, -1.0]
hi = [1.0, 1.0]
[model]
flux = "burgers"
velocity_field = "radial-linear"
velocity_field_parameters = { center = [0.2, 0.1], scale = 1.0 }
[initial]
kind = "constant"
value = 0.7
[boundary]
data = "constant"
value = -0.3
[discretization]
cfl = 0.5
h = 0.1
[exact]
kind = "radial-linear"
)";
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e300;
    for (double h : {0.1, 0.05}) {
      const auto r = test_scenes::run_scene_text(box, {"boundary.method=\"" + method + "\"", "discretization.h=" + std::to_string(h),
                                                       "discretization.eps=" + std::to_string(3 * h),
                                                       "discretization.kappa_prime=" + std::to_string(3 * h)});
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1, 0.6 * previous) << method << " h = " << h;
      previous = r.errors->l1;
    }
  }
}

// A radial field as the velocity_field of [[model.terms]]: two terms
// (x − c)/2 u²/2 are the one-term run with V = x − c, to round-off (the
// pair sums are taken in another order), with both boundary models.
TEST(RadialRun, RadialTermsAreTheOneTermRun) {
  for (const std::string method : {"forces", "ghost"}) {
    const std::string one = disc_scene(1.0, method, "burgers", gaussian, 0.0, "", "tau = 0.01");
    std::string two = one;
    const std::string model = "[model]\nflux = \"burgers\"\nvelocity_field = \"radial-linear\"\n"
                              "velocity_field_parameters = { center = [0.1, -0.05], scale = 1.000000 }\n";
    ASSERT_NE(two.find(model), std::string::npos);
    std::string term = "[[model.terms]]\nflux = \"burgers\"\nvelocity_field = \"radial-linear\"\n"
                       "velocity_field_parameters = { center = [0.1, -0.05], scale = 0.5 }\n";
    two.replace(two.find(model), model.size(), "[model]\n" + term + term);
    const auto a = test_scenes::run_scene_text(one), b = test_scenes::run_scene_text(two);
    ASSERT_EQ(a.u.size(), b.u.size());
    double diff = 0.0;
    for (std::size_t k = 0; k < a.u.size(); ++k) diff = std::max(diff, std::abs(a.u[k] - b.u[k]));
    EXPECT_LT(diff, 1e-12) << method;
    EXPECT_EQ(a.steps, b.steps);
  }
}

std::string rotating_frame(const std::string& flux, const std::string& initial, const std::string& exact, double h) {
  return R"(dimension = 2
t_end = 0.6
[domain]
shape = "box"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
[model]
[[model.terms]]
flux = ")" + flux + R"("
velocity_field = "rotating"
velocity_field_parameters = { omega = 1.0 }
[[model.terms]]
flux = ")" + flux + R"("
velocity_field = "rotating"
velocity_field_parameters = { omega = 1.0 }
[initial]
)" + initial + R"(
[boundary]
method = "ghost"
data = "exact-trace"
[discretization]
h = )" + std::to_string(h) + R"(
eps = )" + std::to_string(3 * h) + R"(
cfl = 0.5
[exact]
kind = ")" + exact + "\"\n";
}

TEST(RadialRun, RotatingFrameConvergesToItsExactSolutions) {
  for (const auto& [flux, initial, exact] :
       {std::tuple<std::string, std::string, std::string>{"linear", gaussian, "rotating-translation"},
        {"burgers", "kind = \"riemann\"\nu_left = 1.0\nu_right = 0.0\nposition = 0.4\nnormal = [1.0, 0.0]",
         "rotating-plane-wave"}}) {
    double previous = 1e300;
    for (double h : {0.04, 0.02}) {
      const auto r = test_scenes::run_scene_text(rotating_frame(flux, initial, exact, h));
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1, 0.8 * previous) << exact << " h = " << h;
      previous = r.errors->l1;
    }
  }
}

}  // namespace
}  // namespace sphconv
