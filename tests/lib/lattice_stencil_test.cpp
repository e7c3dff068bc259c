// The lattice's pairs as one stencil (lib/method/lattice_stencil.hpp): the
// sites are found in any order and nothing but a lattice is taken for one;
// the stencil has the stored pairs' neighbours; a run equals the stored-pairs
// run to round-off (the geometry oΔ against x_l − x_k, and the sums' order),
// for every numerical flux and dimension; 1 and 2 threads give the same bits;
// mass (27) and a uniform state (32) are kept to round-off.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "lib/method/boundary_model.hpp"
#include "lib/method/domain.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/thread_count.hpp"
#include "tests/lib/periodic_cloud.hpp"

namespace sphconv {
namespace {

using test_clouds::random_state;
using test_clouds::unit_periodic_box;

template <int dim>
ParticleSet<dim> shuffled(ParticleSet<dim> p, unsigned seed) {
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  p.permute(order);
  return p;
}

TEST(LatticeOrder, FindsTheSitesOfAShuffledLatticeInRowMajorOrder) {
  PeriodicBox<2> box = unit_periodic_box<2>();
  box.hi = Vec<2>(2.0, 1.0);  // n = (20, 10)
  const auto p = shuffled(make_lattice(box, 0.1), 5);
  std::vector<long> n;
  const auto order = lattice_order(box, p.x, n);
  ASSERT_EQ(order.size(), p.size());
  EXPECT_EQ(n, (std::vector<long>{20, 10}));
  // Row-major: the last axis fastest, each step of it one Δ (mod the period).
  for (std::size_t site = 1; site < order.size(); ++site) {
    const Vec<2> d = box.displacement(p.x[order[site - 1]], p.x[order[site]]);
    if (site % 10 == 0)
      EXPECT_NEAR(d[0], 0.1, 1e-12) << site;
    else
      EXPECT_NEAR(d[1], 0.1, 1e-12) << site;
  }
}

TEST(LatticeOrder, TakesNothingButALatticeOfAPeriodicBox) {
  std::vector<long> n;
  const PeriodicBox<2> box = unit_periodic_box<2>();
  EXPECT_TRUE(lattice_order(box, make_jittered_lattice(box, 0.1, 0.5, 3).x, n).empty());
  PeriodicBox<2> walls;  // not periodic
  EXPECT_TRUE(lattice_order(walls, make_lattice(walls, 0.1).x, n).empty());
  auto p = make_lattice(box, 0.1);
  p.x[7] = p.x[8];  // two particles on one site, one site empty
  EXPECT_TRUE(lattice_order(box, p.x, n).empty());
  auto q = make_lattice(box, 0.1);
  q.x[3][0] += 1e-6;  // off its site by 1e-5 Δ
  EXPECT_TRUE(lattice_order(box, q.x, n).empty());
}

template <int dim>
SolverConfig<dim> config(PairStorage storage, double eps, bool space_time_velocity = false) {
  SolverConfig<dim> c;
  c.box = unit_periodic_box<dim>();
  c.eps = eps;
  c.cfl = 0.5;
  c.velocity = std::make_shared<ConstantField<dim>>(Vec<dim>::LinSpaced(0.4, 1.0));
  if (space_time_velocity) c.velocity = std::make_shared<SineField<dim>>(1.0, 0.0, 1.0);
  c.pair_storage = storage;
  return c;
}

template <int dim>
double h_of() {
  return dim == 1 ? 0.002 : dim == 2 ? 0.02 : 0.0625;
}

// u after steps in creation order, the τ of each step and the mass drift.
template <int dim>
struct Run {
  std::vector<double> u, tau;
  double mass_drift = 0.0;
  NeighbourStats neighbours;
};

template <int dim>
Run<dim> run(PairStorage storage, NumericalFluxKind nf, int threads, FluxKind flux = FluxKind::burgers) {
  const ScopedThreadCount thread_count(threads);
  const double h = h_of<dim>();
  auto p = shuffled(random_state(make_lattice(unit_periodic_box<dim>(), h), -1.0, 1.0, 11), 2);
  Solver<dim> s(config<dim>(storage, 3.2 * h), p, make_flux_kernel({flux, 1.0, nf}));
  Run<dim> r;
  r.neighbours = s.neighbour_stats();
  const double m0 = s.particles().mass();
  for (int i = 0; i < 10; ++i) r.tau.push_back(s.step(1.0).tau);
  r.mass_drift = std::abs(s.particles().mass() - m0);
  r.u.resize(s.particles().size());
  for (std::size_t k = 0; k < r.u.size(); ++k) r.u[s.particles().id[k]] = s.particles().u[k];
  return r;
}

template <int dim>
void expect_lattice_is_stored(NumericalFluxKind nf, FluxKind flux = FluxKind::burgers) {
  const Run<dim> stored = run<dim>(PairStorage::stored, nf, 1, flux);
  const Run<dim> lattice = run<dim>(PairStorage::lattice, nf, 1, flux);
  const Run<dim> lattice2 = run<dim>(PairStorage::lattice, nf, 2, flux);
  EXPECT_EQ(lattice.neighbours.min, stored.neighbours.min);
  EXPECT_EQ(lattice.neighbours.max, stored.neighbours.max);
  EXPECT_LT(lattice.mass_drift, 1e-13);
  double du = 0.0;
  std::size_t differ_threads = 0;
  for (std::size_t k = 0; k < stored.u.size(); ++k) {
    du = std::max(du, std::abs(lattice.u[k] - stored.u[k]));
    differ_threads += lattice.u[k] != lattice2.u[k];
  }
  // Where C of (30) is a quotient (φ(u) − g)/(v − u) (Engquist–Osher, and
  // Godunov but for Burgers' closed form), a round-off δ in g becomes
  // δ/|v − u| in C, and random data have pairs with |v − u| ~ 1e-4: so τ,
  // and with it u, agree to ~1e-12 there (measured 5e-12 in τ, 2e-13 in u),
  // and to ~1e-13 with the closed forms (Rusanov, Lax–Friedrichs, Godunov
  // for Burgers).
  const bool quotient = nf == NumericalFluxKind::engquist_osher ||
                        (nf == NumericalFluxKind::godunov && flux != FluxKind::burgers);
  const double tau_rtol = quotient ? 1e-10 : 1e-12, u_tol = quotient ? 1e-12 : 1e-13;
  // Ten steps of u ∈ [−1, 1]: the geometry's and the sums' round-off only.
  EXPECT_LT(du, u_tol) << numerical_flux_name(nf);
  EXPECT_GT(du, 0.0) << "not bitwise expected (oΔ against x_l − x_k): is the lattice path taken?";
  // τ = cfl / max_k Γ_k C_k (2.5e-13 relative measured with the closed forms).
  for (std::size_t i = 0; i < stored.tau.size(); ++i)
    EXPECT_NEAR(lattice.tau[i], stored.tau[i], tau_rtol * stored.tau[i]) << numerical_flux_name(nf) << " step " << i;
  EXPECT_EQ(differ_threads, 0u) << "1 vs 2 threads";
}

TEST(LatticeStencil, EqualsStoredPairs1D) {
  for (auto nf : {NumericalFluxKind::godunov, NumericalFluxKind::rusanov}) expect_lattice_is_stored<1>(nf);
}
TEST(LatticeStencil, EqualsStoredPairs2DForEveryNumericalFlux) {
  for (auto nf : {NumericalFluxKind::godunov, NumericalFluxKind::rusanov, NumericalFluxKind::lax_friedrichs,
                  NumericalFluxKind::engquist_osher})
    expect_lattice_is_stored<2>(nf);
  expect_lattice_is_stored<2>(NumericalFluxKind::godunov, FluxKind::buckley_leverett);
}
TEST(LatticeStencil, EqualsStoredPairs3D) { expect_lattice_is_stored<3>(NumericalFluxKind::godunov); }

TEST(LatticeStencil, KeepsAUniformStateAtRest) {
  // (32): Σ_l A_kl = 0 on a lattice, so a uniform u has zero rate; here to
  // round-off of the ±o pairs summed apart.
  const auto box = unit_periodic_box<2>();
  auto p = make_lattice(box, 0.02);
  std::fill(p.u.begin(), p.u.end(), 0.7);
  Solver<2> s(config<2>(PairStorage::lattice, 0.07), p, make_flux_kernel({}));
  for (int i = 0; i < 5; ++i) s.step(1.0);
  double dev = 0.0;
  for (double u : s.particles().u) dev = std::max(dev, std::abs(u - 0.7));
  EXPECT_LT(dev, 1e-14);
}

TEST(LatticeStencil, CflSumsAreTheStoredOnes) {
  const auto p = random_state(make_lattice(unit_periodic_box<2>(), 0.025), 0.0, 1.0, 4);
  Solver<2> a(config<2>(PairStorage::stored, 0.09), p, make_flux_kernel({}));
  Solver<2> b(config<2>(PairStorage::lattice, 0.09), p, make_flux_kernel({}));
  std::vector<double> ga(p.size()), gb(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    ga[a.particles().id[k]] = a.cfl_sums()[k];
    gb[b.particles().id[k]] = b.cfl_sums()[k];
  }
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(gb[k], ga[k], 1e-13 * ga[k]) << k;
}

TEST(LatticeStencil, RefusesWhatIsNotOneStencil) {
  const auto box = unit_periodic_box<2>();
  const auto lattice = make_lattice(box, 0.05);
  const auto flux = [] { return make_flux_kernel({}); };
  EXPECT_THROW(Solver<2>(config<2>(PairStorage::lattice, 0.15), make_jittered_lattice(box, 0.05, 0.5, 1), flux()),
               std::invalid_argument);
  EXPECT_THROW(Solver<2>(config<2>(PairStorage::lattice, 0.15, true), lattice, flux()), std::invalid_argument);
  auto moving = config<2>(PairStorage::lattice, 0.15);
  moving.advection = std::make_shared<ConstantField<2>>(Vec<2>::Ones());
  EXPECT_THROW(Solver<2>(moving, lattice, flux()), std::invalid_argument);
  EXPECT_THROW(Solver<2>(config<2>(PairStorage::lattice, 0.55), lattice, flux()), std::invalid_argument)
      << "ε ≥ L/2: a pair would meet two images";
  auto walls = config<2>(PairStorage::lattice, 0.15);
  walls.box.periodic.fill(false);
  EXPECT_THROW(Solver<2>(walls, lattice, flux()), std::invalid_argument);
}

}  // namespace
}  // namespace sphconv
