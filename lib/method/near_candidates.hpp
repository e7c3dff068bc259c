// The near candidates of one run: of the points e0 .. e1 of a cell (the
// coordinates x[i][e] in cell order, contiguous; the particle id[e]), those
// within the support of x_k, |d|² < r² with d = x_e − x_k (+ s, the periodic
// image's shift), appended to the chunk out in the order of e: their
// particle, d axis by axis and |d|².
//
// The search's hot loop: there are about three candidates per pair in a half
// stencil of cells as wide as the support, and which of them is near is
// random.  So neither form branches on it.  The scalar form writes every
// candidate and moves the count on by the comparison; the AVX-512 form takes
// eight candidates a time and keeps the near ones by compressing the
// vectors.  Both compute d and |d|² by the same IEEE operations as
// Vec::squaredNorm (left to right, no FMA: -ffp-contract=off on this layer),
// so the pairs and their geometry are bitwise those of the pair list
// (tests/lib/pair_storage_test.cpp, tests/lib/near_candidates_test.cpp).
// (Written here by hand: no library at hand filters a cell list this way.)
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "lib/method/vector.hpp"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define SPHCONV_NEAR_CANDIDATES_AVX512 1
#endif

namespace sphconv {

template <int dim>
struct NearChunk {
  std::uint32_t* __restrict l;
  std::array<double*, dim> d;
  double* __restrict d2;
};

template <int dim>
struct CandidateRun {
  std::array<const double*, dim> x;  // coordinates in cell order
  const std::uint32_t* id;           // the particle at each position
  Vec<dim> xk;
  double r2;
};

// Appends the near ones of e0 .. e1 at out[m ..]; returns the new count.
// out must have room for e1 − e0 more.
template <int dim, bool shifted>
[[gnu::always_inline]] inline std::size_t near_candidates_scalar(const CandidateRun<dim>& in, const Vec<dim>& s,
                                                                 std::uint32_t e0, std::uint32_t e1,
                                                                 const NearChunk<dim>& out, std::size_t m) {
  for (std::uint32_t e = e0; e < e1; ++e) {
    double d[dim];
    for (int i = 0; i < dim; ++i) {
      d[i] = in.x[i][e] - in.xk[i];
      if constexpr (shifted) d[i] += s[i];  // (x_l − x_k) + s, as the pair list rounds it
    }
    double d2 = d[0] * d[0];
    for (int i = 1; i < dim; ++i) d2 += d[i] * d[i];
    out.l[m] = in.id[e];
    for (int i = 0; i < dim; ++i) out.d[i][m] = d[i];
    out.d2[m] = d2;
    m += d2 < in.r2 ? 1 : 0;
  }
  return m;
}

#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
// Eight candidates e .. e + 7 (those below e1); writes eight entries at
// out[m ..] (so out needs room for eight), of which the returned count's
// increase are the near ones.
template <int dim, bool shifted>
__attribute__((target("avx512f,avx512vl"))) inline std::size_t near_candidates_avx512(
    const CandidateRun<dim>& in, const Vec<dim>& s, std::uint32_t e, std::uint32_t e1, const NearChunk<dim>& out,
    std::size_t m) {
  const unsigned left = e1 - e;
  const __mmask8 live = left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
  __m512d d[dim];
  for (int i = 0; i < dim; ++i) {
    d[i] = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, in.x[i] + e), _mm512_set1_pd(in.xk[i]));
    if constexpr (shifted) d[i] = _mm512_add_pd(d[i], _mm512_set1_pd(s[i]));
  }
  __m512d d2 = _mm512_mul_pd(d[0], d[0]);
  for (int i = 1; i < dim; ++i) d2 = _mm512_add_pd(d2, _mm512_mul_pd(d[i], d[i]));
  const __mmask8 near = _mm512_mask_cmp_pd_mask(live, d2, _mm512_set1_pd(in.r2), _CMP_LT_OQ);
  const __m256i ids = _mm256_maskz_loadu_epi32(live, in.id + e);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.l + m), _mm256_maskz_compress_epi32(near, ids));
  for (int i = 0; i < dim; ++i) _mm512_storeu_pd(out.d[i] + m, _mm512_maskz_compress_pd(near, d[i]));
  _mm512_storeu_pd(out.d2 + m, _mm512_maskz_compress_pd(near, d2));
  return m + static_cast<std::size_t>(__builtin_popcount(near));
}

#endif

// Set, the pair loops take the scalar form even where the CPU has AVX-512
// (the tests run both forms on one machine).
inline std::atomic<bool>& near_candidates_scalar_only() {
  static std::atomic<bool> set{false};
  return set;
}

// Whether the pair loops take the AVX-512 form: the CPU runs it (asked once)
// and the scalar form is not asked for.
inline bool near_candidates_use_avx512() {
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
  static const bool cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return cpu && !near_candidates_scalar_only().load(std::memory_order_relaxed);
#else
  return false;
#endif
}

}  // namespace sphconv
