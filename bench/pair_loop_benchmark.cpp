// The pair loop of (35) under Google Benchmark: items/s = pair interactions/s.
#include <benchmark/benchmark.h>

#include <random>

#include "lib/flux_kernel.hpp"
#include "lib/pair_geometry.hpp"
#include "lib/particles.hpp"

namespace {

using namespace sphconv;

template <int dim>
void BM_PairLoop(benchmark::State& state) {
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  const double h = dim == 1 ? 1e-5 : dim == 2 ? 2.5e-3 : 2e-2, eps = 3.0 * h;
  auto p = make_lattice(box, h);
  const CellList<dim> cells(box, eps);
  p.permute(cells.cell_order(p.x));
  PairGeometry<dim> g;
  build_pair_geometry(cells, Kernel<dim>(KernelKind::wendland_c2, eps), p.x, g);
  PairTerms t;
  t.k = g.list.k;
  t.l = g.list.l;
  t.coef.resize(g.size());
  t.s.resize(g.size());
  for (std::size_t q = 0; q < g.size(); ++q) {
    t.coef[q] = 2.0 * g.abs_a[q];
    t.s[q] = Vec<dim>::Ones().dot(g.n[q]);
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

BENCHMARK(BM_PairLoop<1>)->DenseRange(0, 3);
BENCHMARK(BM_PairLoop<2>)->DenseRange(0, 3);
BENCHMARK(BM_PairLoop<3>)->DenseRange(0, 3);

}  // namespace

BENCHMARK_MAIN();
