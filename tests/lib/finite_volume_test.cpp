// The finite-volume baseline ([scheme] method = "fv", lib/method/finite_volume.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/finite_volume.hpp"
#include "lib/harness/sweep.hpp"
#include "reference/catalogue.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

using test_scenes::run_scene_text;

// Burgers, u0 = 1/2 + sin πx on periodic [0, 2) (the sine Burgers problem
// whose exact solution is reference/'s lax-oleinik).
const char* kSineBurgers = R"(
dimension = 1
t_end = 0.477464829275686
[domain]
shape = "interval"
lo = [0.0]
hi = [2.0]
periodic = true
[model]
flux = "burgers"
[initial]
kind = "sine"
offset = 0.5
amplitude = 1.0
period = [2.0]
[scheme]
method = "fv"
[discretization]
h = 0.02
cfl = 0.9
numerical_flux = "godunov"
[exact]
kind = "lax-oleinik"
)";

// Σ_k |B_k| |u_k − ū_k(t)| with ū_k the exact cell averages (Clawpack's
// convention of the L¹ error), for a 1D run on a lattice of [lo, hi].
double l1_against_cell_averages(const RunResult& r, const Scene& s) {
  PeriodicBox<1> box;
  box.lo[0] = s.domain.lo[0], box.hi[0] = s.domain.hi[0];
  ParticleSet<1> cells = make_lattice(box, s.discretization.h);
  set_cell_averages(cells, *reference::make_exact<1>(*s.exact, problem_of(s)), r.t_end);
  double e = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k) e += cells.w[k] * std::abs(r.u[k] - cells.u[k]);
  return e;
}

Scene scene_of(const std::string& text, const std::vector<std::string>& sets) {
  toml::table t = toml::parse(text);
  for (const auto& a : sets) apply_override(t, a, "<test scene>");
  return parse_scene(std::move(t), "<test scene>");
}

TEST(FiniteVolume, SineBurgersFirstOrderMatchesClawpack) {
  // Clawpack's classic first-order Godunov solver on this problem (t = 1.5/π,
  // after the shock formed at t = 1/π; CFL 0.9): L¹ = Σ_i |e_i| Δx over
  // [0, 2) against the exact cell averages, not divided by |Ω|.  Measured
  // here (Godunov, cfl = 0.9, the same convention):
  //   N = 100: 1.692e-2, 200: 7.594e-3, 400: 2.961e-3, 800: 1.427e-3,
  //   least-squares rate 1.21 (Clawpack's four numbers fit 1.17; the finest
  //   pair, 1.05 here and 1.05 there, is where the rate settles to 1).
  // The harness's L1 (summary.json) is Σ_k ∫_{B_k} |u_k − u|, also not
  // divided by |Ω| but against the pointwise solution: the cell the shock
  // crosses adds O(h) to it (2.47e-2, 1.34e-2, 7.53e-3, 4.34e-3, rate 0.84),
  // so the comparison uses the cell averages.
  const double clawpack[] = {1.57e-2, 6.8e-3, 2.9e-3, 1.4e-3};
  const int N[] = {100, 200, 400, 800};
  std::vector<double> h, e, e_clawpack;
  for (int i = 0; i < 4; ++i) {
    const Scene s = scene_of(kSineBurgers, {"discretization.h=" + std::to_string(2.0 / N[i])});
    const RunResult r = run_scene(s);
    ASSERT_EQ(r.particles, static_cast<std::size_t>(N[i]));
    const double l1 = l1_against_cell_averages(r, s);
    EXPECT_NEAR(l1, clawpack[i], 0.2 * clawpack[i]) << "N = " << N[i];
    h.push_back(2.0 / N[i]);
    e.push_back(l1);
    e_clawpack.push_back(clawpack[i]);
  }
  double slope, ci, slope_clawpack;
  fit_log_slope(h, e, slope, ci);
  fit_log_slope(h, e_clawpack, slope_clawpack, ci);
  EXPECT_NEAR(slope, slope_clawpack, 0.15);
  EXPECT_NEAR(std::log(e[2] / e[3]) / std::log(2.0), 1.0, 0.15);  // the finest pair
  // The rate "within 0.15 of 1": four levels are too few for it, Clawpack's
  // own included (1.17); the error oscillates as the shock moves across the
  // cells (1.43e-3 at N = 800, 1.16e-3 at 1600, 5.46e-4 at 3200, 2.03e-4 at
  // 6400), so the least squares settles only over a longer path: N = 100 to
  // 6400 (seven levels) fit 1.003 (measured).
  for (int n : {1600, 3200, 6400}) {
    const Scene s = scene_of(kSineBurgers, {"discretization.h=" + std::to_string(2.0 / n)});
    h.push_back(2.0 / n);
    e.push_back(l1_against_cell_averages(run_scene(s), s));
  }
  fit_log_slope(h, e, slope, ci);
  EXPECT_NEAR(slope, 1.0, 0.15);
}

