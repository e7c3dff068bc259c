#include "lib/harness/bench.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

#include "lib/method/flux_kernel.hpp"
#include "lib/harness/json.hpp"
#include "lib/method/particles.hpp"
#include "lib/harness/run.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/thread_count.hpp"

namespace sphconv {

namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The plain loop: what one writes first — every particle in storage order,
// the 3^d cells around it, the minimum image by rounding, the kernel gradient,
// the E-flux and the textbook quotient (30) for C, gathered into k only
// (each pair computed from both sides).  One thread.
template <int dim, class G>
void plain_loop(const G& g, const PeriodicBox<dim>& box, const Kernel<dim>& kernel, const Vec<dim>& V,
                const std::vector<Vec<dim>>& x, const std::vector<double>& w, const std::vector<double>& u,
                std::vector<double>& rate, std::vector<double>& c_max, std::vector<double>& gamma) {
  const double eps = kernel.support_radius();
  std::array<long, dim> n{};
  long cells = 1;
  for (int i = 0; i < dim; ++i) cells *= (n[i] = static_cast<long>(std::floor(box.length()[i] / eps)));
  std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(cells));
  const auto coords = [&](const Vec<dim>& p) {
    std::array<long, dim> c{};
    for (int i = 0; i < dim; ++i)
      c[i] = std::clamp(static_cast<long>(std::floor((p[i] - box.lo[i]) / box.length()[i] * n[i])), 0L, n[i] - 1);
    return c;
  };
  const auto index = [&](std::array<long, dim> c) {
    long b = 0, stride = 1;
    for (int i = 0; i < dim; ++i) b += ((c[i] % n[i] + n[i]) % n[i]) * stride, stride *= n[i];
    return static_cast<std::size_t>(b);
  };
  for (std::uint32_t k = 0; k < x.size(); ++k) bins[index(coords(x[k]))].push_back(k);
  for (std::uint32_t k = 0; k < x.size(); ++k) {
    const auto c = coords(x[k]);
    double r_k = 0.0, c_k = 0.0, g_k = 0.0;
    std::array<long, dim> o{};
    o.fill(-1);
    while (true) {
      std::array<long, dim> b = c;
      for (int i = 0; i < dim; ++i) b[i] += o[i];
      for (std::uint32_t l : bins[index(b)]) {
        if (l == k) continue;
        const Vec<dim> d = box.displacement(x[k], x[l]);
        if (!(d.squaredNorm() < eps * eps)) continue;
        const double r = d.norm();
        const double coef = 2.0 * kernel.gradient_norm(r);
        const double s = V.dot(d / r);
        const double flux = g(s, u[k], u[l]);
        r_k += w[k] * w[l] * coef * flux;
        g_k += w[l] * coef;
        c_k = std::max(c_k, incremental_coefficient(g, s, u[k], u[l], flux));
      }
      int i = 0;
      while (i < dim && ++o[i] == 2) o[i++] = -1;
      if (i == dim) break;
    }
    rate[k] = r_k, c_max[k] = c_k, gamma[k] = g_k;
  }
}

// --flux polynomial times f(u) = u³ − 3u (a cubic with two critical points).
const std::vector<double> kBenchPolynomial = {0.0, -3.0, 0.0, 1.0};

template <class F>
void with_numerical_flux(const BenchConfig& c, F&& f) {
  const NumericalFluxKind kind = numerical_flux_from_name(c.numerical_flux);
  const auto go = [&](auto flux) {
    using Flux = decltype(flux);
    switch (kind) {
      case NumericalFluxKind::godunov: return f(Godunov<Flux>{flux});
      case NumericalFluxKind::rusanov: return f(Rusanov<Flux>{flux});
      case NumericalFluxKind::engquist_osher: return f(EngquistOsher<Flux>{flux});
      case NumericalFluxKind::lax_friedrichs: return f(LaxFriedrichs<Flux>{flux, 2.0});
    }
  };
  switch (flux_from_name(c.flux)) {
    case FluxKind::linear: return go(LinearFlux{});
    case FluxKind::burgers: return go(BurgersFlux{});
    case FluxKind::cubic: return go(CubicFlux{});
    case FluxKind::buckley_leverett: return go(BuckleyLeverettFlux{1.0});
    case FluxKind::polynomial: return go(PolynomialFlux{kBenchPolynomial});
    case FluxKind::sine: return go(SineFlux{});
    case FluxKind::cosine: return go(CosineFlux{});
  }
}

