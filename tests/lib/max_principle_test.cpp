// The discrete maximum principle (75 i) where the paper does not prove it.
//
// (57)/(64): ũ_k^{n+1} = v_k^{n+1} + τ^n (S_k − χ_k ∂*_ε F_k + N_k), with v the
// convex part (58), which (75 i) keeps in [min(u^n, b), max(u^n, b)] under
// the CFL bound (46).  The rest is zero to round-off only when F does not
// depend on x, a = 0, S = 0 and Σ_l w_l A_kl = 0 (regular lattices); on
// jittered and ring sets it is τ F·Σ_l w_l 2A_kl = O(τ h/ε²) by (12), plus
// the O(τ ε) remainders (62).  So two violations are measured here:
//
//   V_step = max_n max(0, max u^{n+1} − max(u^n, b), min(u^n, b) − min u^{n+1})
//            the excess of one step over the bounds of (75 i) for that step;
//   V_end  = max(0, max u − max(u⁰, b), min(u⁰, b) − min u) at t_end,
//            what summary.json and errors.csv report (max_principle_violation);
//
// each against q = τ_max h/ε², τ_max the largest step of the run that was not
// cut to land on t_end (with a fixed-coefficient flux all CFL steps are
// equal, τ_max = τ_min).  The data are a step u⁰ = 1 | −0.5 and b = 0.25, so
// that plateaus sit at both bounds (on a plateau the convex part is exact and
// the whole step is the O(τ h/ε²) term).  The measured table is printed and
// recorded (RecordProperty).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "lib/harness/run.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

constexpr double kHigh = 1.0, kLow = -0.5, kB = 0.25, kTEnd = 0.2;

struct Measured {
  double h = 0.0, eps = 0.0, cfl = 0.0;
  long steps = 0;
  double tau_max = 0.0;
  double v_step = 0.0, v_end = 0.0;
  long v_step_at = 0;      // the step that made V_step
  double tau_at_v_step = 0.0;  // and its τ
  double q() const { return tau_max * h / (eps * eps); }
};

template <int dim>
Measured measure(Solver<dim>& s) {
  Measured m;
  const double lo = s.data_lo(), hi = s.data_hi();
  while (s.time() < kTEnd) {
    const auto [a, b] = std::minmax_element(s.particles().u.begin(), s.particles().u.end());
    const double lo_n = std::min(*a, kB), hi_n = std::max(*b, kB);
    const auto r = s.step(kTEnd);
    if (!r.clipped) m.tau_max = std::max(m.tau_max, r.tau);
    const auto [c, d] = std::minmax_element(s.particles().u.begin(), s.particles().u.end());
    const double excess = std::max(*d - hi_n, lo_n - *c);
    if (excess > m.v_step) m.v_step = excess, m.v_step_at = s.steps(), m.tau_at_v_step = r.tau;
    m.v_end = std::max({0.0, *d - hi, lo - *c});
  }
  m.steps = s.steps();
  return m;
}

enum class Model { none, ghost, forces };

// One configuration outside the proof; make(cfl, h, ε) builds its solver.
struct Case {
  std::string name;
  std::function<Solver<2>(double, double, double)> make;
};

const FluxChoice kLinearGodunov{FluxKind::linear, 1.0, NumericalFluxKind::godunov};

Solver<2> build(SolverConfig<2> c, ParticleSet<2> p, Model m, std::shared_ptr<const Domain<2>> domain,
                double (*u0)(const Vec<2>&)) {
  for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = u0(p.x[k]);
  const Kernel<2> kernel(c.kernel, c.eps);
  const BoundaryData<2> b = [](const Vec<2>&, double) { return kB; };
  if (m == Model::forces) c.boundary = std::make_shared<BoundaryForces<2>>(domain, kernel, c.eps, b);  // κ' = ε
  if (m == Model::ghost) c.boundary = std::make_shared<GhostParticles<2>>(domain, kernel, b);
  return Solver<2>(c, std::move(p), make_flux_kernel(kLinearGodunov));
}