// The smooth phase (t = 0.2 < 1/π) at N = 400.
RunResult sine_burgers_smooth(const std::vector<std::string>& scheme) {
  std::vector<std::string> sets{"t_end=0.2", "discretization.h=0.005"};
  sets.insert(sets.end(), scheme.begin(), scheme.end());
  return run_scene_text(kSineBurgers, sets);
}

TEST(FiniteVolume, OrderTwoBeatsOrderOneOnSmoothDataAndKeepsTheMaximumPrinciple) {
  // Against the exact cell averages (measured: 3.78e-3 order 1, 1.58e-4
  // minmod, 5.05e-5 mc; the violations are 0: the data's range [−1/2, 3/2]
  // is never left).  The
  // harness's L1, Σ_k ∫_{B_k} |u_k − u|, cannot show it: the piecewise
  // constant ū_h of (23) is itself O(h) from u in L¹ (≈ |u'| h²/4 a cell, a
  // floor near 5e-3 here), so it gives 6.1e-3 (order 1) and 5.0e-3 (mc).
  const Scene smooth = scene_of(kSineBurgers, {"t_end=0.2", "discretization.h=0.005"});
  const RunResult first = sine_burgers_smooth({});
  const double e1 = l1_against_cell_averages(first, smooth);
  for (const char* limiter : {"minmod", "mc"}) {
    const RunResult second = sine_burgers_smooth({"scheme.order=2", std::string("scheme.limiter=\"") + limiter + "\""});
    const double e2 = l1_against_cell_averages(second, smooth);
    EXPECT_LT(2.0 * e2, e1) << limiter;
    EXPECT_LE(second.max_principle_violation, 1e-14) << limiter;
    EXPECT_LE(second.max_principle_step_violation, 1e-14) << limiter;
    EXPECT_LE(second.cfl_max, 0.9 + 1e-12) << limiter;
  }
  EXPECT_LE(first.max_principle_violation, 1e-14);
}

TEST(FiniteVolume, OrderTwoKeepsTheMaximumPrincipleThroughTheShock) {
  // After the shock (t = 1.5/π) the limiters are what keeps (75 i): the
  // unlimited MUSCL slopes would overshoot at the jump.
  for (const char* limiter : {"minmod", "mc"}) {
    const RunResult r = run_scene_text(kSineBurgers, {"discretization.h=0.005", "scheme.order=2",
                                                      std::string("scheme.limiter=\"") + limiter + "\""});
    EXPECT_LE(r.max_principle_violation, 1e-14) << limiter;
    EXPECT_GE(r.u_min, -0.5 - 1e-14);
    EXPECT_LE(r.u_max, 1.5 + 1e-14);
  }
}

template <int dim>
ParticleSet<dim> random_cells(const PeriodicBox<dim>& box, double h, double lo, double hi, unsigned seed) {
  ParticleSet<dim> p = make_lattice(box, h);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  for (double& u : p.u) u = U(rng);
  return p;
}

