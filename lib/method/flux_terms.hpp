// The dimension-free work arrays of one step: every interaction the scheme
// evaluates, reduced to (which particles, a coefficient, s = F·n / f).
#pragma once

#include <cstdint>
#include <vector>

#include "lib/method/slab_schedule.hpp"

namespace sphconv {

// Pair terms of (35), each unordered pair once: each contributes
//   w_k w_l coef g(s, u_k, u_l)  to the mass rate of k and the opposite to l,
// with coef = 2 χ^κ_kl |A_kl| and s = V(x_kl, t)·n_kl (29), so that
// conservation (27) holds by construction.
// The terms come in rows of equal k and in slabs (lib/method/neighbours.hpp): terms
// slab_start[j] .. slab_start[j + 1] belong to slab j, and passes says which
// slabs may run at once (lib/method/slab_schedule.hpp).  Empty slab_start: one slab.
struct PairTerms {
  std::vector<std::uint32_t> k, l;
  std::vector<double> coef, s;
  std::vector<std::size_t> slab_start;
  SlabPasses passes;
  std::size_t size() const { return k.size(); }
};

// One-sided terms against a boundary state b: each contributes
//   w_k coef g(s, u_k, b)  to the mass rate of k,
// with coef = θ_k, s = V(x_k)·ñ_k for boundary forces (31), and
// coef = 2 w̃_l |A_kl|, s = V(M^-1(x_l))·n_kl for a ghost l (39)/(45).
struct OneSidedTerms {
  std::vector<std::uint32_t> k;
  std::vector<double> coef, s, b;
  std::size_t size() const { return k.size(); }
};

}  // namespace sphconv
