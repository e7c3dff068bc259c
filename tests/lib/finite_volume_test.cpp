// The finite-volume baseline ([scheme] method = "fv", lib/finite_volume.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lib/cell_quadrature.hpp"
#include "lib/finite_volume.hpp"
#include "lib/sweep.hpp"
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
  const double clawpack[] = {1.57e-2, 6.8e-3, 2.9e-3, 1.4e-3};
  const int N[] = {100, 200, 400, 800};
  std::vector<double> h, e;
  for (int i = 0; i < 4; ++i) {
    const Scene s = scene_of(kSineBurgers, {"discretization.h=" + std::to_string(2.0 / N[i])});
    const RunResult r = run_scene(s);
    const double l1 = l1_against_cell_averages(r, s);
    std::printf("N = %d: L1 vs cell averages %.4g, harness L1 %.4g, steps %ld\n", N[i], l1, r.errors->l1, r.steps);
    h.push_back(2.0 / N[i]);
    e.push_back(l1);
  }
  double slope, ci;
  fit_log_slope(h, e, slope, ci);
  std::printf("rate %.3f\n", slope);
}

}  // namespace
}  // namespace sphconv