const FluxChoice kChoices[] = {
    {FluxKind::burgers, 1.0, NumericalFluxKind::godunov},
    {FluxKind::burgers, 1.0, NumericalFluxKind::rusanov},
    {FluxKind::linear, 1.0, NumericalFluxKind::lax_friedrichs},
    {FluxKind::cubic, 1.0, NumericalFluxKind::engquist_osher},
    {FluxKind::buckley_leverett, 0.5, NumericalFluxKind::godunov},
};

TEST(FiniteVolume, ConservesMassOnAPeriodicDomainAndKeepsTheBounds) {
  // Every face flux leaves one cell and enters the other: Σ |B_k| u_k is
  // constant to round-off, for every flux and both orders, and random data
  // stay in their range (75 i) under cfl = 1.
  PeriodicBox<2> box;
  box.periodic.fill(true);
  for (const auto& choice : kChoices)
    for (int order : {1, 2}) {
      FiniteVolumeConfig<2> c;
      c.box = box;
      c.order = order;
      c.limiter = SlopeLimiter::mc;
      c.cfl = 1.0;
      c.velocity = std::make_shared<ConstantField<2>>(Vec<2>(1.0, -0.6));
      FiniteVolume<2> fv(c, random_cells(box, 1.0 / 24, 0.0, 1.0, 5), make_flux_kernel(choice));
      const double m0 = fv.cells().mass();
      for (int n = 0; n < 20; ++n) fv.step(1e9);
      EXPECT_NEAR(fv.cells().mass(), m0, 1e-14) << numerical_flux_name(choice.numerical_flux) << " order " << order;
      const auto [lo, hi] = std::minmax_element(fv.cells().u.begin(), fv.cells().u.end());
      EXPECT_GE(*lo, fv.data_lo() - 1e-14);
      EXPECT_LE(*hi, fv.data_hi() + 1e-14);
    }
}

