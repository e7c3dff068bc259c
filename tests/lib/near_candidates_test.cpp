// The candidate filter of the on-the-fly pairs (lib/method/near_candidates.hpp):
// both forms keep exactly the candidates with |d|² < r², in order, with d and
// |d|² bitwise as Vec arithmetic gives them (the pair list's), for runs of
// every length around the vector width, with and without a periodic shift.
#include "lib/method/near_candidates.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sphconv {
namespace {

template <int dim>
struct Pairs {
  std::vector<std::uint32_t> l;
  std::vector<Vec<dim>> d;
  std::vector<double> d2;
};

// The oracle: Vec arithmetic and a branch, as the pair list's search does.
template <int dim>
Pairs<dim> oracle(const std::vector<Vec<dim>>& x, const std::vector<std::uint32_t>& id, std::uint32_t e0,
                  std::uint32_t e1, const Vec<dim>& xk, const Vec<dim>* shift, double r2) {
  Pairs<dim> p;
  for (std::uint32_t e = e0; e < e1; ++e) {
    Vec<dim> d = x[e] - xk;
    if (shift) d = d + *shift;
    const double d2 = d.squaredNorm();
    if (d2 < r2) p.l.push_back(id[e]), p.d.push_back(d), p.d2.push_back(d2);
  }
  return p;
}

template <int dim>
struct Chunk {
  std::vector<std::uint32_t> l;
  std::array<std::vector<double>, dim> d;
  std::vector<double> d2;
  explicit Chunk(std::size_t n) : l(n, 0), d2(n, 0.0) {
    for (auto& a : d) a.assign(n, 0.0);
  }
  NearChunk<dim> view() {
    NearChunk<dim> c{l.data(), {}, d2.data()};
    for (int i = 0; i < dim; ++i) c.d[i] = d[i].data();
    return c;
  }
};

template <int dim>
void expect_same(const Pairs<dim>& want, Chunk<dim>& got, std::size_t m0, std::size_t m, const char* form) {
  ASSERT_EQ(m - m0, want.l.size()) << form;
  for (std::size_t j = 0; j < want.l.size(); ++j) {
    EXPECT_EQ(got.l[m0 + j], want.l[j]) << form << " pair " << j;
    for (int i = 0; i < dim; ++i) EXPECT_EQ(got.d[i][m0 + j], want.d[j][i]) << form << " pair " << j;  // bitwise
    EXPECT_EQ(got.d2[m0 + j], want.d2[j]) << form << " pair " << j;
  }
}

template <int dim>
void check_forms(bool shifted) {
  std::mt19937_64 rng(11 + dim);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double r = 0.5 + 0.15 * dim, r2 = r * r;  // about half the candidates near
  std::size_t kept = 0, offered = 0;
  for (std::uint32_t len = 0; len <= 41; ++len)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Vec<dim>> x(len + 3);
      std::vector<std::uint32_t> id(len + 3);
      for (std::size_t e = 0; e < x.size(); ++e) {
        for (int i = 0; i < dim; ++i) x[e][i] = 0.3 + 0.1 * trial + U(rng);
        id[e] = static_cast<std::uint32_t>(1000 + 7 * e + trial);
      }
      const Vec<dim> xk = x[0];
      Vec<dim> s = Vec<dim>::Zero();
      if (shifted) {  // the run is the periodic image's: its points one period away
        s[dim - 1] = U(rng) < 0.0 ? -2.0 : 2.0;
        for (std::size_t e = 1; e < x.size(); ++e) x[e] -= s;
        x[1] = xk - s;
      }
      // A candidate on the support's edge, to rounding (the strict test decides).
      x[2] = xk - s;
      x[2][0] += r;
      std::array<std::vector<double>, dim> coord;
      for (int i = 0; i < dim; ++i)
        for (const auto& p : x) coord[i].push_back(p[i]);
      CandidateRun<dim> run{{}, id.data(), xk, r2};
      for (int i = 0; i < dim; ++i) run.x[i] = coord[i].data();
      const std::uint32_t e0 = 1, e1 = 1 + len;
      const Pairs<dim> want = oracle<dim>(x, id, e0, e1, xk, shifted ? &s : nullptr, r2);
      kept += want.l.size(), offered += e1 - e0;
      const std::size_t m0 = 5;  // appended after pairs already in the chunk
      {
        Chunk<dim> chunk(m0 + len + 8);
        const std::size_t m = shifted ? near_candidates_scalar<dim, true>(run, s, e0, e1, chunk.view(), m0)
                                      : near_candidates_scalar<dim, false>(run, s, e0, e1, chunk.view(), m0);
        expect_same(want, chunk, m0, m, "scalar");
      }
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
      if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) {
        Chunk<dim> chunk(m0 + len + 8);
        std::size_t m = m0;
        for (std::uint32_t e = e0; e < e1; e += 8)
          m = shifted ? near_candidates_avx512<dim, true>(run, s, e, e1, chunk.view(), m)
                      : near_candidates_avx512<dim, false>(run, s, e, e1, chunk.view(), m);
        expect_same(want, chunk, m0, m, "avx512");
      }
#endif
    }
  // Both near and far candidates were offered.
  EXPECT_GT(kept, offered / 10);
  EXPECT_LT(kept, offered * 9 / 10);
}

TEST(NearCandidates, BothFormsKeepThePairListsPairs1D) { check_forms<1>(false), check_forms<1>(true); }
TEST(NearCandidates, BothFormsKeepThePairListsPairs2D) { check_forms<2>(false), check_forms<2>(true); }
TEST(NearCandidates, BothFormsKeepThePairListsPairs3D) { check_forms<3>(false), check_forms<3>(true); }

TEST(NearCandidates, TheAvx512FormIsTakenWhereTheCpuHasIt) {
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
  const bool cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  EXPECT_EQ(near_candidates_use_avx512(), cpu);
  near_candidates_scalar_only() = true;
  EXPECT_FALSE(near_candidates_use_avx512());
  near_candidates_scalar_only() = false;
  EXPECT_EQ(near_candidates_use_avx512(), cpu);
#else
  EXPECT_FALSE(near_candidates_use_avx512());
#endif
}

}  // namespace
}  // namespace sphconv
