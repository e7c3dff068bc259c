// Whole 2D runs with a flux of several terms, F = Σ_j V_j f_j(u)
// (lib/method/terms_kernel.hpp against the one-term kernel):
//  - F = (f(u), f(u)) written as two terms, V_1 = e_1 and V_2 = e_2, is the
//    one-term run with V = (1, 1): the same φ = (n_x + n_y) f along every pair,
//    so the particles agree to round-off, for every numerical flux and f
//    (burgers, the polynomial u³ − 3u, sine), on a periodic box and on a
//    walled box with both boundary models (the one-sided terms' stride-J directions);
//  - the KPP flux F = (sin u, cos u) conserves mass to round-off on a periodic box;
//  - the rotating frame, each V_j(t) = R(ωt) e_j, is refused on the fly and
//    runs with stored pairs; with linear terms it is a translation along a circle;
//  - a scene with one [[model.terms]] entry is the flux + velocity scene, to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

enum class Walls { periodic, forces, ghost };

SolverConfig<2> base_config(Walls walls, double h) {
  SolverConfig<2> c;
  c.box.periodic = {walls == Walls::periodic, walls == Walls::periodic};
  c.eps = 2.5 * h;
  c.tau = 0.2 * h;  // fixed: both runs take the same steps
  if (walls != Walls::periodic) {
    auto domain = std::make_shared<BoxDomain<2>>(c.box);
    const Kernel<2> kernel(c.kernel, c.eps);
    const BoundaryData<2> b = [](const Vec<2>& x, double) { return 0.3 + 0.2 * x[0]; };
    if (walls == Walls::forces) c.boundary = std::make_shared<BoundaryForces<2>>(domain, kernel, c.eps, b);
    else c.boundary = std::make_shared<GhostParticles<2>>(domain, kernel, b);
  }
  return c;
}

ParticleSet<2> initial(const PeriodicBox<2>& box, double h) {
  ParticleSet<2> p = make_lattice(box, h);
  for (std::size_t k = 0; k < p.size(); ++k)
    p.u[k] = 0.5 + std::sin(2.0 * std::numbers::pi * p.x[k][0]) * std::cos(2.0 * std::numbers::pi * p.x[k][1]);
  return p;
}

// u by particle id after `steps` steps.
std::vector<double> final_u(Solver<2>& s, int steps) {
  for (int i = 0; i < steps; ++i) s.step(1e9);
  std::vector<double> u(s.particles().size());
  for (std::size_t k = 0; k < u.size(); ++k) u[s.particles().id[k]] = s.particles().u[k];
  return u;
}

TEST(Terms, TwoEqualTermsAreTheOneTermRunWithTheSummedVelocity) {
  const double h = 1.0 / 20;
  const TermFluxChoice cubic{FluxKind::polynomial, {0.0, -3.0, 0.0, 1.0}};
  for (const auto& [f1, term] : {std::pair{FluxChoice{FluxKind::burgers}, TermFluxChoice{FluxKind::burgers}},
                                 std::pair{FluxChoice{FluxKind::polynomial, 1.0, NumericalFluxKind::godunov,
                                                      {0.0, -3.0, 0.0, 1.0}},
                                           cubic},
                                 std::pair{FluxChoice{FluxKind::sine}, TermFluxChoice{FluxKind::sine}}})
    for (NumericalFluxKind nf : {NumericalFluxKind::godunov, NumericalFluxKind::rusanov,
                                 NumericalFluxKind::lax_friedrichs, NumericalFluxKind::engquist_osher})
      for (Walls walls : {Walls::periodic, Walls::forces, Walls::ghost}) {
        SolverConfig<2> one = base_config(walls, h);
        one.velocity = std::make_shared<ConstantField<2>>(Vec<2>(1.0, 1.0));
        FluxChoice c1 = f1;
        c1.numerical_flux = nf;
        Solver<2> s1(one, initial(one.box, h), make_flux_kernel(c1));

        SolverConfig<2> two = base_config(walls, h);
        two.terms = {std::make_shared<ConstantField<2>>(Vec<2>(1.0, 0.0)),
                     std::make_shared<ConstantField<2>>(Vec<2>(0.0, 1.0))};
        two.velocity = two.terms[0];
        FluxChoice c2;
        c2.terms = {term, term};
        c2.numerical_flux = nf;
        Solver<2> s2(two, initial(two.box, h), make_flux_kernel(c2));

        const auto u1 = final_u(s1, 25), u2 = final_u(s2, 25);
        double diff = 0.0, change = 0.0;
        const auto u0 = initial(one.box, h).u;
        for (std::size_t k = 0; k < u1.size(); ++k)
          diff = std::max(diff, std::abs(u1[k] - u2[k])), change = std::max(change, std::abs(u1[k] - u0[k]));
        // Round-off of 25 steps (the sums are taken in another order), far
        // below what the steps changed (a wrong s_j or stride: O(change)).
        EXPECT_LT(diff, 1e-12) << numerical_flux_name(nf) << " walls " << static_cast<int>(walls);
        EXPECT_GT(change, 1e-2);
      }
}

