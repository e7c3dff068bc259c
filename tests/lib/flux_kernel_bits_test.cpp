// The pair loops of lib/method/flux_kernel.cpp run in a vector copy chosen
// at load time (AVX2 or AVX-512 where the CPU has them, lib/method/
// isa_clones.hpp), compiled with -fno-trapping-math and -ffp-contract=off.
// They must give the bits of the plain scalar loop: the same IEEE
// operations in the same order.  Here that loop is written out in this test
// (compiled without those flags, for the x86-64 baseline) and compared
// bitwise with the library's stored-pair and lattice loops, for each
// numerical flux on Burgers and on the cubic flux (random states of both
// signs: every branch of the E-fluxes).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/lattice_stencil.hpp"
#include "lib/method/numerical_flux.hpp"
#include "lib/method/scalar_flux.hpp"
#include "lib/method/thread_count.hpp"

namespace sphconv {
namespace {

struct State {
  std::vector<double> w, u, rate, c_max;
};

State random_state(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.5, 1.5), W(0.5, 2.0), C(0.0, 0.1);
  State st;
  for (std::size_t i = 0; i < n; ++i) {
    st.w.push_back(W(rng) * 1e-4);
    st.u.push_back(U(rng));
    st.rate.push_back(0.0);
    st.c_max.push_back(C(rng));
  }
  return st;
}

// Rows of equal k (each row's l distinct), lengths 1 to 150 (so that rows span
// several chunks of the loop), random coefficients and directions.
PairTerms random_terms(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint32_t> L(0, static_cast<std::uint32_t>(n - 1));
  std::uniform_int_distribution<int> len(1, 150);
  std::uniform_real_distribution<double> coef(0.0, 50.0), s(-1.5, 1.5);
  PairTerms t;
  for (std::uint32_t k = 0; k < n; k += 3) {
    std::vector<std::uint32_t> ls;
    const int m = len(rng);
    while (static_cast<int>(ls.size()) < m) {
      const std::uint32_t l = L(rng);
      if (l != k && std::find(ls.begin(), ls.end(), l) == ls.end()) ls.push_back(l);
    }
    for (std::uint32_t l : ls) {
      t.k.push_back(k);
      t.l.push_back(l);
      t.coef.push_back(coef(rng));
      t.s.push_back(s(rng));
    }
  }
  return t;
}

// The stored loop as a plain scalar loop: per row, k's sums from zero and
// its C from c_max[k], each pair's flow w_k w_l coef g scattered in order.
template <class G>
void scalar_stored(const G& g, const PairTerms& t, State& st) {
  std::size_t p = 0;
  while (p < t.size()) {
    const std::uint32_t k = t.k[p];
    double sum = 0.0, c = st.c_max[k];
    for (; p < t.size() && t.k[p] == k; ++p) {
      const std::uint32_t l = t.l[p];
      const PairFlux f = pair_flux(g, t.s[p], st.u[k], st.u[l]);
      const double flow = st.w[k] * st.w[l] * t.coef[p] * f.g;
      sum += flow;
      st.rate[l] -= flow;
      c = std::max(c, f.c_kl);
      st.c_max[l] = std::max(st.c_max[l], f.c_lk);
    }
    st.rate[k] += sum;
    st.c_max[k] = c;
  }
}

// The lattice's gather as a plain scalar loop over for_each_stencil_run,
// from zero sums; returns max(0, gamma[k] c_max[k]) as the solver's serial
// loop took it.
template <class G>
double scalar_lattice(const G& g, const LatticeStencil& st, const std::vector<double>& gamma, State& s) {
  const long m = st.n.back();
  const long rows = static_cast<long>(st.sites()) / m;
  std::fill(s.rate.begin(), s.rate.end(), 0.0);
  std::fill(s.c_max.begin(), s.c_max.end(), 0.0);
  for (long row = 0; row < rows; ++row) {
    const std::size_t base = static_cast<std::size_t>(row * m);
    for_each_stencil_run(st, row, [&](std::size_t p, long j0, long j1, long shift) {
      for (long j = j0; j < j1; ++j) {
        const std::size_t k = base + static_cast<std::size_t>(j), l = static_cast<std::size_t>(shift + j);
        const PairFlux f = pair_flux(g, st.s[p], s.u[k], s.u[l]);
        s.rate[k] += s.w[k] * s.w[l] * st.coef[p] * f.g;
        s.c_max[k] = std::max(s.c_max[k], f.c_kl);
      }
    });
  }
  double bound = 0.0;
  for (std::size_t k = 0; k < gamma.size(); ++k) bound = std::max(bound, gamma[k] * s.c_max[k]);
  return bound;
}

std::size_t differing(const State& a, const State& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rate.size(); ++i) n += (a.rate[i] != b.rate[i]) + (a.c_max[i] != b.c_max[i]);
  return n;
}

