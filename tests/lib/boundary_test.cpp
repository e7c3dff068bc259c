// The boundary models of (36) (forces) and (45) (ghosts) on intervals and
// boxes: uniform-field equilibrium (32), the maximum principle (75 i) with the
// boundary data, the mass balance against the discrete boundary flux, weak
// consistency of the boundary term (34), and 1D initial–boundary problems
// against reference/'s exact solutions (errors decrease; the computed trace is
// the BLN trace, not the raw datum).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "lib/harness/run.hpp"
#include "tests/lib/scene_runs.hpp"
#include "lib/method/solver.hpp"

namespace sphconv {
namespace {

enum class Method { forces, ghost };

template <int dim>
PeriodicBox<dim> unit_box() {
  return PeriodicBox<dim>{};  // [0, 1]^d, no periodic axis
}

template <int dim>
Solver<dim> boundary_solver(ParticleSet<dim> p, Method m, const Vec<dim>& V, FluxChoice flux, double eps,
                            double kappa_prime, double cfl, BoundaryData<dim> b) {
  SolverConfig<dim> c;
  c.box = unit_box<dim>();
  c.eps = eps;
  c.cfl = cfl;
  c.velocity = std::make_shared<ConstantField<dim>>(V);
  auto domain = std::make_shared<BoxDomain<dim>>(c.box);
  const Kernel<dim> kernel(c.kernel, eps);
  if (m == Method::forces) c.boundary = std::make_shared<BoundaryForces<dim>>(domain, kernel, kappa_prime, b);
  else c.boundary = std::make_shared<GhostParticles<dim>>(domain, kernel, b);
  return Solver<dim>(c, std::move(p), make_flux_kernel(flux));
}

template <int dim>
Vec<dim> oblique() {
  Vec<dim> v;
  for (int i = 0; i < dim; ++i) v[i] = i == 0 ? 1.0 : (i == 1 ? -0.6 : 0.3);
  return v;
}

const FluxChoice kBurgersGodunov{FluxKind::burgers, 1.0, NumericalFluxKind::godunov};

template <int dim>
double uniform_state_drift(Method m, double h, double eps, bool jittered) {
  auto p = jittered ? make_jittered_lattice(unit_box<dim>(), h, 0.5, 9) : make_lattice(unit_box<dim>(), h);
  std::fill(p.u.begin(), p.u.end(), 0.7);
  auto s = boundary_solver<dim>(p, m, oblique<dim>(), kBurgersGodunov, eps, eps, 0.9,
                                [](const Vec<dim>&, double) { return 0.7; });
  for (int n = 0; n < 10; ++n) s.step(1e9);
  double drift = 0.0;
  for (double u : s.particles().u) drift = std::max(drift, std::abs(u - 0.7));
  return drift;
}

TEST(Boundary, UniformStateStaysAtRestOnLattices) {
  // (32): with θ_k ñ_k = −Σ_l w_l 2χ_kl A_kl (forces), or the extended rule
  // exact on a reflected lattice (ghosts, flat walls and corners), a uniform
  // state with b = u stays at rest to round-off.
  for (Method m : {Method::forces, Method::ghost}) {
    EXPECT_LT(uniform_state_drift<1>(m, 1.0 / 100, 0.05, false), 1e-13);
    EXPECT_LT(uniform_state_drift<2>(m, 1.0 / 40, 0.1, false), 1e-13);
    EXPECT_LT(uniform_state_drift<3>(m, 1.0 / 12, 0.25, false), 1e-13);
  }
}

TEST(Boundary, UniformStateDefectOnJitteredSetsIsMeasured) {
  // Where Σ_l w_l A_kl does not vanish (jittered sets) a uniform state moves:
  // the defect is reported, and it is far above round-off.
  for (Method m : {Method::forces, Method::ghost}) {
    const double drift = uniform_state_drift<2>(m, 1.0 / 40, 0.1, true);
    EXPECT_GT(drift, 1e-6);
    RecordProperty(m == Method::forces ? "forces_jittered_drift" : "ghost_jittered_drift", std::to_string(drift));
  }
}

template <int dim>
void expect_max_principle(Method m) {
  // (75 i) with the data: min(u⁰, b) ≤ u ≤ max(u⁰, b) at cfl = 1 (regular
  // lattice, F independent of x, S = 0, a = 0).
  auto p = make_lattice(unit_box<dim>(), dim == 1 ? 1.0 / 80 : 1.0 / 24);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double& u : p.u) u = U(rng);
  auto b = [](const Vec<dim>& x, double) { return 1.2 + 0.3 * std::sin(3.0 * x.sum()); };
  auto s = boundary_solver<dim>(p, m, oblique<dim>(), kBurgersGodunov, dim == 1 ? 0.05 : 0.15, dim == 1 ? 0.05 : 0.15,
                                1.0, b);
  const double lo = s.data_lo(), hi = s.data_hi();
  EXPECT_GT(hi, 1.2);  // the bounds include b
  for (int n = 0; n < 40; ++n) {
    EXPECT_LE(s.step(1e9).cfl_number, 1.0 + 1e-12);
    for (double u : s.particles().u) {
      ASSERT_GE(u, lo - 1e-13) << "step " << n;
      ASSERT_LE(u, hi + 1e-13) << "step " << n;
    }
  }
}

TEST(Boundary, MaximumPrincipleWithBoundaryData) {
  for (Method m : {Method::forces, Method::ghost}) {
    expect_max_principle<1>(m);
    expect_max_principle<2>(m);
  }
}

TEST(Boundary, MassBalanceEqualsTheDiscreteBoundaryFlux) {
  // Σ w_k u_k^{n+1} − Σ w_k u_k^n = −τ Σ_k w_k coef g(s, u_k, b): the pair
  // terms cancel exactly, so the mass changes by the boundary flux alone —
  // on a jittered set too, and with a nonconvex flux.
  for (Method m : {Method::forces, Method::ghost}) {
    auto p = make_jittered_lattice(unit_box<2>(), 1.0 / 30, 0.7, 2);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (double& u : p.u) u = U(rng);
    auto s = boundary_solver<2>(p, m, Vec<2>(0.7, 0.4), {FluxKind::buckley_leverett, 0.5, NumericalFluxKind::engquist_osher},
                                0.12, 0.12, 0.8, [](const Vec<2>& x, double t) { return 0.5 + 0.4 * std::cos(x[0] + t); });
    for (int n = 0; n < 20; ++n) {
      const double before = s.particles().mass();
      const auto r = s.step(1e9);
      EXPECT_NEAR(s.particles().mass() - before, -r.boundary_outflow, 1e-15 * (1.0 + std::abs(before)) * 50);
    }
  }
}

// Weak consistency of the boundary term, (34) and Appendix A: with u = b, the
// discrete boundary sum Σ w_k φ_k coef F(b)·n of the one-sided terms tends to
// ∮ φ F(b)·n dσ as Δ(ε, h) → 0 and κ' → 0 together (κ' = ε here).
double boundary_sum_error(Method m, double h, double eps, double kappa_prime = -1.0) {
  if (kappa_prime < 0.0) kappa_prime = eps;
  const Vec<2> V(1.0, 0.5);
  auto b = [](const Vec<2>& x, double) { return 1.0 + 0.3 * std::sin(x[0] + 2.0 * x[1]); };
  auto phi = [](const Vec<2>& x) { return 1.0 + x[0] * x[1]; };
  auto p = make_lattice(unit_box<2>(), h);
  for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = b(p.x[k], 0.0);
  auto s = boundary_solver<2>(p, m, V, kBurgersGodunov, eps, kappa_prime, 0.5, b);
  const auto& t = s.boundary_terms();
  double discrete = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto k = t.k[i];
    discrete += s.particles().w[k] * phi(s.particles().x[k]) * t.coef[i] * t.s[i] * 0.5 * t.b[i] * t.b[i];
  }
  // ∮ φ (V·n) b²/2 over the four sides of the unit square.
  using boost::math::quadrature::gauss_kronrod;
  auto side = [&](auto point, double vn) {
    return gauss_kronrod<double, 31>::integrate(
        [&](double r) {
          const Vec<2> x = point(r);
          const double bb = b(x, 0.0);
          return phi(x) * vn * 0.5 * bb * bb;
        },
        0.0, 1.0, 10, 1e-14);
  };
  const double exact = side([](double r) { return Vec<2>(r, 0.0); }, -V[1]) + side([](double r) { return Vec<2>(r, 1.0); }, V[1]) +
                       side([](double r) { return Vec<2>(0.0, r); }, -V[0]) + side([](double r) { return Vec<2>(1.0, r); }, V[0]);
  return (discrete - exact) / std::abs(exact);  // signed: the iterated-limit test needs it
}

