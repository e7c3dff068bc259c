// The paper's properties of the interior scheme (35)/(36) on periodic
// domains: conservation (27), the maximum principle (75 i) under the CFL
// bound (and its failure well above it), D_ε 1 = 0 on regular lattices, the
// weights of (38) along a closed-form flow, and convergence for smooth
// linear advection along h/ε² → 0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/periodic_cloud.hpp"
#include "reference/catalogue.hpp"

namespace sphconv {
namespace {

using test_clouds::unit_periodic_box;
using test_clouds::random_state;

template <int dim>
Solver<dim> make_solver(ParticleSet<dim> p, const Vec<dim>& velocity, FluxChoice flux, double eps,
                        double cfl, double tau = 0.0) {
  SolverConfig<dim> c;
  c.box = unit_periodic_box<dim>();
  c.eps = eps;
  c.cfl = cfl;
  c.tau = tau;
  c.velocity = std::make_shared<ConstantField<dim>>(velocity);
  return Solver<dim>(c, std::move(p), make_flux_kernel(flux));
}

const FluxChoice kAllChoices[] = {
    {FluxKind::burgers, 1.0, NumericalFluxKind::godunov},
    {FluxKind::burgers, 1.0, NumericalFluxKind::rusanov},
    {FluxKind::linear, 1.0, NumericalFluxKind::lax_friedrichs},
    {FluxKind::cubic, 1.0, NumericalFluxKind::engquist_osher},
    {FluxKind::buckley_leverett, 0.5, NumericalFluxKind::godunov},
    {FluxKind::buckley_leverett, 0.5, NumericalFluxKind::lax_friedrichs},
};

TEST(Scheme, ConservesMassOnAPeriodicDomain) {
  // (27) with S = 0: Σ w_k u_k is constant, here on a jittered lattice where
  // the interior sums do not vanish, with every flux.
  for (const auto& choice : kAllChoices) {
    auto p = random_state(make_jittered_lattice(unit_periodic_box<2>(), 1.0 / 24, 0.8, 3), 0.0, 1.0, 5);
    auto solver = make_solver<2>(std::move(p), Vec<2>(1.0, -0.6), choice, 0.15, 0.9);
    const double m0 = solver.particles().mass();
    double scale = 0.0;
    for (int n = 0; n < 30; ++n) solver.step(1e9);
    for (std::size_t k = 0; k < solver.particles().size(); ++k)
      scale += solver.particles().w[k] * std::abs(solver.particles().u[k]);
    // Each step adds O(N_pairs × 1e-16) of round-off to a sum of size `scale`.
    EXPECT_NEAR(solver.particles().mass(), m0, 1e-13 * scale) << numerical_flux_name(choice.numerical_flux);
  }
}

TEST(Scheme, MaximumPrincipleUnderTheCflBound) {
  // (75 i) on a regular periodic lattice, F independent of x, S = 0, a = 0:
  // with cfl = 1 (the largest step of the convex decomposition (57)/(58))
  // every step keeps u in [min u⁰, max u⁰], from rough random data.
  for (const auto& choice : kAllChoices) {
    auto p = random_state(make_lattice(unit_periodic_box<2>(), 1.0 / 20), 0.0, 1.0, 11);
    auto solver = make_solver<2>(std::move(p), Vec<2>(0.8, 0.5), choice, 0.16, 1.0);
    const double lo = solver.data_lo(), hi = solver.data_hi();
    for (int n = 0; n < 40; ++n) {
      const auto report = solver.step(1e9);
      EXPECT_LE(report.cfl_number, 1.0 + 1e-12);
      for (double u : solver.particles().u) {
        ASSERT_GE(u, lo - 1e-14) << numerical_flux_name(choice.numerical_flux) << " step " << n;
        ASSERT_LE(u, hi + 1e-14) << numerical_flux_name(choice.numerical_flux) << " step " << n;
      }
    }
  }
}

TEST(Scheme, MaximumPrincipleFailsWellAboveTheBound) {
  // Linear advection of a step, Godunov: the particle just downstream of the
  // jump receives ũ = 0 + τ Σ_upwind Γ_kl ≈ cfl/2, so a fixed τ at 3× the
  // bound overshoots max u⁰ = 1 by about 1/2, while τ at the bound does not.
  auto p = make_lattice(unit_periodic_box<1>(), 1.0 / 100);
  for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = p.x[k][0] < 0.5 ? 1.0 : 0.0;
  const FluxChoice choice{FluxKind::linear, 1.0, NumericalFluxKind::godunov};
  auto probe = make_solver<1>(p, Vec<1>(1.0), choice, 0.05, 1.0);
  const double tau_bound = probe.step(1e9).tau;
  double overshoot_at_bound = 0.0;
  for (double u : probe.particles().u) overshoot_at_bound = std::max({overshoot_at_bound, u - 1.0, -u});
  EXPECT_LE(overshoot_at_bound, 1e-14);  // round-off of a sum of O(1) terms
  auto solver = make_solver<1>(p, Vec<1>(1.0), choice, 0.05, 1.0, 3.0 * tau_bound);
  const auto report = solver.step(1e9);
  EXPECT_NEAR(report.cfl_number, 3.0, 1e-9);
  double overshoot = 0.0;
  for (double u : solver.particles().u) overshoot = std::max({overshoot, u - 1.0, -u});
  EXPECT_GT(overshoot, 0.3);
}

template <int dim>
void expect_gradient_sums_vanish(double h, double eps) {
  for (const auto kind : {KernelKind::cubic_spline, KernelKind::wendland_c4}) {
    const auto box = unit_periodic_box<dim>();
    const auto p = make_lattice(box, h);
    const CellList<dim> cells(box, eps);
    PairGeometry<dim> g;
    build_pair_geometry(cells, Kernel<dim>(kind, eps), p.x, g);
    const auto sums = kernel_gradient_sums(g, p.w);
    double worst = 0.0, scale = 0.0;
    for (std::size_t q = 0; q < g.size(); ++q) scale = std::max(scale, g.abs_a[q] * p.w[0]);
    for (const auto& s : sums) worst = std::max(worst, s.norm());
    // each sum cancels ~(ε/h)^d terms of size ≤ scale exactly in pairs
    EXPECT_LT(worst, 1e-13 * scale * std::pow(eps / h, dim)) << dim << "D " << kernel_name(kind);
    // and a jittered set does not: the test can fail.
    const auto q = make_jittered_lattice(box, h, 0.5, 1);
    build_pair_geometry(cells, Kernel<dim>(kind, eps), q.x, g);
    double jittered = 0.0;
    for (const auto& s : kernel_gradient_sums(g, q.w)) jittered = std::max(jittered, s.norm());
    EXPECT_GT(jittered, 1e3 * worst + 1e-6 * scale);
  }
}

TEST(Scheme, DEps1VanishesOnARegularPeriodicLattice) {
  expect_gradient_sums_vanish<1>(1.0 / 64, 0.1);
  expect_gradient_sums_vanish<2>(1.0 / 32, 0.15);
  expect_gradient_sums_vanish<3>(1.0 / 16, 0.3);
}

TEST(Scheme, WeightsAndPositionsFollowTheFlow) {
  // a(x) = A sin 2πx on the periodic unit interval: tan(πX) = tan(πx0) e^{2πAt},
  // and by (38) w(t)/w(0) = ∂X/∂x0 = e^{2πAt} / (cos²πx0 + sin²πx0 e^{4πAt}).
  const double A = 0.15, T = 1.0;
  auto p = make_lattice(unit_periodic_box<1>(), 1.0 / 50);
  SolverConfig<1> c;
  c.box = unit_periodic_box<1>();
  c.eps = 0.1;
  c.tau = 1e-3;
  c.velocity = std::make_shared<ConstantField<1>>(Vec<1>(0.0));
  c.advection = std::make_shared<SineField<1>>(A, 0.0, 1.0);
  const auto x0 = p.x;
  const auto w0 = p.w;
  Solver<1> solver(c, p, make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
  solver.run(T);
  const double pi = std::numbers::pi, g = std::exp(2 * pi * A * T);
  const auto& q = solver.particles();
  for (std::size_t k = 0; k < q.size(); ++k) {
    const double a0 = x0[q.id[k]][0];
    const double J = g / (std::cos(pi * a0) * std::cos(pi * a0) + std::sin(pi * a0) * std::sin(pi * a0) * g * g);
    double X = std::atan(std::tan(pi * a0) * g) / pi;
    if (X < 0) X += 1.0;
    if (std::abs(a0 - 0.5) < 1e-12) X = 0.5;
    // RK4 with τ = 1e-3 over 1000 steps: global error O(τ⁴) ≈ 1e-12 × |a''''|.
    EXPECT_NEAR(q.w[k] / w0[q.id[k]], J, 1e-9);
    EXPECT_NEAR(q.x[k][0], X, 1e-9);
  }
}

double linear_advection_l1(double h, double eps) {
  using namespace reference;
  const Spec sine{"sine", {}};
  Problem problem;
  problem.flux = Spec{"linear", {}};
  problem.velocity = {1.0};
  problem.initial = sine;
  problem.domain = Spec{"interval", {{"lo", std::vector<double>{0.0}}, {"hi", std::vector<double>{1.0}}}};
  problem.periodic = true;
  const auto u0 = make_initial<1>(sine);
  const auto exact = make_exact<1>(Spec{"linear-advection", {}}, problem);
  auto p = make_lattice(unit_periodic_box<1>(), h);
  set_cell_averages(p, *u0);
  auto solver = make_solver<1>(std::move(p), Vec<1>(1.0), {FluxKind::linear, 1.0, NumericalFluxKind::godunov}, eps, 0.5);
  solver.run(0.25);
  return error_norms(solver.particles(), *exact, solver.time(), unit_periodic_box<1>(), 0.0).l1;
}

TEST(Scheme, SmoothLinearAdvectionConvergesAlongTheTheoryRegime) {
  // ε = ε0 (h/h0)^{1/3}: h/ε² → 0, and the error (O(ε + h/ε²)) decreases.
  double previous = 1e9;
  for (double h : {1.0 / 100, 1.0 / 400, 1.0 / 1600}) {
    const double eps = 0.2 * std::cbrt(h / 0.01);
    const double e = linear_advection_l1(h, eps);
    EXPECT_LT(e, 0.8 * previous) << "h = " << h;
    previous = e;
  }
}

}  // namespace
}  // namespace sphconv