SolverConfig<2> config(double cfl, double eps, std::shared_ptr<const VectorField<2>> V) {
  SolverConfig<2> c;
  c.eps = eps;
  c.cfl = cfl;
  c.velocity = std::move(V);
  return c;
}

double step_in_x(const Vec<2>& x) { return x[0] < 0.5 ? kHigh : kLow; }
double step_across_disc(const Vec<2>& x) { return x[0] > 0.0 ? kHigh : kLow; }

// The unit square, periodic or walled, lattice or jittered (jitter 0.5).
Case box_case(std::string name, bool jittered, Model m, bool rotation) {
  return {name, [=](double cfl, double h, double eps) {
            PeriodicBox<2> box;
            box.periodic.fill(m == Model::none);
            std::shared_ptr<const VectorField<2>> V;
            if (rotation) V = std::make_shared<RotationField<2>>(1.0, Vec<2>(0.5, 0.5));
            else V = std::make_shared<ConstantField<2>>(Vec<2>(1.0, 0.5));
            auto c = config(cfl, eps, V);
            c.box = box;
            auto p = jittered ? make_jittered_lattice(box, h, 0.5, 3) : make_lattice(box, h);
            return build(c, std::move(p), m, std::make_shared<BoxDomain<2>>(box), step_in_x);
          }};
}

// Ring particles on the unit disc: Eulerian rotation F = ω(−y, x) u
// (space-dependent, tangent to the wall), or moving particles — rotation
// advection a = ω(−y, x) — carrying a constant-velocity flux F = (1, 0.5) u.
Case disc_case(std::string name, Model m, bool moving) {
  return {name, [=](double cfl, double h, double eps) {
            std::shared_ptr<const VectorField<2>> V;
            if (moving) V = std::make_shared<ConstantField<2>>(Vec<2>(1.0, 0.5));
            else V = std::make_shared<RotationField<2>>(1.0, Vec<2>::Zero());
            auto c = config(cfl, eps, V);
            c.box.lo = Vec<2>::Constant(-1.0);
            c.box.hi = Vec<2>::Constant(1.0);
            c.box.periodic.fill(false);
            if (moving) c.advection = std::make_shared<RotationField<2>>(1.0, Vec<2>::Zero());
            return build(c, make_rings<2>(Vec<2>::Zero(), 1.0, h), m,
                         std::make_shared<DiscDomain<2>>(Vec<2>::Zero(), 1.0), step_across_disc);
          }};
}

Measured run(const Case& c, double cfl, double h, double eps) {
  auto s = c.make(cfl, h, eps);
  Measured m = measure(s);
  m.h = h, m.eps = eps, m.cfl = cfl;
  std::printf("%-22s h %-7.4g eps %-7.4g cfl %-5.3g steps %4ld tau_max %.4e q %.4e | V_step %.4e (step %ld) "
              "V_step/q %.6g | V_end %.4e V_end/q %.4g\n",
              c.name.c_str(), h, eps, cfl, m.steps, m.tau_max, m.q(), m.v_step, m.v_step_at, m.v_step / m.q(),
              m.v_end, m.v_end / m.q());
  return m;
}

void record(const Case& c, const Measured& m) {
  char key[96], value[160];
  std::snprintf(key, sizeof key, "%s_h%.4g_cfl%.3g", c.name.c_str(), m.h, m.cfl);
  std::snprintf(value, sizeof value, "q=%.4e V_step=%.4e V_step/q=%.4g V_end=%.4e V_end/q=%.4g", m.q(), m.v_step,
                m.v_step / m.q(), m.v_end, m.v_end / m.q());
  ::testing::Test::RecordProperty(key, value);
}