template <class G>
void expect_same_bits(const G& g, FluxKind flux, NumericalFluxKind nf, const char* name) {
  const std::size_t n = 3000;
  const PairTerms t = random_terms(n, 7);
  State lib = random_state(n, 8), ref = lib;
  make_flux_kernel({flux, 1.0, nf})->pairs(t, lib.w.data(), lib.u.data(), lib.rate.data(), lib.c_max.data());
  scalar_stored(g, t, ref);
  EXPECT_EQ(differing(lib, ref), 0u) << name << ", stored pairs";

  PeriodicBox<2> box;
  box.periodic.fill(true);
  const std::vector<long> sites{40, 37};  // an odd last axis: runs of every length
  const LatticeStencil st =
      build_lattice_stencil<2>(box, sites, Kernel<2>(KernelKind::wendland_c2, 0.1), Vec<2>(0.8, -0.6));
  State ref2 = random_state(40 * 37, 9);
  std::vector<double> gamma(ref2.u.size());
  std::mt19937_64 rng(10);
  for (double& x : gamma) x = std::uniform_real_distribution<double>(1.0, 3.0)(rng);
  const double ref_bound = scalar_lattice(g, st, gamma, ref2);
  EXPECT_GT(ref_bound, 0.0) << name;
  for (int threads : {1, 2}) {
    const ScopedThreadCount thread_count(threads);  // 2: the rows and the bound's parts on two threads
    // The lattice's loop writes its sums (NaN given must not survive) and
    // returns the bound.
    State lib2 = random_state(40 * 37, 9);
    std::fill(lib2.rate.begin(), lib2.rate.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(lib2.c_max.begin(), lib2.c_max.end(), std::numeric_limits<double>::quiet_NaN());
    const double bound = make_flux_kernel({flux, 1.0, nf})
                             ->pairs(st, lib2.w.data(), lib2.u.data(), gamma.data(), lib2.rate.data(),
                                     lib2.c_max.data());
    EXPECT_EQ(differing(lib2, ref2), 0u) << name << ", lattice, " << threads << " threads";
    EXPECT_EQ(bound, ref_bound) << name << ", the lattice's bound, " << threads << " threads";
    // Every site counts: a row's first and last sites, the last row's, one
    // inside, each made the maximum by a large Γ.
    for (std::size_t k : {std::size_t{0}, std::size_t{36}, std::size_t{37}, std::size_t{20 * 37 + 11},
                          std::size_t{40 * 37 - 1}}) {
      std::vector<double> spike(gamma.size(), 1.0);
      spike[k] = 1e6;
      State again = random_state(40 * 37, 9);
      const double b = make_flux_kernel({flux, 1.0, nf})
                           ->pairs(st, again.w.data(), again.u.data(), spike.data(), again.rate.data(),
                                   again.c_max.data());
      ASSERT_GT(ref2.c_max[k], 0.0) << name << ", site " << k;
      EXPECT_EQ(b, 1e6 * ref2.c_max[k]) << name << ", the bound with site " << k << "'s Γ large, " << threads
                                        << " threads";
    }
  }
}

TEST(FluxKernelBits, TheVectorCopiesGiveTheScalarLoopsBits) {
  expect_same_bits(Godunov<BurgersFlux>{}, FluxKind::burgers, NumericalFluxKind::godunov, "godunov, burgers");
  expect_same_bits(Rusanov<BurgersFlux>{}, FluxKind::burgers, NumericalFluxKind::rusanov, "rusanov, burgers");
  expect_same_bits(EngquistOsher<BurgersFlux>{}, FluxKind::burgers, NumericalFluxKind::engquist_osher,
                   "engquist-osher, burgers");
  expect_same_bits(Godunov<CubicFlux>{}, FluxKind::cubic, NumericalFluxKind::godunov, "godunov, cubic");
  expect_same_bits(Rusanov<CubicFlux>{}, FluxKind::cubic, NumericalFluxKind::rusanov, "rusanov, cubic");
}

}  // namespace
}  // namespace sphconv