TEST(FiniteVolume, AUniformStateStaysUniform) {
  // Periodic, and with walls whose datum b is the same state: every face
  // sees the same Riemann problem, and the sums over a cell's faces cancel.
  for (bool periodic : {true, false})
    for (int order : {1, 2}) {
      PeriodicBox<3> box;
      box.hi = Vec<3>(1.0, 0.5, 0.75);
      box.periodic.fill(periodic);
      FiniteVolumeConfig<3> c;
      c.box = box;
      c.order = order;
      c.cfl = 0.9;
      c.velocity = std::make_shared<ConstantField<3>>(Vec<3>(0.7, -0.4, 0.2));
      c.boundary = [](const Vec<3>&, double) { return 0.3; };
      ParticleSet<3> p = make_lattice(box, 0.125);
      std::fill(p.u.begin(), p.u.end(), 0.3);
      FiniteVolume<3> fv(c, std::move(p), make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
      for (int n = 0; n < 10; ++n) fv.step(1e9);
      for (double u : fv.cells().u) ASSERT_NEAR(u, 0.3, 1e-15) << "periodic " << periodic << " order " << order;
    }
}

TEST(FiniteVolume, FaceFluxesAreTheEFluxes) {
  // FluxKernel::faces evaluates lib's numerical flux itself: consistent,
  // g(s, u, u) = s f(u), conservative, g(s, u, v) = −g(−s, v, u), and its
  // incremental coefficients are those of (30) (≥ 0: an E-flux).
  for (const auto& choice : kChoices) {
    auto kernel = make_flux_kernel(choice);
    kernel->set_global_viscosity(4.0);
    const double s[] = {1.0, -0.7, 0.3, 1.0}, u[] = {0.2, 0.9, -0.4, 0.6}, v[] = {0.2, 0.1, 0.8, 0.6};
    double g[4], cl[4], cr[4], g_back[4], cl_back[4], cr_back[4], ms[4];
    kernel->faces(4, s, u, v, g, cl, cr);
    for (int i = 0; i < 4; ++i) ms[i] = -s[i];
    kernel->faces(4, ms, v, u, g_back, cl_back, cr_back);
    for (int i = 0; i < 4; ++i) {
      if (u[i] == v[i]) {
        EXPECT_NEAR(g[i], kernel->physical(s[i], u[i]), 1e-15);
      }
      EXPECT_NEAR(g[i], -g_back[i], 1e-15);
      EXPECT_NEAR(cl[i], cr_back[i], 1e-14);
      EXPECT_GE(cl[i], -1e-15);
      EXPECT_GE(cr[i], -1e-15);
      if (u[i] != v[i]) {
        EXPECT_NEAR(cl[i], (kernel->physical(s[i], u[i]) - g[i]) / (v[i] - u[i]), 1e-13);
        EXPECT_NEAR(cr[i], (kernel->physical(s[i], v[i]) - g[i]) / (v[i] - u[i]), 1e-13);
      }
    }
  }
}

TEST(FiniteVolume, A2DPeriodicPlaneWaveAgreesWithThe1DRun) {
  // u0 = 1/2 + sin πx on [0, 2) × [0, 1) with V = (1, 0): the y faces carry
  // s = 0, so every row of cells is the 1D run (to the round-off of adding
  // the y fluxes), also past the shock, at both orders.
  for (const char* order : {"1", "2"}) {
    const std::vector<std::string> scheme{std::string("scheme.order=") + order};
    std::vector<std::string> sets1 = scheme, sets2 = scheme;
    if (std::string(order) == "2") sets1.push_back("scheme.limiter=\"mc\""), sets2.push_back("scheme.limiter=\"mc\"");
    sets1.push_back("discretization.h=0.04");
    const RunResult one = run_scene_text(kSineBurgers, sets1);
    std::string two_d = kSineBurgers;
    auto replace = [&](const std::string& a, const std::string& b) { two_d.replace(two_d.find(a), a.size(), b); };
    replace("dimension = 1", "dimension = 2");
    replace("shape = \"interval\"\nlo = [0.0]\nhi = [2.0]", "shape = \"box\"\nlo = [0.0, 0.0]\nhi = [2.0, 1.0]");
    replace("period = [2.0]", "period = [2.0, 1.0]");
    replace("[model]\n", "[model]\nvelocity = [1.0, 0.0]\n");
    replace("[exact]\nkind = \"lax-oleinik\"\n", "");
    sets2.push_back("discretization.h=0.04");
    const RunResult two = run_scene_text(two_d, sets2);
    ASSERT_EQ(two.particles, 25 * one.particles);
    EXPECT_EQ(two.steps, one.steps);
    for (std::size_t k = 0; k < two.particles; ++k) ASSERT_NEAR(two.u[k], one.u[k % one.particles], 1e-13) << k;  // measured ≤ 1e-14
  }
}

// Burgers on [0, 1] with walls: u0 = x, b = 0 at 0 and −0.6 at 1 (BLN keeps
// the free outflow trace, exact u = x/(1 + t)).
const char* kOutflow = R"(
dimension = 1
t_end = 0.4
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
[model]
flux = "burgers"
[initial]
kind = "affine"
slope = 1.0
intercept = 0.0
[scheme]
method = "fv"
[boundary]
data = "ends"
b_left = 0.0
b_right = -0.6
[discretization]
h = 0.01
cfl = 0.9
[exact]
kind = "burgers-linear-profile"
)";