TEST(Boundary, BoundaryTermIsWeaklyConsistent) {
  // The defect is O(ε) for both models (κ' = ε): the χ^κ layer and the kernel
  // support shift the effective boundary by a fraction of ε.  The observed
  // order against ε must lie in [0.75, 1.25] on every refinement.
  for (Method m : {Method::forces, Method::ghost}) {
    double previous = 0.0, previous_eps = 0.0;
    for (double h : {1.0 / 20, 1.0 / 40, 1.0 / 80}) {
      const double eps = 0.2 * std::pow(h / 0.05, 0.4);
      const double e = std::abs(boundary_sum_error(m, h, eps));
      std::printf("weak consistency %s h=%g eps=%g rel.err=%g\n", m == Method::forces ? "forces" : "ghost", h, eps, e);
      if (previous > 0.0) {
        const double rate = std::log(e / previous) / std::log(eps / previous_eps);
        EXPECT_GT(rate, 0.75) << h;
        EXPECT_LT(rate, 1.25) << h;
      }
      previous = e;
      previous_eps = eps;
    }
    EXPECT_LT(previous, m == Method::forces ? 0.3 : 0.1);
  }
}

TEST(Boundary, BoundaryForcesTermHasTheIteratedLimitOf34) {
  // (34) is an iterated limit: Δ(ε, h) → 0 at fixed κ' (the sum tends to
  // ∫ F(b) ∇(1 − χ^κ) φ, which differs from ∮ φ F(b)·n by O(κ')), then κ' → 0.
  // At each fixed κ' the refinements settle (the last change is below 2% of
  // the defect: the inner limit is reached to 2%, which moves the order
  // below by at most ±0.06), and the settled defect falls with κ' at an
  // observed order in [0.5, 1.5] (O(κ') expected).  Measured: settled
  // defects −0.730, −0.420, −0.223 at κ' = 0.4, 0.2, 0.1 (orders 0.80,
  // 0.91), last changes 0.04%, 0.23%, 1.8%.  κ' = 0.1 is refined one level
  // further (h down to 1/320; ε shrinks with κ', so Δ(ε, h) needs it).
  double settled_previous = 0.0, kappa_previous = 0.0;
  for (double kappa_prime : {0.4, 0.2, 0.1}) {
    std::vector<double> e;
    const double h0 = kappa_prime < 0.15 ? 1.0 / 80 : 1.0 / 40;
    for (double h : {h0, h0 / 2, h0 / 4})
      e.push_back(boundary_sum_error(Method::forces, h, 0.2 * std::pow(h / 0.05, 0.4) * kappa_prime / 0.4, kappa_prime));
    std::printf("kappa' = %g: relative defects %g %g %g\n", kappa_prime, e[0], e[1], e[2]);
    EXPECT_LT(std::abs(e[2] - e[1]), 0.02 * std::abs(e[2])) << kappa_prime;
    if (settled_previous != 0.0) {
      const double order = std::log(std::abs(e[2]) / settled_previous) / std::log(kappa_prime / kappa_previous);
      EXPECT_GT(order, 0.5) << kappa_prime;
      EXPECT_LT(order, 1.5) << kappa_prime;
    }
    settled_previous = std::abs(e[2]);
    kappa_previous = kappa_prime;
  }
}

