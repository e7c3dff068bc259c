// The pairs of a lattice on a periodic box as one stencil ([discretization]
// pairs = "lattice").
//
// On the lattice x = x_0 + i Δ (i ∈ Z^d mod n) of a box periodic on every
// axis, with one ε and a flux velocity V that does not depend on x, the
// geometry of a pair depends on its offset o = i_l − i_k only: |A_kl| =
// |∇ζ(oΔ)| and s_kl = V·oΔ/|oΔ|.  So nothing per pair is stored or
// recomputed: the offsets with 0 < |oΔ| < ε (both o and −o), their coef =
// 2|∇ζ| and s, and the sites in row-major order (the last axis fastest).
// The pair loop (flux_kernel.cpp) is then a gather over the offsets, each a
// contiguous run of l along the last axis: k's rate, Σ_l w_k w_l coef g(s,
// u_k, u_l), and C_k of (30) are summed in the offsets' order, so the result
// does not depend on the number of threads, and g(−s, v, u) = −g(s, u, v)
// holds exactly for the E-fluxes (numerical_flux.hpp), so each pair's two
// contributions cancel as in (27).  Each g is evaluated twice (once from
// each side), against once in the stored loop: the loop is a stream over
// contiguous memory and vectorises, which the stored loop's gathers and
// scatters do not.
//
// Against stored pairs the geometry differs by round-off (oΔ here, x_l − x_k
// there) and so do the sums' orders: equal to ~1e-15, not bitwise
// (tests/lib/lattice_stencil_test.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "lib/method/box.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/vector.hpp"

namespace sphconv {

// Not templated on the dimension (the pair loop is then instantiated once
// per flux, not once per flux and dimension).
struct LatticeStencil {
  int dim = 0;
  std::vector<long> n;                 // sites per axis
  std::vector<double> spacing;         // Δ_i = L_i / n_i
  std::vector<long> offset;            // o of offset p: offset[p·dim .. p·dim + dim − 1], in a fixed order
  std::vector<double> coef;            // 2 |∇ζ(oΔ)|
  std::vector<double> s;               // V·oΔ/|oΔ| (29)
  std::size_t size() const { return coef.size(); }
  std::size_t sites() const {
    std::size_t total = 1;
    for (long m : n) total *= static_cast<std::size_t>(m);
    return total;
  }
};

// The permutation (order[new] = old) that puts x into the row-major order of
// a lattice of box (every axis periodic), with the sites per axis in n; empty
// if x is not such a lattice: every site exactly once, each coordinate within
// 1e-9 Δ of x_0 + i Δ.  O(N log N).
template <int dim>
std::vector<std::uint32_t> lattice_order(const PeriodicBox<dim>& box, const std::vector<Vec<dim>>& x,
                                         std::vector<long>& n);

// The offsets of the support of ζ on the lattice (n, box) and their
// coefficients; V is read once (its value where it does not depend on x, at
// time t).  Throws std::invalid_argument if ε ≥ L_i/2 on an axis (a pair
// would then meet more than one image of l).
template <int dim>
LatticeStencil build_lattice_stencil(const PeriodicBox<dim>& box, const std::vector<long>& n,
                                     const Kernel<dim>& kernel, const Vec<dim>& velocity);

// The pairs of one row of sites (the sites row·m .. row·m + m − 1 along the
// last axis, m = n_{d−1}): for every offset p in the stencil's order, and
// for the up to three runs of j in [0, m) on which l = k + o is contiguous
// (the periodic wrap of the last axis), f(p, j0, j1, shift) with
// l = shift + j for j in [j0, j1).  The one definition of the lattice's
// pairs, for the flux loop and the CFL sums.  Always inlined: the flux
// loop's copies for AVX2 and AVX-512 (isa_clones.hpp) compile f for their
// vector units only where f is inlined into them.
template <class F>
[[gnu::always_inline]] inline void for_each_stencil_run(const LatticeStencil& st, long row, F&& f) {
  const int dim = st.dim;
  const long m = st.n[static_cast<std::size_t>(dim - 1)];
  std::array<long, 3> i{};
  for (long a = dim - 2, rest = row; a >= 0; --a) {
    const long na = st.n[static_cast<std::size_t>(a)];
    i[static_cast<std::size_t>(a)] = rest % na;
    rest /= na;
  }
  for (std::size_t p = 0; p < st.size(); ++p) {
    const long* o = st.offset.data() + p * static_cast<std::size_t>(dim);
    long lrow = 0;
    for (int a = 0; a + 1 < dim; ++a) {
      const auto A = static_cast<std::size_t>(a);
      long ia = i[A] + o[a];
      ia += ia < 0 ? st.n[A] : ia >= st.n[A] ? -st.n[A] : 0;  // |o_a| < n_a/2
      lrow = lrow * st.n[A] + ia;
    }
    const long base = lrow * m, d = o[dim - 1];
    const long lo = std::max(0L, -d), hi = std::min(m, m - d);
    if (lo > 0) f(p, 0L, lo, base + d + m);  // j + d < 0: the image one period up
    f(p, lo, hi, base + d);
    if (hi < m) f(p, hi, m, base + d - m);  // j + d ≥ m: one period down
  }
}

// s = V·oΔ/|oΔ| again, for a V that changes with t.
template <int dim>
void update_lattice_directions(LatticeStencil& stencil, const Vec<dim>& velocity);

}  // namespace sphconv