TEST(MaxPrinciple, HoldsToRoundOffOnLatticesAlsoWithARotationFlux) {
  // The proven case (periodic lattice, constant F, a = 0, S = 0), and, outside
  // the hypotheses, the rotation flux F = ω(−(y − ½), x − ½) u on the walled
  // lattice with either model.  Measured V_step = 9e-16, V_end = 0: V is linear,
  // so V(x_kl) at the midpoint (29) is exact and the x-dependent part of
  // Σ_l w_l 2 V(x_kl)·A_kl is Σ_ij ∂_i V_j M_ij with M = Σ_l w_l (x_l − x_k) ⊗ A_kl
  // isotropic on a square lattice, i.e. (div V) m = 0.  Bound: 1e-13, a
  // round-off of O(1) terms summed over ~(ε/h)² neighbours and ~20 steps.
  const double h = 1.0 / 40, eps = 0.1;
  for (const auto& c : {box_case("periodic-lattice", false, Model::none, false),
                        box_case("box-lattice-rotation-ghost", false, Model::ghost, true),
                        box_case("box-lattice-rotation-forces", false, Model::forces, true)}) {
    const auto m = run(c, 1.0, h, eps);
    record(c, m);
    EXPECT_LE(m.v_step, 1e-13) << c.name;
    EXPECT_LE(m.v_end, 1e-13) << c.name;
  }
}

// The cases outside the proof, at their (h, ε) of the cfl path.
struct PathCase {
  Case c;
  double h, eps;
};

std::vector<PathCase> cases_outside_the_proof() {
  return {{box_case("jittered-periodic", true, Model::none, false), 1.0 / 40, 0.1},
          {box_case("jittered-box-rotation-ghost", true, Model::ghost, true), 1.0 / 40, 0.1},
          {box_case("jittered-box-rotation-forces", true, Model::forces, true), 1.0 / 40, 0.1},
          {disc_case("rings-rotation-ghost", Model::ghost, false), 0.05, 0.15},
          {disc_case("rings-rotation-forces", Model::forces, false), 0.05, 0.15},
          {disc_case("rings-moving-ghost", Model::ghost, true), 0.05, 0.15},
          {disc_case("rings-moving-forces", Model::forces, true), 0.05, 0.15}};
}

TEST(MaxPrinciple, OneStepExcessIsLinearInTauAndTheReportedViolationIsNot) {
  // At fixed h and ε, cfl = 1, 1/2, 1/4 (q = τ h/ε² halves each time):
  for (const auto& [c, h, eps] : cases_outside_the_proof()) {
    std::vector<Measured> ms;
    for (double cfl : {1.0, 0.5, 0.25}) ms.push_back(run(c, cfl, h, eps)), record(c, ms.back());
    for (const auto& m : ms) {
      // The bound is active: V_step is far above round-off (measured 9e-5 to 9e-2).
      EXPECT_GT(m.v_step, 1e-5) << c.name;
      // V_step is made in the first step, from the plateau: there the convex
      // part returns the plateau value exactly and ũ − u = τ × (a sum that
      // does not depend on τ), so V_step/τ^1 is the same number for every
      // cfl, up to the round-off of ũ − u: measured equal to 2e-12
      // relative (an O(τ²) part would show at ~1e-2).  Bound 1e-10 relative.  (With moving particles τ^n
      // varies by ~1e-7 from step to step, as V·n_kl turns with the set, so
      // V_step/q, q from τ_max, agrees to 1e-7 only.)
      EXPECT_EQ(m.v_step_at, 1) << c.name;
      const double slope = m.v_step / m.tau_at_v_step, slope0 = ms[0].v_step / ms[0].tau_at_v_step;
      EXPECT_NEAR(slope, slope0, 1e-10 * slope0) << c.name;
    }
    // V_end, the reported column, accumulates over the run: with 4× more
    // steps of a quarter the size it is the same to 1–3% (measured; the
    // per-step excesses add up to ~t_end × F·Σ w 2A, cf. (76)), so it is not
    // O(τ h/ε²) along this path.  Asserted: it falls by less than 10% while q
    // falls by 4.
    EXPECT_GT(ms[2].v_end, 0.9 * ms[0].v_end) << c.name;
    EXPECT_GT(ms[0].v_end, ms[0].v_step) << c.name;  // more than one step's worth
  }
}

