// The two pair loops (lib/method/flux_kernel.hpp) and the thread schedule
// (lib/method/slab_schedule.hpp): stored pairs and pairs on the fly give the same
// bits, and so do 1 and 2 threads; mass is conserved (27) to round-off on
// every path.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "lib/method/boundary_model.hpp"
#include "lib/method/domain.hpp"
#include "lib/method/flux_kernel.hpp"
#include "lib/method/neighbours.hpp"
#include "lib/method/near_candidates.hpp"
#include "lib/method/pair_geometry.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/slab_schedule.hpp"
#include "lib/method/vector_field.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/thread_count.hpp"

namespace sphconv {
namespace {

// The particle spacing and support radius of a case; 0: the defaults below.
struct Spacing {
  double h = 0.0, eps = 0.0;
};

template <int dim>
std::vector<double> run(PairStorage storage, int threads, bool moving, NumericalFluxKind nf, bool space_dependent,
                        double* mass_drift = nullptr, Spacing spacing = {}) {
  const ScopedThreadCount thread_count(threads);
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  auto p = make_jittered_lattice(box, spacing.h > 0.0 ? spacing.h : dim == 1 ? 0.002 : dim == 2 ? 0.02 : 0.08, 0.5, 7);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (double& u : p.u) u = U(rng);
  SolverConfig<dim> c;
  c.box = box;
  c.eps = spacing.eps > 0.0 ? spacing.eps : dim == 1 ? 0.011 : dim == 2 ? 0.07 : 0.25;
  c.cfl = 0.5;
  if (space_dependent)
    c.velocity = std::make_shared<SineField<dim>>(1.0, 0.0, 1.0);
  else
    c.velocity = std::make_shared<ConstantField<dim>>(Vec<dim>::Ones());
  if (moving) c.advection = std::make_shared<ConstantField<dim>>(Vec<dim>::Constant(0.7));
  c.pair_storage = storage;
  Solver<dim> s(c, p, make_flux_kernel({FluxKind::burgers, 1.0, nf}));
  const double m0 = s.particles().mass();
  for (int i = 0; i < 12; ++i) s.step(1.0);
  if (mass_drift) *mass_drift = std::abs(s.particles().mass() - m0);
  std::vector<double> u(s.particles().size());
  for (std::size_t k = 0; k < u.size(); ++k) u[s.particles().id[k]] = s.particles().u[k];
  return u;
}

template <int dim>
void expect_same_bits(bool moving, NumericalFluxKind nf, bool space_dependent, Spacing spacing = {}) {
  double drift = 0.0;
  const auto ref = run<dim>(PairStorage::stored, 1, moving, nf, space_dependent, &drift, spacing);
  EXPECT_LT(drift, 1e-13);
  const auto stored2 = run<dim>(PairStorage::stored, 2, moving, nf, space_dependent, nullptr, spacing);
  const auto fly1 = run<dim>(PairStorage::on_the_fly, 1, moving, nf, space_dependent, &drift, spacing);
  EXPECT_LT(drift, 1e-13);
  const auto fly2 = run<dim>(PairStorage::on_the_fly, 2, moving, nf, space_dependent, nullptr, spacing);
  ASSERT_EQ(ref.size(), fly1.size());
  std::size_t differ_threads = 0, differ_fly = 0, differ_fly2 = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    differ_threads += ref[k] != stored2[k];
    differ_fly += ref[k] != fly1[k];
    differ_fly2 += ref[k] != fly2[k];
  }
  EXPECT_EQ(differ_threads, 0u) << "stored, 1 vs 2 threads";
  EXPECT_EQ(differ_fly, 0u) << "stored vs on the fly";
  EXPECT_EQ(differ_fly2, 0u) << "stored vs on the fly, 2 threads";
}

TEST(PairStorage, SameBits1D) { expect_same_bits<1>(false, NumericalFluxKind::godunov, false); }
TEST(PairStorage, SameBits2D) {
  for (auto nf : {NumericalFluxKind::godunov, NumericalFluxKind::rusanov, NumericalFluxKind::lax_friedrichs,
                  NumericalFluxKind::engquist_osher})
    expect_same_bits<2>(false, nf, false);
}
TEST(PairStorage, SameBits3D) { expect_same_bits<3>(false, NumericalFluxKind::rusanov, false); }
TEST(PairStorage, SameBitsSpaceDependentVelocity) { expect_same_bits<2>(false, NumericalFluxKind::godunov, true); }
TEST(PairStorage, SameBitsMovingParticles) { expect_same_bits<2>(true, NumericalFluxKind::godunov, false); }

// Sets the scalar-only mode of the candidate filter for a scope.
class ScalarCandidates {
 public:
  explicit ScalarCandidates(bool on) { near_candidates_scalar_only() = on; }
  ~ScalarCandidates() { near_candidates_scalar_only() = false; }
};

// The scalar form of the on-the-fly candidate filter (taken on a CPU without
// AVX-512; lib/method/near_candidates.hpp), forced here: the same bits too.
TEST(PairStorage, SameBitsWithTheScalarCandidateFilter) {
  const ScalarCandidates mode(true);
  expect_same_bits<1>(false, NumericalFluxKind::godunov, false);
  expect_same_bits<2>(false, NumericalFluxKind::godunov, false);
  expect_same_bits<3>(false, NumericalFluxKind::rusanov, false);
  expect_same_bits<2>(true, NumericalFluxKind::godunov, true);
}
TEST(PairStorage, SameBitsMovingWithASpaceDependentVelocity) {
  expect_same_bits<2>(true, NumericalFluxKind::godunov, true);
}

// The right-hand side itself, not only u after some steps (C and the CFL
// sums reach u only through the largest Γ_k C_k): mass rate, C_k and
// Γ_k = Σ_l w_l 2|A_kl| of every particle, on the fly against stored pairs
// with add_cfl_sums, bitwise.  Random points: rows of every length, empty
// ones, many short rows in one chunk and rows across several chunks.
// Returns the mean number of pairs a row.
template <int dim>
double expect_same_right_hand_side(std::size_t n, double eps, NumericalFluxKind nf, bool scalar) {
  const ScalarCandidates mode(scalar);
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  std::mt19937_64 rng(17 + dim);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<Vec<dim>> x(n);
  for (auto& p : x)
    for (int i = 0; i < dim; ++i) p[i] = U(rng) * U(rng);  // denser towards 0: row lengths vary
  std::vector<double> u(n), w(n);
  for (std::size_t k = 0; k < n; ++k) u[k] = 2.0 * U(rng) - 1.0, w[k] = (0.5 + U(rng)) / static_cast<double>(n);
  const CellList<dim> cells(box, eps);
  const Kernel<dim> kernel(KernelKind::wendland_c2, eps);
  const ConstantField<dim> V(Vec<dim>::LinSpaced(0.3, 1.1));
  const auto flux = make_flux_kernel({FluxKind::burgers, 1.0, nf});

  PairGeometry<dim> geometry;
  build_pair_geometry(cells, kernel, x, geometry);
  PairTerms terms;
  terms.k.assign(geometry.list.k.begin(), geometry.list.k.end());
  terms.l.assign(geometry.list.l.begin(), geometry.list.l.end());
  terms.slab_start = geometry.list.slab_start;
  terms.passes = slab_passes(cells.slabs(), true);
  for (std::size_t p = 0; p < geometry.size(); ++p) {
    terms.coef.push_back(2.0 * geometry.abs_a[p]);
    terms.s.push_back(V(geometry.mid[p], 0.0).dot(geometry.n[p]));
  }
  std::vector<double> rate(n, 0.0), c(n, 0.0), gamma(n, 0.0);
  flux->pairs(terms, w.data(), u.data(), rate.data(), c.data());
  add_cfl_sums(terms, w.data(), gamma.data());

  cells.bin(x);
  const OnTheFlyPairs<dim> fly{&cells, &x, &kernel, &V, 0.0, slab_passes(cells.slabs(), true)};
  std::vector<double> rate2(n, 0.0), c2(n, 0.0), gamma2(n, 0.0);
  flux->pairs(fly, w.data(), u.data(), rate2.data(), c2.data(), gamma2.data());

  std::size_t differ = 0, empty = 0;
  for (std::size_t k = 0; k < n; ++k) {
    differ += rate[k] != rate2[k] || c[k] != c2[k] || gamma[k] != gamma2[k];
    empty += gamma[k] == 0.0;
  }
  EXPECT_EQ(differ, 0u) << dim << "D, " << n << " points, " << geometry.size() << " pairs";
  EXPECT_GT(empty, 0u);  // some rows without pairs
  return static_cast<double>(geometry.size()) / static_cast<double>(n);
}

TEST(PairStorage, SameRightHandSideOnTheFly) {
  for (bool scalar : {false, true}) {
    // Sparse, slabs of a few hundred points: where they are sparsest a chunk
    // fills with 64 rows before it has 64 pairs (seen by counting once).
    EXPECT_LT(expect_same_right_hand_side<3>(8000, 0.03, NumericalFluxKind::godunov, scalar), 4.0);
    EXPECT_GT(expect_same_right_hand_side<1>(3000, 0.002, NumericalFluxKind::godunov, scalar), 4.0);
    EXPECT_GT(expect_same_right_hand_side<2>(4000, 0.03, NumericalFluxKind::godunov, scalar), 10.0);
    EXPECT_GT(expect_same_right_hand_side<2>(4000, 0.03, NumericalFluxKind::rusanov, scalar), 10.0);
    // Rows across chunks: ~60 pairs a row on average, hundreds where the points are dense.
    EXPECT_GT(expect_same_right_hand_side<3>(6000, 0.12, NumericalFluxKind::rusanov, scalar), 30.0);
  }
}

// A support so wide that each periodic axis is one cell: the minimum image
// per candidate, the pairs handed over one by one (rows of 100 to 200 pairs,
// cut by the chunk's end).
TEST(PairStorage, SameBitsWhenAnAxisIsOneCell) {
  expect_same_bits<1>(false, NumericalFluxKind::godunov, false, {0.004, 0.4});
  expect_same_bits<2>(true, NumericalFluxKind::rusanov, false, {0.05, 0.4});
}

TEST(PairStorage, OnTheFlyRefusesABoundaryModel) {
  PeriodicBox<1> box;
  SolverConfig<1> c;
  c.box = box;
  c.eps = 0.05;
  c.velocity = std::make_shared<ConstantField<1>>(Vec<1>(1.0));
  c.pair_storage = PairStorage::on_the_fly;
  auto domain = std::make_shared<BoxDomain<1>>(box);
  c.boundary = std::make_shared<BoundaryForces<1>>(domain, Kernel<1>(KernelKind::wendland_c2, c.eps), 0.05,
                                                   [](const Vec<1>&, double) { return 0.0; });
  EXPECT_THROW(Solver<1>(c, make_lattice(box, 0.01), make_flux_kernel({})), std::invalid_argument);
}

// A constant advection field as the solver's general path sees it: the same
// values, but said to depend on x, so the motion takes RK4 with every stage
// evaluated.
class SeenAsVarying final : public VectorField<2> {
 public:
  explicit SeenAsVarying(Vec<2> a) : a_(a) {}
  Vec<2> operator()(const Vec<2>&, double) const override { return a_; }
  double divergence(const Vec<2>&, double) const override { return 0.0; }
  bool depends_on_x() const override { return true; }

