// A run that went unstable is never a result: blow-up is judged against the
// bound M the problem admits (data and boundary values, scaled by the weight
// ratios of moving particles, grown by the source; lib/method/solver.cpp), not an
// absolute number; and moving particles that no longer make a quadrature of
// Ω (Σ w(t) against Σ w(0)) stop the run.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/thread_count.hpp"
#include "lib/method/vector_field.hpp"
#include "lib/harness/sweep.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

// Linear advection of sin 2πx (|u0| ≤ 1), periodic, 50 particles, cfl = 3.
const std::string kAdvection = test_scenes::periodic_sine_advection(16.0, 3.0);

TEST(Instability, BlowUpIsRelativeToTheData) {
  // cfl = 3 is 3× the CFL bound: the highest lattice modes grow each step.
  // Against the old absolute |u| > 1e6 this ran to t = 16 and was a result;
  // against 10 M with M = max |u0| it stops long before |u| reaches 1e6.
  try {
    test_scenes::run_scene_text(kAdvection);
    FAIL() << "cfl = 3 did not blow up";
  } catch (const BlowUp& e) {
    EXPECT_GT(e.step, 1);
    EXPECT_NEAR(e.bound, 10.0, 0.01);  // 10 × max |cell average of sin 2πx| = 10 × 0.99934
    EXPECT_GT(std::abs(e.u), e.bound);
    EXPECT_LT(std::abs(e.u), 1e3);
    EXPECT_NE(std::string(e.what()).find("beyond the bound"), std::string::npos);
  }
  // Data of size 2e6 under cfl = 0.5 is stable: no "blow-up" at step 1.
  const RunResult r = test_scenes::run_scene_text(kAdvection, {"initial.amplitude=2e6", "discretization.cfl=0.5", "t_end=1.0"});
  EXPECT_GT(r.u_max, 1e6);
  EXPECT_NEAR(r.admissible_bound, 2e6, 2e6 * 1e-3);
  EXPECT_LE(r.u_max, r.admissible_bound);
}

// Compression by the sine advection field a = sin 2πx (V = 0): u_k w_k is
// carried, so u grows by w(0)/w(t) where particles gather at x = 1/2.
const char* kCompression = R"(dimension = 1
t_end = 0.5
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true
[model]
flux = "linear"
velocity = [0.0]
advection = "sine"
advection_parameters = { amplitude = 1.0 }
[initial]
kind = "sine"
[discretization]
h = 0.01
eps = 0.04
tau = 0.001
)";

// A NaN or an infinity in u stops the step that meets it, and the report
// names the first particle (in storage order) that is out of bounds, on
// stored pairs, on the fly and on the lattice, with 1 and 2 threads.  With
// 10,000 particles the update's blow-up test runs in blocks of 4,096 on
// the threads: the bad values sit in blocks 1 and 2, or in 0 and 2.
TEST(Instability, NonFiniteValuesStopTheFirstStep) {
  PeriodicBox<1> box;
  box.periodic[0] = true;
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()})
    for (PairStorage storage : {PairStorage::stored, PairStorage::on_the_fly, PairStorage::lattice})
      for (std::size_t first_bad : {std::size_t{4100}, std::size_t{40}})
        for (int threads : {1, 2}) {
          const ScopedThreadCount thread_count(threads);
          SolverConfig<1> c;
          c.box = box;
          c.eps = 4e-4;
          c.tau = 1e-5;
          c.velocity = std::make_shared<ConstantField<1>>(Vec<1>(1.0));
          c.pair_storage = storage;
          ParticleSet<1> p = make_lattice(box, 1e-4);
          ASSERT_EQ(p.size(), 10000u);
          for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = std::sin(2.0 * M_PI * p.x[k][0]);
          p.u[9000] = bad, p.u[first_bad] = bad;  // two: the report must name the first
          Solver<1> s(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
          try {
            s.step(1.0);
            ADD_FAILURE() << "u = " << bad << " was stepped over";
          } catch (const BlowUp& e) {
            EXPECT_EQ(e.step, 1);
            const auto& u = s.particles().u;
            std::size_t first = 0;
            while (first < u.size() && std::isfinite(u[first]) && std::abs(u[first]) <= e.bound) ++first;
            ASSERT_LT(first, u.size());
            EXPECT_EQ(e.particle, s.particles().id[first]);
            EXPECT_FALSE(std::isfinite(e.u));
            if (first_bad > 4096) {
              EXPECT_GE(first, 4096u) << "the first bad particle is in block 1";
            }
          }
        }
}

