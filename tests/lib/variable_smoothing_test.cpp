// Variable smoothing length ε_k (Remark 3.1, lib/method/smoothing.hpp): the
// rule for ε_k and its bound, the pair term against an O(N²) oracle written
// here from the formula, conservation (27), the uniform state on lattices
// (and the fixed scheme's numbers where ε_k is constant), the maximum
// principle (75 i) under the CFL bound (54) with the per-pair ε, and the
// refusals of the scene reader and the solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lib/harness/scene.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/periodic_cloud.hpp"

namespace sphconv {
namespace {

using test_clouds::unit_periodic_box;
using test_clouds::random_state;

template <int dim>
SolverConfig<dim> variable_config(Smoothing smoothing, SmoothingRule rule, double n_sph, double cfl,
                                  const Vec<dim>& velocity, double bound = 2.0) {
  SolverConfig<dim> c;
  c.box = unit_periodic_box<dim>();
  c.cfl = cfl;
  c.velocity = std::make_shared<ConstantField<dim>>(velocity);
  c.smoothing = smoothing;
  c.smoothing_rule = rule;
  c.n_sph = n_sph;
  c.smoothing_bound = bound;
  return c;
}

// x_l − x_k by the minimum image on the unit periodic box.
template <int dim>
Vec<dim> min_image(const Vec<dim>& xk, const Vec<dim>& xl) {
  Vec<dim> d = xl - xk;
  for (int i = 0; i < dim; ++i) d[i] -= std::round(d[i]);
  return d;
}

// ε_k of the neighbours rule by sorting all N − 1 distances: midway between
// the N-th and (N+1)-th nearest, N = round(n_sph − 1), clamped to
// [ε_0/b, b ε_0], ε_0 = (n_sph w̄/ω_d)^{1/d}.
template <int dim>
std::vector<double> oracle_eps(const ParticleSet<dim>& p, double n_sph, double bound) {
  const std::size_t n = p.size();
  const auto N = static_cast<std::size_t>(std::lround(n_sph - 1.0));
  double wbar = 0.0;
  for (double w : p.w) wbar += w / static_cast<double>(n);
  const double eps0 = std::pow(n_sph * wbar / unit_ball_volume(dim), 1.0 / dim);
  std::vector<double> eps(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> r;
    for (std::size_t l = 0; l < n; ++l)
      if (l != k) r.push_back(min_image<dim>(p.x[k], p.x[l]).norm());
    std::sort(r.begin(), r.end());
    eps[k] = std::clamp(0.5 * (r[N - 1] + r[N]), eps0 / bound, eps0 * bound);
  }
  return eps;
}

// One step of (36 ii) for F = V u (linear advection, Godunov: g(n, u, v) =
// max(s, 0) u + min(s, 0) v, s = V·n) written as the double loop of Remark
// 3.1: ũ_k = u_k − τ Σ_{l≠k} w_l 2 g(n_kl, u_k, u_l) |A_kl| with
//   symmetric  A_kl = ∇ζ^{(ε_k+ε_l)/2}(x_k − x_l),
//   gather     (31) with A_kl = ∇ζ^{ε_k}(x_k − x_l), A_lk = ∇ζ^{ε_l}(x_l − x_k):
//              Σ_l w_l (g_kl |A_kl| − g_lk |A_lk|), g_lk = −g_kl.
template <int dim>
std::vector<double> oracle_step(const ParticleSet<dim>& p, const std::vector<double>& eps, Smoothing smoothing,
                                const Vec<dim>& V, double tau) {
  const std::size_t n = p.size();
  std::vector<double> u(p.u);
  for (std::size_t k = 0; k < n; ++k) {
    double rate = 0.0;
    for (std::size_t l = 0; l < n; ++l) {
      if (l == k) continue;
      const Vec<dim> d = min_image<dim>(p.x[k], p.x[l]);  // x_l − x_k
      const double r = d.norm();
      const Vec<dim> nkl = d / r;
      const double s = V.dot(nkl);
      const double g = std::max(s, 0.0) * p.u[k] + std::min(s, 0.0) * p.u[l];
      if (smoothing == Smoothing::symmetric) {
        const Kernel<dim> kernel(KernelKind::wendland_c2, 0.5 * (eps[k] + eps[l]));
        rate += p.w[l] * 2.0 * g * kernel.gradient(-d).norm();
      } else {
        const Kernel<dim> kk(KernelKind::wendland_c2, eps[k]), kl(KernelKind::wendland_c2, eps[l]);
        rate += p.w[l] * (g * kk.gradient(-d).norm() + g * kl.gradient(d).norm());
      }
    }
    u[k] -= tau * rate;
  }
  return u;
}

TEST(VariableSmoothing, OneStepMatchesTheDoubleLoopOfRemark31) {
  // A small jittered cloud (2D, 12 × 12, jitter 0.9), ε_k from n_sph = 14 by
  // the neighbours rule: the solver's ε_k and its first step against the
  // oracle above, for the three forms.  Tolerance: the two compute the same
  // sums in different orders (~1e-16 relative per term, |ũ − u| ~ 1).
  const Vec<2> V(0.7, -0.4);
  for (Smoothing sm : {Smoothing::symmetric, Smoothing::gather, Smoothing::scatter}) {
    auto p = random_state(make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 12, 0.9, 7), 0.0, 1.0, 3);
    const auto config = variable_config<2>(sm, SmoothingRule::neighbours, 14.0, 0.9, V);
    Solver<2> solver(config, p, make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
    // The solver orders its particles by cell: compare by creation id.
    ParticleSet<2> q = solver.particles();
    const std::vector<double> eps = oracle_eps(q, 14.0, 2.0);
    ASSERT_EQ(solver.smoothing_lengths().size(), q.size());
    for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(solver.smoothing_lengths()[k], eps[k], 1e-15) << k;
    const auto report = solver.step(1e9);
    const std::vector<double> u = oracle_step(q, eps, sm, V, report.tau);
    for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(solver.particles().u[k], u[k], 1e-13) << smoothing_name(sm) << " " << k;
  }
}

TEST(VariableSmoothing, GatherAndScatterAreOneScheme) {
  // In the form (31) both give the mean of the two gradients (smoothing.hpp):
  // the same bits, step after step.
  auto p = random_state(make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 16, 0.8, 2), 0.0, 1.0, 4);
  auto make = [&](Smoothing sm) {
    return Solver<2>(variable_config<2>(sm, SmoothingRule::neighbours, 20.0, 0.9, Vec<2>(1.0, 0.3)), p,
                     make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
  };
  auto a = make(Smoothing::gather), b = make(Smoothing::scatter);
  for (int n = 0; n < 10; ++n) a.step(1e9), b.step(1e9);
  EXPECT_EQ(a.particles().u, b.particles().u);
}

TEST(VariableSmoothing, ConservesMassToRoundOffOnJitteredParticles) {
  // (27): the pair coefficient is symmetric in (k, l) for every form, so
  // Σ w u is kept to round-off on jittered particles whose ε_k differ.
  for (Smoothing sm : {Smoothing::symmetric, Smoothing::gather}) {
    for (SmoothingRule rule : {SmoothingRule::neighbours, SmoothingRule::weights}) {
      auto p = random_state(make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 24, 0.8, 3), 0.0, 1.0, 5);
      // Weights varied by ±40% so that the weights rule varies ε_k as well.
      std::mt19937_64 rng(9);
      std::uniform_real_distribution<double> W(0.6, 1.4);
      for (double& w : p.w) w *= W(rng);
      Solver<2> solver(variable_config<2>(sm, rule, 20.0, 0.9, Vec<2>(1.0, -0.6)), std::move(p),
                       make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
      const auto& e = solver.smoothing_lengths();
      const auto [lo, hi] = std::minmax_element(e.begin(), e.end());
      EXPECT_GT(*hi / *lo, 1.15) << "ε_k must vary for the test to mean anything";
      const double m0 = solver.particles().mass();
      double scale = 0.0;
      for (int n = 0; n < 30; ++n) solver.step(1e9);
      for (std::size_t k = 0; k < solver.particles().size(); ++k)
        scale += solver.particles().w[k] * std::abs(solver.particles().u[k]);
      EXPECT_NEAR(solver.particles().mass(), m0, 1e-13 * scale) << smoothing_name(sm) << " " << smoothing_rule_name(rule);
    }
  }
}

TEST(VariableSmoothing, ConstantEpsOnALatticeIsTheFixedScheme) {
  // The weights rule on a lattice gives every particle the same ε_k bits, and
  // ε_kl = (ε + ε)/2 = ε, (a + a)/2 = a: the fixed scheme with eps = ε_k,
  // bitwise, for both forms (the per-pair gradient repeats Kernel's arithmetic).
  auto p = random_state(make_lattice(unit_periodic_box<2>(), 1.0 / 20), 0.0, 1.0, 11);
  for (Smoothing sm : {Smoothing::symmetric, Smoothing::gather}) {
    Solver<2> variable(variable_config<2>(sm, SmoothingRule::weights, 25.0, 0.8, Vec<2>(0.8, 0.5)), p,
                       make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
    const auto& e = variable.smoothing_lengths();
    ASSERT_EQ(*std::min_element(e.begin(), e.end()), *std::max_element(e.begin(), e.end()));
    SolverConfig<2> c = variable_config<2>(Smoothing::fixed, SmoothingRule::weights, 0.0, 0.8, Vec<2>(0.8, 0.5));
    c.eps = e.front();
    Solver<2> fixed(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
    for (int n = 0; n < 20; ++n) EXPECT_EQ(variable.step(1e9).tau, fixed.step(1e9).tau);
    EXPECT_EQ(variable.particles().u, fixed.particles().u) << smoothing_name(sm);
  }
  // The neighbours rule on the 1D lattice h = 1/50, n_sph = 5: N = 4
  // neighbours at h, h, 2h, 2h, the next at 3h, so ε_k = 2.5 h up to the
  // rounding of the distances; the fixed scheme with eps = 2.5 h to 1e-14.
  auto q = random_state(make_lattice(unit_periodic_box<1>(), 1.0 / 50), 0.0, 1.0, 12);
  Solver<1> variable(variable_config<1>(Smoothing::symmetric, SmoothingRule::neighbours, 5.0, 0.8, Vec<1>(1.0)), q,
                     make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
  for (double e : variable.smoothing_lengths()) EXPECT_NEAR(e, 2.5 / 50, 1e-16);
  SolverConfig<1> c = variable_config<1>(Smoothing::fixed, SmoothingRule::neighbours, 0.0, 0.8, Vec<1>(1.0));
  c.eps = 2.5 / 50;
  Solver<1> fixed(c, q, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
  for (int n = 0; n < 20; ++n) variable.step(1e9), fixed.step(1e9);
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(variable.particles().u[k], fixed.particles().u[k], 1e-14);
}

TEST(VariableSmoothing, UniformStateIsAnEquilibriumOnLattices) {
  // On a periodic lattice D_ε 1 = Σ_l w_l A_kl = 0 pair by pair (±d), so a
  // uniform state stays, with ε_k from either rule, in 1, 2 and 3 D.
  const auto check = [](auto p, auto velocity, double n_sph) {
    constexpr int dim = decltype(velocity)::RowsAtCompileTime;
    for (double& u : p.u) u = 0.7;
    for (SmoothingRule rule : {SmoothingRule::neighbours, SmoothingRule::weights}) {
      Solver<dim> s(variable_config<dim>(Smoothing::symmetric, rule, n_sph, 0.9, velocity), p,
                    make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
      for (int n = 0; n < 10; ++n) s.step(1e9);
      for (double u : s.particles().u) ASSERT_NEAR(u, 0.7, 1e-14) << dim << "D " << smoothing_rule_name(rule);
    }
  };
  check(make_lattice(unit_periodic_box<1>(), 1.0 / 40), Vec<1>(1.0), 6.0);
  check(make_lattice(unit_periodic_box<2>(), 1.0 / 16), Vec<2>(1.0, 0.4), 20.0);
  check(make_lattice(unit_periodic_box<3>(), 1.0 / 10), Vec<3>(1.0, 0.4, -0.3), 30.0);
}

// One step from uⁿ; returns the largest excess of the convex part v_k of
// (74) over [min uⁿ, max uⁿ]: v_k = ũ_k + τ Σ_l w_l coef_kl F(u_k)·n_kl, the
// scheme's ũ with the consistency term G_k of (64) (Σ_l w_l 2 A_kl ≠ 0 on
// jittered particles) taken back out; f(u) of F = V f(u).
template <int dim, class F>
double convex_excess(Solver<dim>& s, const F& f, double* cfl_number) {
  const std::vector<double> un = s.particles().u;
  const auto& w = s.particles().w;
  const PairTerms& t = s.pair_terms();
  std::vector<double> g(un.size(), 0.0);
  for (std::size_t p = 0; p < t.size(); ++p) {
    g[t.k[p]] += w[t.l[p]] * t.coef[p] * t.s[p] * f(un[t.k[p]]);
    g[t.l[p]] -= w[t.k[p]] * t.coef[p] * t.s[p] * f(un[t.l[p]]);  // n_lk = −n_kl
  }
  const auto [lo, hi] = std::minmax_element(un.begin(), un.end());
  const double l0 = *lo, h0 = *hi;
  const auto report = s.step(1e9);
  *cfl_number = std::max(*cfl_number, report.cfl_number);
  double excess = 0.0;
  for (std::size_t k = 0; k < un.size(); ++k) {
    const double v = s.particles().u[k] + report.tau * g[k];
    excess = std::max({excess, v - h0, l0 - v});
  }
  return excess;
}

TEST(VariableSmoothing, MaximumPrincipleUnderTheCflBoundWithPerPairEps) {
  // (75 i) on jittered particles with rough data: τ from (54) with
  // Γ_kl = 2 w_l |A_kl| of the per-pair ε and cfl = 1 keeps the convex part
  // v_k of every step within [min uⁿ, max uⁿ] to round-off.  (u itself leaves
  // them by the O(τ h/ε²) consistency term, as with a fixed ε on jittered
  // particles.)  The check bites: one step at cfl = 6 leaves them (C_k is
  // the largest incremental coefficient of k's terms, a safe bound: 2.5 did not).
  const auto linear = [](double u) { return u; };
  const auto burgers = [](double u) { return 0.5 * u * u; };
  for (Smoothing sm : {Smoothing::symmetric, Smoothing::gather}) {
    for (double cfl : {1.0, 6.0}) {
      auto p = random_state(make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 20, 1.0, 8), 0.0, 1.0, 13);
      auto c = variable_config<2>(sm, SmoothingRule::neighbours, 16.0, cfl, Vec<2>(0.8, 0.5));
      Solver<2> a(c, p, make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
      Solver<2> b(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::rusanov}));
      double ea = 0.0, eb = 0.0, ca = 0.0, cb = 0.0;
      for (int n = 0; n < (cfl > 1.0 ? 1 : 30); ++n) {
        ea = std::max(ea, convex_excess(a, linear, &ca));
        eb = std::max(eb, convex_excess(b, burgers, &cb));
      }
      if (cfl <= 1.0) {
        EXPECT_LE(ca, 1.0 + 1e-12);
        EXPECT_LE(cb, 1.0 + 1e-12);
        EXPECT_LE(ea, 1e-14) << smoothing_name(sm);
        EXPECT_LE(eb, 1e-14) << smoothing_name(sm);
      } else {
        EXPECT_GT(ea, 1e-3) << smoothing_name(sm);
        EXPECT_GT(eb, 1e-3) << smoothing_name(sm);
      }
    }
  }
}

TEST(VariableSmoothing, NeighbourTargetIsMet) {
  // The neighbours rule: every jittered particle has exactly N = n_sph − 1
  // neighbours in its open ball of radius ε_k (random positions: no ties).
  // The pairs the scheme uses (r < ε_kl) average N to within 2% (ε_kl is
  // the mean of two radii, some pairs in, some out; measured 8.98 of 9 and
  // 23.97 of 24).
  auto p = make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 30, 1.0, 5);
  for (double n_sph : {10.0, 25.0}) {
    Solver<2> s(variable_config<2>(Smoothing::symmetric, SmoothingRule::neighbours, n_sph, 0.9, Vec<2>(1.0, 0.0)), p,
                make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
    const auto& q = s.particles();
    const auto& e = s.smoothing_lengths();
    for (std::size_t k = 0; k < q.size(); k += 37) {
      long count = 0;
      for (std::size_t l = 0; l < q.size(); ++l)
        if (l != k && min_image<2>(q.x[k], q.x[l]).norm() < e[k]) ++count;
      EXPECT_EQ(count, std::lround(n_sph - 1.0)) << k;
    }
    EXPECT_NEAR(s.neighbour_stats().mean, n_sph - 1.0, 0.02 * (n_sph - 1.0));
  }
}

TEST(VariableSmoothing, TheBoundBites) {
  // Weights varying 10× (a compressed region): the weights rule would give
  // ε_k over a range of 10^{1/2} ≈ 3.2 in 2D; smoothing_bound = 1.2 clamps
  // them to [ε_0/1.2, 1.2 ε_0] and says how many it clamped; a bound of 10
  // leaves them alone.
  auto p = make_lattice(unit_periodic_box<2>(), 1.0 / 20);
  for (std::size_t k = 0; k < p.size(); ++k) p.w[k] *= p.x[k][0] < 0.5 ? 0.2 : 2.0;
  std::vector<double> eps;
  const double eps0 = reference_smoothing_length<2>(p.w, 20.0);
  EXPECT_GT(smoothing_lengths<2>(SmoothingRule::weights, unit_periodic_box<2>(), p.x, p.w, 20.0, 1.2, eps), 0u);
  for (double e : eps) {
    EXPECT_GE(e, eps0 / 1.2 * (1 - 1e-15));
    EXPECT_LE(e, eps0 * 1.2 * (1 + 1e-15));
  }
  EXPECT_EQ(smoothing_lengths<2>(SmoothingRule::weights, unit_periodic_box<2>(), p.x, p.w, 20.0, 10.0, eps), 0u);
  const auto [lo, hi] = std::minmax_element(eps.begin(), eps.end());
  EXPECT_NEAR(*hi / *lo, std::sqrt(10.0), 1e-12);
  // The neighbours rule, particles crowded into half of the box: beyond the
  // bound on both sides, and the solver's cells follow the largest ε_k.
  auto c = make_lattice(unit_periodic_box<1>(), 1.0 / 100);
  for (auto& x : c.x) x[0] = x[0] < 0.5 ? 0.2 * x[0] : 0.1 + 1.8 * (x[0] - 0.5);
  EXPECT_GT(smoothing_lengths<1>(SmoothingRule::neighbours, unit_periodic_box<1>(), c.x, c.w, 6.0, 1.5, eps), 0u);
  const double e0 = reference_smoothing_length<1>(c.w, 6.0);
  EXPECT_NEAR(*std::min_element(eps.begin(), eps.end()), e0 / 1.5, 1e-15);
  EXPECT_NEAR(*std::max_element(eps.begin(), eps.end()), e0 * 1.5, 1e-15);
}

TEST(VariableSmoothing, CompressiveAdvectionRecomputesEps) {
  // Moving particles (1D, a = 0.6 sin 2πx to t = 0.25, which compresses
  // them towards x = 1/2, w(t)/w(0) within about e^{±0.94}): ε_k follows the particles, the weights rule's extremes over the
  // run spread, and the cells stay wide enough (conservation of Σ w u holds
  // with the rebuilt pairs, (27) with (36 iii) Σ w^{n+1} u^{n+1} = Σ w^n ũ).
  auto p = random_state(make_lattice(unit_periodic_box<1>(), 1.0 / 100), 0.5, 1.5, 21);
  SolverConfig<1> c = variable_config<1>(Smoothing::symmetric, SmoothingRule::weights, 8.0, 0.5, Vec<1>(1.0), 4.0);
  c.eps = reference_smoothing_length<1>(p.w, 8.0);
  c.advection = std::make_shared<SineField<1>>(0.6, 0.0, 1.0);
  Solver<1> s(c, std::move(p), make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
  const double m0 = s.particles().mass();
  s.run(0.25);
  const auto& st = s.smoothing_stats();
  EXPECT_GT(st.max / st.min, 2.0);
  EXPECT_NEAR(s.particles().mass(), m0, 1e-12 * m0);
}

// The scene reader's refusals: FILE:LINE: [discretization] key: expected ...
std::string scene_error(const std::string& discretization, const std::string& extra = "") {
  const std::string text = "dimension = 1\nt_end = 0.1\n[domain]\nshape = \"interval\"\nlo = [0.0]\nhi = [1.0]\n" +
                           std::string(extra.find("[boundary]") == std::string::npos ? "periodic = true\n" : "") +
                           "[model]\nflux = \"linear\"\n[initial]\nkind = \"sine\"\n" + extra +
                           "[discretization]\nh = 0.01\n" + discretization;
  try {
    parse_scene(toml::parse(text), "v.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(VariableSmoothing, SceneRefusesContradictionsAndWhatItDoesNotSupport) {
  EXPECT_EQ(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\n"), "");
  EXPECT_EQ(scene_error("n_sph = 6.0\nsmoothing = \"gather\"\nsmoothing_rule = \"weights\"\nsmoothing_bound = 3.0\n"), "");
  const auto refused = [](const std::string& msg, const std::string& key, const std::string& what) {
    EXPECT_NE(msg.find("v.toml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[discretization] " + key + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  };
  refused(scene_error("eps = 0.05\nsmoothing = \"symmetric\"\n"), "eps", "no eps with smoothing = \"symmetric\"");
  refused(scene_error("smoothing = \"gather\"\n"), "n_sph", "n_sph with smoothing = \"gather\"");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"adaptive\"\n"), "smoothing", "fixed | symmetric | gather | scatter");
  refused(scene_error("eps = 0.05\nsmoothing_bound = 2.0\n"), "smoothing_bound", "no smoothing_bound with smoothing = \"fixed\"");
  refused(scene_error("eps = 0.05\nsmoothing_rule = \"weights\"\n"), "smoothing_rule", "no smoothing_rule with smoothing = \"fixed\"");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\nsmoothing_bound = 0.5\n"), "smoothing_bound", "a number >= 1");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\nsmoothing_rule = \"nearest\"\n"), "smoothing_rule",
          "neighbours | weights");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\npairs = \"on-the-fly\"\n"), "pairs", "auto | stored with smoothing");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\nsmoothing_bound = 20.0\n"), "smoothing_bound",
          "half the period");
  refused(scene_error("n_sph = 6.0\nsmoothing = \"symmetric\"\n",
                      "[boundary]\nmethod = \"forces\"\ndata = \"constant\"\nvalue = 0.0\n"),
          "smoothing", "fixed with [boundary] method = \"forces\"");
  const std::string fv = scene_error("smoothing = \"symmetric\"\n", "[scheme]\nmethod = \"fv\"\n");
  refused(fv, "smoothing", "no smoothing with [scheme] method = \"fv\"");
}

TEST(VariableSmoothing, SolverRefusesWhatItDoesNotSupport) {
  auto p = make_lattice(unit_periodic_box<1>(), 1.0 / 50);
  auto c = variable_config<1>(Smoothing::symmetric, SmoothingRule::neighbours, 5.0, 0.5, Vec<1>(1.0));
  c.pair_storage = PairStorage::on_the_fly;
  EXPECT_THROW(Solver<1>(c, p, make_flux_kernel({})), std::invalid_argument);
  c.pair_storage = PairStorage::stored;
  c.n_sph = 0.0;
  EXPECT_THROW(Solver<1>(c, p, make_flux_kernel({})), std::invalid_argument);
}

}  // namespace
}  // namespace sphconv