TEST(MaxPrinciple, ViolationFallsAlongTheTheoryRegime) {
  // h → 0 with ε = ε0 (h/h0)^0.4 (h/ε² → 0) at cfl = 1/2: q falls by 1.5–1.9
  // per halving of h, and both violations fall faster (measured V_step/q:
  // jittered 5.4, 3.9, 2.5; rings-rotation-ghost 0.053, 0.0095, 0.0056;
  // rings-moving-forces 0.77, 0.28, 0.078; V_end falls by 2.6–10 per halving),
  // so V_step ≤ C q holds along the path with C the first point's ratio.
  const std::vector<std::pair<Case, std::vector<double>>> paths = {
      {box_case("jittered-periodic", true, Model::none, false), {1.0 / 20, 1.0 / 40, 1.0 / 80}},
      {disc_case("rings-rotation-ghost", Model::ghost, false), {0.1, 0.05, 0.025}},
      {disc_case("rings-moving-forces", Model::forces, true), {0.1, 0.05, 0.025}}};
  for (const auto& [c, hs] : paths) {
    std::vector<Measured> ms;
    for (double h : hs) {
      const double eps = (c.name == "jittered-periodic" ? 0.1 : 0.15) * std::pow(h / hs[1], 0.4);
      ms.push_back(run(c, 0.5, h, eps));
      record(c, ms.back());
    }
    for (std::size_t i = 1; i < ms.size(); ++i) {
      EXPECT_LT(ms[i].q(), ms[i - 1].q());
      EXPECT_LT(ms[i].v_step / ms[i].q(), ms[i - 1].v_step / ms[i - 1].q()) << c.name << " h " << ms[i].h;
      EXPECT_LT(ms[i].v_end, ms[i - 1].v_end) << c.name << " h " << ms[i].h;
    }
  }
}

TEST(MaxPrinciple, RunReportsTheStepExcessAndTheRunningViolation) {
  // What run_scene reports (summary.json, errors.csv): the per-step excess
  // max_principle_step_violation is linear in τ (made in the first step, on
  // the plateaus, as above), and max_principle_violation — the running
  // maximum over all steps against [min(u⁰, b), max(u⁰, b)] — is not.
  // Jittered periodic box of studies/max-principle-jittered-cfl.toml.
  const char* scene = R"(dimension = 2
t_end = 0.2
[domain]
shape = "box"
lo = [0.0, 0.0]
hi = [1.0, 1.0]
periodic = true
[model]
flux = "linear"
velocity = [1.0, 0.5]
[initial]
kind = "square"
high = 1.0
low = -0.5
start = 0.0
end = 0.5
[discretization]
h = 0.025
eps = 0.1
numerical_flux = "godunov"
particles = "jittered"
jitter = 0.5
seed = 3
)";
  std::vector<RunResult> r;
  for (const char* cfl : {"1.0", "0.5"})
    r.push_back(test_scenes::run_scene_text(scene, {std::string("discretization.cfl=") + cfl}, "<max-principle>"));
  std::printf("run: step violation %g / %g (tau %g / %g), running violation %g / %g\n", r[0].max_principle_step_violation,
              r[1].max_principle_step_violation, r[0].tau_max, r[1].tau_max, r[0].max_principle_violation,
              r[1].max_principle_violation);
  EXPECT_GT(r[1].max_principle_step_violation, 1e-3);
  // Linear in τ: to 1e-9 relative (the helper measure above agrees to 2e-12).
  EXPECT_NEAR(r[0].max_principle_step_violation / r[1].max_principle_step_violation, r[0].tau_max / r[1].tau_max,
              1e-9 * r[0].tau_max / r[1].tau_max);
  // Not linear in τ: halving τ changes the accumulated violation by under 3%.
  EXPECT_NEAR(r[1].max_principle_violation / r[0].max_principle_violation, 1.0, 0.03);
  EXPECT_GE(r[0].max_principle_violation, r[0].max_principle_step_violation);
}

}  // namespace
}  // namespace sphconv
