// Google Benchmark of the pieces of the pair loop of (35): the E-fluxes with
// both incremental coefficients of (30) on their own (pair_flux, items/s =
// pair evaluations/s), and the stored loop over a 2D periodic lattice
// (items/s = unordered pairs/s; `sphconv bench` times full steps).
#include <benchmark/benchmark.h>

#include <random>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/numerical_flux.hpp"
#include "lib/method/pair_geometry.hpp"
#include "lib/method/particles.hpp"

namespace {

using namespace sphconv;

template <class G>
void BM_PairFlux(benchmark::State& state, G g) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  constexpr std::size_t n = 4096;
  std::vector<double> s(n), u(n), v(n), out(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = U(rng), u[i] = U(rng), v[i] = U(rng);
  if constexpr (requires { g.global_viscosity; }) g.global_viscosity = 2.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const PairFlux f = pair_flux(g, s[i], u[i], v[i]);
      out[i] = f.g + f.c_kl + f.c_lk;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
}
BENCHMARK_CAPTURE(BM_PairFlux, godunov_burgers, Godunov<BurgersFlux>{});
BENCHMARK_CAPTURE(BM_PairFlux, rusanov_burgers, Rusanov<BurgersFlux>{});
BENCHMARK_CAPTURE(BM_PairFlux, engquist_osher_burgers, EngquistOsher<BurgersFlux>{});
BENCHMARK_CAPTURE(BM_PairFlux, lax_friedrichs_burgers, LaxFriedrichs<BurgersFlux>{});
BENCHMARK_CAPTURE(BM_PairFlux, godunov_cubic, Godunov<CubicFlux>{});
BENCHMARK_CAPTURE(BM_PairFlux, godunov_buckley_leverett, Godunov<BuckleyLeverettFlux>{BuckleyLeverettFlux{1.0}});

void BM_StoredPairLoop(benchmark::State& state) {
  PeriodicBox<2> box;
  box.periodic.fill(true);
  const double h = 2.5e-3, eps = 3.5 * h;
  auto p = make_lattice(box, h);
  const CellList<2> cells(box, eps);
  p.permute(cells.cell_order(p.x));
  PairGeometry<2> g;
  build_pair_geometry(cells, Kernel<2>(KernelKind::wendland_c2, eps), p.x, g);
  PairTerms t;
  t.k = g.list.k;
  t.l = g.list.l;
  t.coef.resize(g.size());
  t.s.resize(g.size());
  for (std::size_t q = 0; q < g.size(); ++q) {
    t.coef[q] = 2.0 * g.abs_a[q];
    t.s[q] = Vec<2>::Ones().dot(g.n[q]);
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double& u : p.u) u = U(rng);
  const auto kernel = make_flux_kernel({FluxKind::burgers, 1.0, static_cast<NumericalFluxKind>(state.range(0))});
  std::vector<double> rate(p.size()), cmax(p.size());
  for (auto _ : state) {
    std::fill(rate.begin(), rate.end(), 0.0);
    std::fill(cmax.begin(), cmax.end(), 0.0);
    kernel->pairs(t, p.w.data(), p.u.data(), rate.data(), cmax.data());
    benchmark::DoNotOptimize(rate.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(g.size()));
}
BENCHMARK(BM_StoredPairLoop)->DenseRange(0, 3);

}  // namespace

BENCHMARK_MAIN();
