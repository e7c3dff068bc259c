// Where the pair loop gets its pairs (lib/method/flux_kernel.hpp): stored once per
// geometry (fast when the particles stay put, ~24 bytes a pair kept and
// 48 + 24 d while building), or found and measured on the fly every step
// (nothing per pair in memory: per-particle memory independent of the
// neighbour count).  Both give the same bits (tests/lib/pair_storage_test.cpp).
// On a lattice of a periodic box there is a third way: no pairs at all, one
// stencil of offsets (lib/method/lattice_stencil.hpp; equal to the others to
// round-off, not bitwise).
#pragma once

#include <string>

namespace sphconv {

enum class PairStorage { stored, on_the_fly, lattice };

// Peak bytes per stored pair while the terms are built: the pair list
// (k, l, d, r), |A|, n, x_kl and the terms (k, l, coef, s).
inline double stored_pair_bytes(int dim) { return 48.0 + 24.0 * dim; }

// [discretization] pairs: "stored", "on-the-fly", or "auto": stored unless
// the particles move (their pairs change every step: nothing gained by
// storing them) or the stored pairs would take more than budget bytes; a
// boundary model needs stored pairs.
inline PairStorage choose_pair_storage(const std::string& requested, double pairs, int dim, bool boundary,
                                       bool moving, double budget) {
  if (requested == "stored") return PairStorage::stored;
  if (requested == "on-the-fly") return PairStorage::on_the_fly;
  if (requested == "lattice") return PairStorage::lattice;
  if (boundary) return PairStorage::stored;
  if (moving || !(pairs * stored_pair_bytes(dim) <= budget)) return PairStorage::on_the_fly;
  return PairStorage::stored;
}

inline std::string pair_storage_name(PairStorage s) {
  return s == PairStorage::stored ? "stored" : s == PairStorage::lattice ? "lattice" : "on-the-fly";
}

}  // namespace sphconv