TEST(Terms, KppConservesMassOnAPeriodicBox) {
  const double h = 1.0 / 24;
  for (NumericalFluxKind nf : {NumericalFluxKind::godunov, NumericalFluxKind::rusanov,
                               NumericalFluxKind::engquist_osher}) {
    SolverConfig<2> c = base_config(Walls::periodic, h);
    c.tau = 0.0;
    c.cfl = 0.5;
    c.terms = {std::make_shared<ConstantField<2>>(Vec<2>(1.0, 0.0)), std::make_shared<ConstantField<2>>(Vec<2>(0.0, 1.0))};
    c.velocity = c.terms[0];
    FluxChoice k;
    k.terms = {TermFluxChoice{FluxKind::sine}, TermFluxChoice{FluxKind::cosine}};
    k.numerical_flux = nf;
    ParticleSet<2> p = make_lattice(c.box, h);
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = (p.x[i] - Vec<2>(0.5, 0.5)).norm() < 0.3 ? 3.5 * std::numbers::pi : 0.25 * std::numbers::pi;
    Solver<2> s(c, std::move(p), make_flux_kernel(k));
    double m0 = 0.0, m1 = 0.0;
    for (std::size_t i = 0; i < s.particles().size(); ++i) m0 += s.particles().w[i] * s.particles().u[i];
    s.run(0.2, nullptr);
    for (std::size_t i = 0; i < s.particles().size(); ++i) m1 += s.particles().w[i] * s.particles().u[i];
    EXPECT_NEAR(m1, m0, 1e-13 * std::abs(m0)) << numerical_flux_name(nf);
    EXPECT_GT(s.steps(), 5);
    // (75 i) with an E-flux under the CFL bound: u stays in [π/4, 7π/2].
    for (double u : s.particles().u) {
      EXPECT_GE(u, 0.25 * std::numbers::pi - 1e-12);
      EXPECT_LE(u, 3.5 * std::numbers::pi + 1e-12);
    }
  }
}

TEST(Terms, RotatingFrameNeedsStoredPairs) {
  const double h = 1.0 / 16;
  SolverConfig<2> c = base_config(Walls::periodic, h);
  c.terms = {std::make_shared<RotatingField<2>>(2.0, Vec<2>(1.0, 0.0)),
             std::make_shared<RotatingField<2>>(2.0, Vec<2>(0.0, 1.0))};
  c.velocity = c.terms[0];
  FluxChoice k;
  k.terms = {TermFluxChoice{FluxKind::burgers}, TermFluxChoice{FluxKind::burgers}};
  c.pair_storage = PairStorage::on_the_fly;
  EXPECT_THROW(Solver<2>(c, initial(c.box, h), make_flux_kernel(k)), std::invalid_argument);
  c.pair_storage = PairStorage::stored;
  Solver<2> s(c, initial(c.box, h), make_flux_kernel(k));
  EXPECT_NO_THROW(final_u(s, 10));
}

// The rotating frame with linear terms, F = R(ωt) (u, u): every state moves
// with R(ωt)(1, 1), so u(x, t) = u0(x − X(t)), X(t) = ∫_0^t R(ωs)(1, 1) ds =
// (sin ωt − (1 − cos ωt), (1 − cos ωt) + sin ωt)/ω (a translation along a
// circle; for nonlinear terms no such closed form: docs/scheme.md).  The
// max error at particles falls with h (first order upwind: ε = 2.5 h).
TEST(Terms, RotatingLinearTermsTranslateAlongACircle) {
  const double omega = 2.0 * std::numbers::pi, t_end = 0.25, two_pi = 2.0 * std::numbers::pi;
  const auto u0 = [&](const Vec<2>& x) { return std::sin(two_pi * x[0]) * std::sin(two_pi * x[1]); };
  const double wt = omega * t_end;
  const Vec<2> X((std::sin(wt) - (1.0 - std::cos(wt))) / omega, ((1.0 - std::cos(wt)) + std::sin(wt)) / omega);
  double previous = INFINITY;
  for (double h : {1.0 / 20, 1.0 / 40}) {
    SolverConfig<2> c = base_config(Walls::periodic, h);
    c.tau = 0.0;
    c.cfl = 0.5;
    c.terms = {std::make_shared<RotatingField<2>>(omega, Vec<2>(1.0, 0.0)),
               std::make_shared<RotatingField<2>>(omega, Vec<2>(0.0, 1.0))};
    c.velocity = c.terms[0];
    FluxChoice k;
    k.terms = {TermFluxChoice{FluxKind::linear}, TermFluxChoice{FluxKind::linear}};
    ParticleSet<2> p = make_lattice(c.box, h);
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = u0(p.x[i]);
    Solver<2> s(c, std::move(p), make_flux_kernel(k));
    s.run(t_end, nullptr);
    double err = 0.0;
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      err = std::max(err, std::abs(s.particles().u[i] - u0(s.particles().x[i] - X)));
    EXPECT_LT(err, 0.75 * previous) << h;
    previous = err;
  }
  EXPECT_LT(previous, 0.3);
}

TEST(Terms, OneTermSceneIsTheFluxAndVelocityScene) {
  const std::string plain = test_scenes::periodic_sine_advection(0.3, 0.5);
  std::string term = plain;
  const std::string model = "[model]\nflux = \"linear\"\nvelocity = [1.0]\n";
  ASSERT_NE(term.find(model), std::string::npos);
  term.replace(term.find(model), model.size(), "[[model.terms]]\nflux = \"linear\"\nvelocity = [1.0]\n");
  const RunResult a = test_scenes::run_scene_text(plain), b = test_scenes::run_scene_text(term);
  ASSERT_TRUE(a.errors && b.errors);
  EXPECT_EQ(a.errors->l1, b.errors->l1);
  EXPECT_EQ(a.mass_final, b.mass_final);
  EXPECT_EQ(a.steps, b.steps);
}

}  // namespace
}  // namespace sphconv