 private:
  Vec<2> a_;
};

// The translation's shortcut in Solver::move_particles (the increments once)
// moves the particles and their weights bitwise as the general RK4 does, with
// several substeps per step.
TEST(PairStorage, ATranslationMovesBitwiseAsTheGeneralMotion) {
  PeriodicBox<2> box;
  box.periodic.fill(true);
  const Vec<2> a(0.9, -0.4);
  std::vector<std::vector<double>> runs;
  for (bool general : {false, true}) {
    auto p = make_jittered_lattice(box, 0.05, 0.5, 3);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (double& u : p.u) u = U(rng);
    SolverConfig<2> c;
    c.box = box;
    c.eps = 0.15;
    c.cfl = 0.5;
    c.velocity = std::make_shared<ConstantField<2>>(Vec<2>::Ones());
    c.advection = general ? std::shared_ptr<VectorField<2>>(std::make_shared<SeenAsVarying>(a))
                          : std::make_shared<ConstantField<2>>(a);
    c.pair_storage = PairStorage::on_the_fly;
    Solver<2> s(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
    for (int i = 0; i < 5; ++i) s.step(1.0);
    std::vector<double> out;
    for (std::size_t k = 0; k < s.particles().size(); ++k)
      out.insert(out.end(), {s.particles().x[k][0], s.particles().x[k][1], s.particles().w[k], s.particles().u[k]});
    runs.push_back(out);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < runs[0].size(); ++i) differ += runs[0][i] != runs[1][i];
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace sphconv