// 1D initial–boundary problems of issue 4, through whole scenes, in the
// theory regime ε = 0.04 (h/0.005)^0.4 with κ' = ε.
double ibvp_eps(double h) { return 0.04 * std::pow(h / 0.005, 0.4); }

RunResult run_ibvp(const std::string& method, const std::string& body, double h) {
  const double eps = ibvp_eps(h);
  std::string text = "dimension = 1\nt_end = 0.4\n[domain]\nshape = \"interval\"\nlo = [0.0]\nhi = [1.0]\n" + body +
                     "\n[discretization]\ncfl = 0.5\nh = " + std::to_string(h) + "\neps = " + std::to_string(eps) +
                     "\nkappa_prime = " + std::to_string(eps) + "\n";
  return test_scenes::run_scene_text(text, {"boundary.method=\"" + method + "\""}, "<ibvp>");
}

const char* kEnteringShock = R"(
[model]
flux = "burgers"
[initial]
kind = "constant"
value = 0.0
[exact]
kind = "boundary-riemann"
b_left = 1.0
b_right = 0.0
)";
const char* kBoundaryRarefaction = R"(
[model]
flux = "burgers"
[initial]
kind = "constant"
value = 1.0
[exact]
kind = "boundary-riemann"
b_left = 0.0
b_right = 1.0
)";
// u0 = x: the exact solution x/(1 + t) leaves through x = 1 (u(1, t) ≥ 0.71
// up to t = 0.4).  The datum there, b(1) = −0.6, satisfies |b| ≤ u(1, t),
// so the BLN condition sign(u − b)(F(u) − F(k)) ≥ 0 for k between b and u
// holds with the unconstrained trace: the solution ignores the datum.  At
// x = 0 the trace is 0 and so is the datum.
const char* kOutflowIgnored = R"(
[model]
flux = "burgers"
[initial]
kind = "affine"
slope = 1.0
intercept = 0.0
[exact]
kind = "burgers-linear-profile"
[boundary]
data = "ends"
b_left = 0.0
b_right = -0.6
)";
const char* kDataNotAttained = R"(
[model]
flux = "burgers"
[initial]
kind = "constant"
value = 1.0
[exact]
kind = "boundary-riemann"
b_left = -1.0
b_right = 1.0
)";