long resident_kib() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return r.ru_maxrss;
}

template <int dim>
std::string bench_in(const BenchConfig& c) {
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  const double h = std::pow(1.0 / static_cast<double>(c.particles), 1.0 / dim);
  auto p = make_lattice(box, h);
  const double eps = c.eps_over_h * h;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k)
    p.u[k] = c.data == "smooth" ? 0.5 + 0.5 * std::sin(2.0 * M_PI * p.x[k].sum()) : U(rng);
  if (c.data != "smooth" && c.data != "random") throw std::invalid_argument("bench: --data must be random or smooth");
  if (c.compare_threads && c.threads < 2) throw std::invalid_argument("bench: --compare-threads needs --threads 2 or more");
  if (c.shuffled) {
    std::vector<std::uint32_t> order(p.size());
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), rng);
    p.permute(order);
  }
  const auto input = p;  // the plain loop's particles, in the given order
  const ScopedThreadCount thread_count(c.threads);  // the caller's count back on every way out

  SolverConfig<dim> config;
  config.box = box;
  config.eps = eps;
  config.tau = 1e-7;  // fixed: every step the same work, the CFL bound computed anyway
  config.velocity = std::make_shared<ConstantField<dim>>(Vec<dim>::Ones());
  if (c.moving) config.advection = std::make_shared<ConstantField<dim>>(Vec<dim>::Constant(0.3));
  if (c.pairs == "on-the-fly") config.pair_storage = PairStorage::on_the_fly;
  else if (c.pairs == "lattice") config.pair_storage = PairStorage::lattice;
  else if (c.pairs != "stored") throw std::invalid_argument("bench: --pairs must be stored, on-the-fly or lattice");
  FluxChoice choice;
  choice.flux = flux_from_name(c.flux);
  choice.polynomial_coefficients = kBenchPolynomial;
  choice.numerical_flux = numerical_flux_from_name(c.numerical_flux);
  const long rss0 = resident_kib();
  Solver<dim> solver(config, std::move(p), make_flux_kernel(choice));
  const long rss1 = resident_kib();
  const double pairs = solver.neighbour_stats().mean * static_cast<double>(solver.particles().size()) / 2.0;

  // The first step's right-hand side, Σ_k |w_k (u_k⁰ − u_k¹)/τ| = Σ_k |mass
  // rate of k| (to the round-off of the difference), to compare with the
  // plain loop's.
  std::vector<double> u_before(solver.particles().u);
  std::vector<double> wall, cpu;
  const auto timed_step = [](Solver<dim>& s, int threads, std::vector<double>& wall_of, std::vector<double>& cpu_of) {
    omp_set_num_threads(threads);
    const double c0 = process_cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    s.step(std::numeric_limits<double>::infinity());
    wall_of.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    cpu_of.push_back(process_cpu_seconds() - c0);
  };
  // The one-thread solver of --compare-threads (built before any step, from the same particles).
  std::unique_ptr<Solver<dim>> one;
  if (c.compare_threads) one = std::make_unique<Solver<dim>>(config, input, make_flux_kernel(choice));
  std::vector<double> one_wall, one_cpu;
  double rate_checksum = 0.0;
  // Before a one-thread step, a pause: after a parallel region libgomp's
  // workers spin for some milliseconds (its default wait policy) before they
  // sleep, and a worker spinning beside the one-thread step is not what a
  // one-thread run has (it may share the physical core, and it counts in
  // the process's CPU time).  The two-thread step after it then pays for
  // waking them (tens of microseconds: the speed-up errs low), and a core of
  // a VM may run slow for a while after a pause (it errs high): see
  // docs/performance.md, "Threads".
  const auto one_thread_step = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    timed_step(*one, 1, one_wall, one_cpu);
  };
  for (int r = 0; r < c.repeats; ++r) {
    // One step of each in turn, the first of the pair alternating.
    if (one && r % 2 == 1) one_thread_step();
    timed_step(solver, c.threads, wall, cpu);
    if (one && r % 2 == 0) one_thread_step();
    if (r == 0 && !c.moving)
      for (std::size_t k = 0; k < u_before.size(); ++k)
        rate_checksum += std::abs(solver.particles().w[k] * (u_before[k] - solver.particles().u[k]) / config.tau);
  }
  omp_set_num_threads(c.threads);
  // u in creation order (ids), for the checksum and the bitwise comparisons.
  const auto by_id = [](const Solver<dim>& s) {
    std::vector<double> v(s.particles().size());
    for (std::size_t k = 0; k < v.size(); ++k) v[s.particles().id[k]] = s.particles().u[k];
    return v;
  };
  // Checksum: Σ_k |u_k| in creation order after the steps (the same for
  // stored, on the fly and any number of threads, to the last bit).
  const std::vector<double> u_by_id = by_id(solver);
  double checksum = 0.0;
  for (double v : u_by_id) checksum += std::abs(v - 0.5);

  Json o;
  const double step_wall = median(wall), step_cpu = median(cpu);
  o["benchmark"] = "step";
  o["dimension"] = dim;
  o["flux"] = c.flux;
  o["numerical_flux"] = c.numerical_flux;
  o["data"] = c.data;
  o["particles_move"] = c.moving ? "moving" : "static";
  o["order"] = c.shuffled ? "shuffled" : "lattice";
  o["pairs"] = c.pairs;
  o["threads"] = c.threads;
  o["N"] = solver.particles().size();
  o["eps_over_h"] = c.eps_over_h;
  o["mean_neighbours"] = solver.neighbour_stats().mean;
  // Was a second "pairs" (the count) in the same object, which a JSON reader
  // takes in place of the storage above.
  o["pair_count"] = pairs;
  o["repeats"] = c.repeats;
  o["seconds_per_step"] = step_wall;
  o["cpu_seconds_per_step"] = step_cpu;
  o["pairs_per_second"] = pairs / step_wall;
  o["pairs_per_cpu_second"] = pairs / step_cpu;
  o["bytes_per_particle"] =
      1024.0 * static_cast<double>(std::max(0L, rss1 - rss0)) / static_cast<double>(solver.particles().size());
  o["checksum"] = checksum;
  if (!c.moving) o["rate_checksum"] = rate_checksum;
  if (c.compare_rebuild) {
    if (c.moving) throw std::invalid_argument("bench: --compare-rebuild is for static particles (moving ones rebuild anyway)");
    // The same steps from the same state with everything rebuilt after each
    // one: the time the static path saves, measured in this run.
    SolverConfig<dim> forced = config;
    forced.rebuild_every_step = true;
    Solver<dim> rebuilt(forced, input, make_flux_kernel(choice));
    std::vector<double> forced_wall, forced_cpu;
    for (int r = 0; r < c.repeats; ++r) timed_step(rebuilt, c.threads, forced_wall, forced_cpu);
    const std::vector<double> forced_by_id = by_id(rebuilt);
    o["rebuild_every_step_cpu_seconds_per_step"] = median(forced_cpu);
    o["static_over_rebuild_time_per_step"] = step_cpu / median(forced_cpu);
    o["rebuild_every_step_bitwise_equal"] = forced_by_id == u_by_id;
  }
  if (one) {
    // Speed-up: the median of the step pairs' ratios (each pair run within
    // milliseconds of each other) and the ratio of the medians.
    std::vector<double> ratio(wall.size());
    for (std::size_t r = 0; r < wall.size(); ++r) ratio[r] = one_wall[r] / wall[r];
    o["one_thread_seconds_per_step"] = median(one_wall);
    o["one_thread_cpu_seconds_per_step"] = median(one_cpu);
    o["thread_speedup"] = median(ratio);
    o["thread_speedup_of_medians"] = median(one_wall) / step_wall;
    o["threads_bitwise_equal"] = by_id(*one) == u_by_id;
  }
  if (c.plain) {
    std::vector<double> rate(input.size()), cm(input.size()), gamma(input.size());
    const Kernel<dim> kernel(KernelKind::wendland_c2, eps);
    std::vector<double> plain_cpu;
    double plain_sum = 0.0;
    with_numerical_flux(c, [&](const auto& g) {
      for (int r = 0; r < std::max(3, c.repeats / 2); ++r) {
        const double c0 = thread_cpu_seconds();
        plain_loop<dim>(g, box, kernel, Vec<dim>::Ones(), input.x, input.w, input.u, rate, cm, gamma);
        plain_cpu.push_back(thread_cpu_seconds() - c0);
      }
    });
    for (double v : rate) plain_sum += std::abs(v);
    const double plain = median(plain_cpu);
    o["plain_loop_cpu_seconds"] = plain;
    o["plain_loop_pairs_per_cpu_second"] = pairs / plain;
    o["plain_loop_rate_checksum"] = plain_sum;
    o["ratio_to_plain_loop"] = plain / step_cpu;
  }
  return json_text(o, -1);  // one line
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