TEST(FiniteVolume, WallsBalanceMassAgainstTheBoundaryFlux) {
  // Σ |B_k| u_k changes by exactly what the wall faces' E-fluxes
  // g(n, u_inside, b) carried out: mass_final − mass_initial +
  // boundary_outflow is round-off.  Outflow: the mass that left through
  // x = 1, about ∫_0^T u(1, t)²/2 dt = 0.4/(2 · 1.4) ≈ 0.143 (the exact
  // solution's flux; measured 0.1426 order 1, 0.1428 order 2).  Measured
  // balance defects: 2e-16 or less.  The harness's L1 halves with h (1.84e-3,
  // 9.18e-4 order 1; 1.80e-3, 8.97e-4 order 2: the floor h/(4 (1 + t)) of the
  // piecewise constant ū_h, see above).
  for (const char* order : {"1", "2"}) {
    std::vector<std::string> sets{std::string("scheme.order=") + order};
    if (std::string(order) == "2") sets.push_back("scheme.limiter=\"minmod\"");
    const RunResult r = run_scene_text(kOutflow, sets);
    EXPECT_NEAR(r.mass_final - r.mass_initial + r.boundary_outflow, 0.0, 1e-15) << order;
    EXPECT_NEAR(r.boundary_outflow, 0.4 / 2.8, 0.01) << order;
    EXPECT_EQ(r.boundary_terms, 2u);
    sets.push_back("discretization.h=0.005");
    const RunResult fine = run_scene_text(kOutflow, sets);
    EXPECT_LT(fine.errors->l1, 0.6 * r.errors->l1) << order;
  }
}

TEST(FiniteVolume, InflowThroughAWallBalancesMass) {
  // Linear advection with V = 1 into an empty [0, 1] from b = 1 at x = 0
  // (the inflow front is where order 2 needs the factor 1/2 of its time
  // step: without it, measured, the maximum principle fails by 4e-8):
  // the upwind wall flux g(−1, u_0, 1) = −1 brings in mass 1 per unit time,
  // and nothing has reached x = 1 by t = 0.5.
  const std::string scene = R"(
dimension = 1
t_end = 0.5
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
[model]
flux = "linear"
[initial]
kind = "affine"
slope = 0.0
intercept = 0.0
[scheme]
method = "fv"
[boundary]
data = "ends"
b_left = 1.0
b_right = 0.0
[discretization]
h = 0.01
cfl = 0.9
)";
  for (const char* order : {"1", "2"}) {
    std::vector<std::string> sets{std::string("scheme.order=") + order};
    if (std::string(order) == "2") sets.push_back("scheme.limiter=\"mc\"");
    const RunResult r = run_scene_text(scene, sets);
    EXPECT_NEAR(r.boundary_outflow, -0.5, 1e-12) << order;
    EXPECT_NEAR(r.mass_final, 0.5, 1e-12) << order;
    EXPECT_LE(r.max_principle_violation, 1e-14) << order;
  }
}