TEST(Boundary, InitialBoundaryProblemsConvergeForBothModels) {
  for (const std::string method : {"forces", "ghost"})
    for (const char* body : {kEnteringShock, kBoundaryRarefaction, kOutflowIgnored, kDataNotAttained}) {
      double previous = 1e9;
      for (double h : {0.01, 0.005, 0.0025}) {
        const RunResult r = run_ibvp(method, body, h);
        ASSERT_TRUE(r.errors);
        EXPECT_LT(r.errors->l1, previous) << method << " h = " << h << "\n" << body;
        previous = r.errors->l1;
        // The mass balance holds to round-off through the whole run.
        EXPECT_NEAR(r.mass_final - r.mass_initial + r.boundary_outflow, 0.0, 1e-12);
      }
      EXPECT_LT(previous, 0.03) << method << "\n" << body;
    }
}

// The particle nearest the wall at x = `wall` among those at least
// `layer` from it (forces: the particles inside the cut-off layer y < κ'
// only see the boundary term and are not the trace).
std::size_t particle_next_to_wall(const RunResult& r, double wall, double layer) {
  std::size_t best = r.u.size();
  for (std::size_t k = 0; k < r.u.size(); ++k)
    if (std::abs(r.x[k] - wall) >= layer && (best == r.u.size() || std::abs(r.x[k] - wall) < std::abs(r.x[best] - wall)))
      best = k;
  return best;
}

TEST(Boundary, OutflowDatumIsIgnored) {
  // kOutflowIgnored: at x = 1 the trace is 1/1.4 ≈ 0.714 and the datum −0.6.
  // The last particle (beyond the cut-off layer for forces) approaches the
  // exact x/1.4 under refinement and stays far from the datum; a scheme that
  // imposed b would pull it towards −0.6 by O(1).
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e9;
    for (double h : {0.01, 0.005, 0.0025}) {
      const RunResult r = run_ibvp(method, kOutflowIgnored, h);
      const std::size_t last = particle_next_to_wall(r, 1.0, method == "forces" ? ibvp_eps(h) : 0.0);
      const double distance = std::abs(r.u[last] - r.x[last] / 1.4);
      std::printf("outflow %s h=%g: u(%g) = %g, exact %g\n", method.c_str(), h, r.x[last], r.u[last], r.x[last] / 1.4);
      EXPECT_LT(distance, previous) << method << " h = " << h;
      previous = distance;
    }
    EXPECT_LT(previous, 0.05) << method;  // vs 1.3 between the trace and the datum
  }
}

TEST(Boundary, ComputedTraceIsTheBlnTraceNotTheDatum) {
  // u0 = 1, b(0) = −1 for Burgers: the boundary Riemann problem (−1 | 1) is a
  // transonic fan, the BLN trace at x = 0 is 0, and the datum −1 is never
  // attained.  The particle next to the wall approaches the trace.
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e9;
    for (double h : {0.01, 0.005, 0.0025}) {
      const RunResult r = run_ibvp(method, kDataNotAttained, h);
      const std::size_t first = particle_next_to_wall(r, 0.0, method == "forces" ? ibvp_eps(h) : 0.0);
      const double exact_at_first = r.x[first] / 0.4;  // the fan u = x/t near the wall
      const double distance_to_trace = std::abs(r.u[first] - exact_at_first);
      EXPECT_LT(distance_to_trace, previous) << method;
      EXPECT_GT(std::abs(r.u[first] + 1.0), 0.8) << method;  // far from the datum −1
      previous = distance_to_trace;
    }
    EXPECT_LT(previous, 0.1) << method;
  }
}

}  // namespace
}  // namespace sphconv

namespace sphconv {
namespace {

// A 2D box problem with boundary data, a space-dependent flux and a source:
// reference/'s manufactured solution (b = u_ex on ∂Ω), both models; the
// L¹_loc error decreases under refinement in the theory regime.
TEST(Boundary, ManufacturedBoxProblemConvergesForBothModels) {
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 1e9;
    for (double h : {0.04, 0.02}) {
      const RunResult r = test_scenes::run_manufactured("shape = \"box\"\nlo = [0.0, 0.0]\nhi = [1.0, 1.0]", method, h);
      ASSERT_TRUE(r.errors);
      EXPECT_LT(r.errors->l1_loc, 0.75 * previous) << method << " h = " << h;
      previous = r.errors->l1_loc;
    }
    EXPECT_LT(previous, 0.01) << method;
  }
}

}  // namespace
}  // namespace sphconv
