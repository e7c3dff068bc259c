#include "lib/bench.hpp"

#include <chrono>
#include <random>

#include "lib/flux_kernel.hpp"
#include "lib/json.hpp"
#include "lib/pair_geometry.hpp"
#include "lib/particles.hpp"
#include "lib/run.hpp"

namespace sphconv {

namespace {

template <int dim>
std::string bench_in(const BenchConfig& c) {
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  auto p = make_lattice(box, c.h);
  const double eps = c.eps_over_h * c.h;
  const CellList<dim> cells(box, eps);
  p.permute(cells.cell_order(p.x));
  PairGeometry<dim> g;
  build_pair_geometry(cells, Kernel<dim>(KernelKind::wendland_c2, eps), p.x, g);
  PairTerms t;
  t.k = g.list.k;
  t.l = g.list.l;
  t.coef.resize(g.size());
  t.s.resize(g.size());
  Vec<dim> V = Vec<dim>::Ones();
  for (std::size_t q = 0; q < g.size(); ++q) {
    t.coef[q] = 2.0 * g.abs_a[q];
    t.s[q] = V.dot(g.n[q]);
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double& u : p.u) u = U(rng);
  FluxChoice choice;
  choice.flux = flux_from_name(c.flux);
  choice.numerical_flux = numerical_flux_from_name(c.numerical_flux);
  auto kernel = make_flux_kernel(choice);
  kernel->set_global_viscosity(2.0);
  std::vector<double> rate(p.size()), cmax(p.size());
  long reps = 0;
  const double cpu0 = thread_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  double cpu = 0.0, checksum = 0.0;
  do {
    std::fill(rate.begin(), rate.end(), 0.0);
    std::fill(cmax.begin(), cmax.end(), 0.0);
    kernel->pairs(t, p.w.data(), p.u.data(), rate.data(), cmax.data());
    checksum += rate[reps % rate.size()];
    ++reps;
    cpu = thread_cpu_seconds() - cpu0;
  } while (cpu < c.min_seconds);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double interactions = static_cast<double>(reps) * static_cast<double>(g.size());
  JsonObject o;
  o.str("benchmark", "pair-loop")
      .integer("dimension", dim)
      .str("flux", c.flux)
      .str("numerical_flux", c.numerical_flux)
      .num("h", c.h)
      .num("eps_over_h", c.eps_over_h)
      .integer("N", static_cast<long long>(p.size()))
      .integer("pairs", static_cast<long long>(g.size()))
      .num("mean_neighbours", 2.0 * static_cast<double>(g.size()) / static_cast<double>(p.size()))
      .integer("repetitions", reps)
      .num("cpu_seconds", cpu)
      .num("wall_seconds", wall)
      .num("pair_interactions_per_cpu_second", interactions / cpu)
      .num("ns_per_pair", 1e9 * cpu / interactions)
      .num("checksum", checksum);
  std::string line = o.dump();
  for (char& ch : line)
    if (ch == '\n') ch = ' ';
  return line;
}

}  // namespace

std::string run_pair_loop_benchmark(const BenchConfig& c) {
  switch (c.dimension) {
    case 1: return bench_in<1>(c);
    case 2: return bench_in<2>(c);
    default: return bench_in<3>(c);
  }
}

}  // namespace sphconv