TEST(FiniteVolume, ABlowUpNamesStepCellAndValue) {
  // A fixed τ twenty times the CFL bound: the scheme is no longer a convex
  // combination and the values grow until the bound of (75 i) is passed.
  try {
    std::string scene = kSineBurgers;
    scene.erase(scene.find("cfl = 0.9\n"), std::string("cfl = 0.9\n").size());
    run_scene_text(scene, {"discretization.tau=0.4", "t_end=40.0"}, "<blow-up>");
    FAIL() << "no blow-up";
  } catch (const BlowUp& e) {
    EXPECT_GT(e.step, 0);
    EXPECT_NE(std::string(e.what()).find("cell"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step " + std::to_string(e.step)), std::string::npos);
  }
}

TEST(FiniteVolume, SPHOnlyAndMisplacedKeysAreSceneErrors) {
  struct Case {
    std::vector<std::string> sets;
    std::string message;
  };
  const Case cases[] = {
      {{"discretization.eps=0.05"}, "[discretization] eps: expected no eps with [scheme] method = \"fv\""},
      {{"discretization.n_sph=4"}, "[discretization] n_sph: expected no n_sph with [scheme] method = \"fv\""},
      {{"discretization.kernel=\"wendland-c2\""}, "[discretization] kernel: expected no kernel"},
      {{"discretization.pairs=\"stored\""}, "[discretization] pairs: expected no pairs"},
      {{"discretization.particles=\"jittered\""}, "[discretization] particles: expected lattice with [scheme] method = \"fv\""},
      {{"scheme.order=3"}, "[scheme] order: expected 1 or 2"},
      {{"scheme.order=2"}, "[scheme] limiter: missing; expected minmod | mc"},
      {{"scheme.limiter=\"minmod\""}, "[scheme] limiter: expected no limiter unless method = \"fv\" and order = 2"},
      {{"scheme.order=2", "scheme.limiter=\"superbee\""}, "[scheme] limiter: expected minmod | mc, got \"superbee\""},
      {{"scheme.method=\"sph\"", "discretization.eps=0.1", "scheme.order=1"}, "[scheme] order: expected no order with method = \"sph\""},
      {{"scheme.method=\"dg\""}, "[scheme] method: expected sph | fv, got \"dg\""},
      {{"boundary.data=\"constant\"", "boundary.value=1.0"}, "[boundary] data: expected no data on a periodic domain"},
      {{"model.advection=\"sine\""}, "[model] advection: expected none with [scheme] method = \"fv\""},
  };
  for (const auto& c : cases) {
    try {
      scene_of(kSineBurgers, c.sets);
      ADD_FAILURE() << "accepted: " << c.sets.front();
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("<test scene>:"), std::string::npos) << e.what();
    }
  }
  const Case walls[] = {
      {{"boundary.method=\"ghost\""}, "[boundary] method: expected no method with [scheme] method = \"fv\""},
      {{"boundary.data=\"problem\"", "boundary.b_left=0", "boundary.b_right=0"}, "unknown key"},
  };
  for (const auto& c : walls) {
    try {
      scene_of(kOutflow, c.sets);
      ADD_FAILURE() << "accepted: " << c.sets.front();
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(FiniteVolume, SummaryAndSweepRecordTheScheme) {
  const Scene s = scene_of(kSineBurgers, {"scheme.order=2", "scheme.limiter=\"mc\""});
  EXPECT_EQ(scheme_label(s), "fv2-mc");
  EXPECT_EQ(scheme_label(scene_of(kSineBurgers, {})), "fv1");
  const std::string json = summary_json(s, run_scene(s));
  EXPECT_NE(json.find("\"scheme\": \"fv2-mc\""), std::string::npos) << json;
  // The README's example scene runs.
  const Scene example = load_scene(std::string(SPHCONV_SOURCE_DIR) + "/examples/burgers-sine-fv.toml");
  EXPECT_EQ(scheme_label(example), "fv1");
  EXPECT_EQ(run_scene(example).particles, 400u);
}

TEST(FiniteVolume, ASweepOfAnFvSceneRecordsTheSchemeAndSetsOnlyH) {
  toml::table t = toml::parse(std::string(kSineBurgers) + "\n[sweep]\nregime = \"h-alone\"\nh = [0.04, 0.02]\n");
  const Study study = parse_study(std::move(t), "<fv study>");
  const auto points = sweep_points(study);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].sets, std::vector<std::string>{"discretization.h=0.02"});
  const SweepOutcome out = run_sweep(study, SweepOptions{});
  ASSERT_EQ(out.points.size(), 2u);
  for (const auto& p : out.points) {
    EXPECT_EQ(p.scheme, "fv1");
    EXPECT_TRUE(p.stable && p.result);
  }
  EXPECT_NE(sweep_table_markdown(study, out).find("| fv1 | 0.02 |"), std::string::npos);
  toml::table theory = toml::parse(std::string(kSineBurgers) + "\n[sweep]\nregime = \"theory\"\nh = [0.04]\neps0 = 0.1\nalpha = 0.4\n");
  EXPECT_THROW(parse_study(std::move(theory), "<fv study>"), SceneError);
}

}  // namespace
}  // namespace sphconv
