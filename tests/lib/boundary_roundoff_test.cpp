// Boundary forces (36) without round-off terms: a particle whose pairs are all
// uncut has θ_k ñ_k = −Σ_l w_l 2 A_kl ≈ 1e-15 of the sum on a lattice, and that
// noise is not a boundary term (lib/method/boundary_model.cpp).  Kept, its incremental
// coefficient C(ñ_k, u_k, b) entered the CFL bound (46) at full weight, so τ
// depended on a datum the solution never attains.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/method/boundary_model.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

// u0 = 1 on [0, 1], Burgers: at x = 0 the boundary Riemann problem (b | 1) with
// b < 0 is a transonic fan, the BLN trace is 0 and g = f(0) = 0 for every
// b ≤ 0 — the datum is lost.  (At x = 1 the datum 1 equals the state.)
const char* kLostDatum = R"(dimension = 1
t_end = 0.4
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
[model]
flux = "burgers"
[initial]
kind = "constant"
value = 1.0
[boundary]
method = "forces"
data = "ends"
b_right = 1.0
[discretization]
cfl = 0.5
)";

TEST(BoundaryRoundOff, ALostDatumGivesBitwiseTheSameRunUnderCflStepping) {
  for (double h : {0.01, 0.005}) {
    const double eps = 0.04 * std::pow(h / 0.005, 0.4);
    const std::vector<std::string> z{"discretization.h=" + std::to_string(h), "discretization.eps=" + std::to_string(eps),
                                     "discretization.kappa_prime=" + std::to_string(eps)};
    auto with = [&](const std::string& b) {
      auto sets = z;
      sets.push_back("boundary.b_left=" + b);
      return test_scenes::run_scene_text(kLostDatum, sets, "<lost datum>");
    };
    const RunResult a = with("-1.0"), b = with("-3.0");
    // Before: 118 against 151 steps at h = 0.01, u apart by 1.5e-3.
    EXPECT_EQ(a.steps, b.steps) << "h = " << h;
    EXPECT_EQ(a.tau_min, b.tau_min) << "h = " << h;
    ASSERT_EQ(a.u.size(), b.u.size());
    for (std::size_t k = 0; k < a.u.size(); ++k) EXPECT_EQ(a.u[k], b.u[k]) << "h = " << h << ", particle " << k;
  }
}

TEST(BoundaryRoundOff, EveryKeptThetaIsAboveRoundOffOfItsSum) {
  const double h = 0.01, eps = 0.0303;
  auto p = make_lattice(PeriodicBox<1>{}, h);
  std::fill(p.u.begin(), p.u.end(), 1.0);
  const Kernel<1> kernel(KernelKind::wendland_c2, eps);
  PeriodicBox<1> box;
  auto domain = std::make_shared<BoxDomain<1>>(box);
  auto forces = std::make_shared<BoundaryForces<1>>(domain, kernel, eps, [](const Vec<1>&, double) { return -3.0; });
  SolverConfig<1> c;
  c.box = box;
  c.eps = eps;
  c.velocity = std::make_shared<ConstantField<1>>(Vec<1>(1.0));
  c.boundary = forces;
  Solver<1> s(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
  // The terms kept are those of the particles with a cut pair (a midpoint
  // within κ' of a wall, where χ < 1): y_k < κ' + ε/2 at most.
  const auto& one_sided = s.boundary_terms();
  std::size_t cut = 0;
  for (std::size_t k = 0; k < s.particles().size(); ++k) {
    bool has_cut_pair = false;
    const auto& t = s.pair_terms();
    const auto& x = s.particles().x;
    for (std::size_t q = 0; q < t.size(); ++q)
      if (t.k[q] == k || t.l[q] == k) {
        const double mid = 0.5 * (x[t.k[q]][0] + x[t.l[q]][0]);  // x_kl (no wrap: walls)
        has_cut_pair = has_cut_pair || std::min(mid, 1.0 - mid) < eps;
      }
    cut += has_cut_pair;
  }
  EXPECT_EQ(one_sided.size(), cut);
  for (double theta : forces->theta()) EXPECT_GT(theta, 1e-10);
  EXPECT_LT(forces->equilibrium_defect(), 1e-12);  // the dropped ones count as the lattice's defect
}

}  // namespace
}  // namespace sphconv