TEST(Instability, TheBoundGrowsWithTheWeightRatioAndTheSource) {
  // t = 0.5: w(t)/w(0) down to 0.043, so u reaches ~15 from data ≤ 1 — above
  // 10 max |u0|, and not a blow-up: M carries the factor max w^n/w^{n+1}.
  const RunResult r = test_scenes::run_scene_text(kCompression);
  EXPECT_GT(r.u_max, 10.0);
  EXPECT_LE(r.u_max, r.admissible_bound);
  EXPECT_LT(r.w_ratio_min, 0.05);
  EXPECT_LT(r.quadrature_loss, 1e-3);  // the quadrature still holds
  // A growing source S = 2u without transport (V = 0, τ = 0.01): forward
  // Euler gives u = u0 1.02^200 ≈ 52.5 u0 at t = 2, and M follows it (forward
  // Euler of dM/dt = sup_{|u| ≤ M} |S| = 2M) to round-off.
  const char* source = R"(dimension = 1
t_end = 2.0
[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true
[model]
flux = "linear"
velocity = [0.0]
source = "linear"
source_parameters = { rate = -2.0 }
[initial]
kind = "sine"
[discretization]
h = 0.02
eps = 0.08
tau = 0.01
)";
  const RunResult g = test_scenes::run_scene_text(source);
  EXPECT_NEAR(g.u_max, g.data_hi * std::pow(1.02, 200), 1e-12 * g.u_max);
  EXPECT_NEAR(g.admissible_bound, g.data_hi * std::pow(1.02, 200), 1e-12 * g.u_max);
}

TEST(Instability, LostQuadratureStopsTheRun) {
  // t = 1: nearly every particle is within 1e-3 of x = 1/2; Σ w falls below
  // 0.99 |Ω| at t = 0.579 (the particles no longer sample the expanding
  // region about x = 0, where the flow map puts most of Ω).
  try {
    test_scenes::run_scene_text(kCompression, {"t_end=1.0"});
    FAIL() << "quadrature loss not reported";
  } catch (const QuadratureLost& e) {
    EXPECT_GT(e.step, 500);
    EXPECT_LT(e.sum_ratio, 0.99);
    EXPECT_GT(e.sum_ratio, 0.98);  // stopped at the first step past the threshold
    EXPECT_LT(e.w_ratio_min, 0.03);
    EXPECT_NEAR(e.x[0], 0.5, 1e-3);  // the most compressed particle
    EXPECT_NE(std::string(e.what()).find("quadrature lost"), std::string::npos);
  }
  // In a sweep it is an instability, recorded with its step, never an error value.
  std::string text = kCompression;
  text.replace(text.find("t_end = 0.5"), 11, "t_end = 1.0");
  Study s = parse_study(toml::parse(text + "[sweep]\nregime = \"fixed-neighbours\"\nh = [0.01]\neps0 = 0.04\n"),
                        "<compression>");
  const SweepOutcome o = run_sweep(s, {});
  ASSERT_EQ(o.points.size(), 1u);
  EXPECT_FALSE(o.points[0].stable);
  EXPECT_FALSE(o.points[0].failed);
  EXPECT_GT(o.points[0].unstable_step, 500);
  EXPECT_NE(o.points[0].reason.find("quadrature lost"), std::string::npos);
}

}  // namespace
}  // namespace sphconv
