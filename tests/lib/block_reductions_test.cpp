// The reductions the step takes in pieces (lib/method/max_product.hpp) and on
// the threads (parallel_blocks_reduce, lib/method/slab_schedule.hpp): each
// against the plain serial loop it replaces, on the values that decide it
// (NaN, −0, infinities, the limit at and above DBL_MAX), for every way of
// cutting the range and for 1 and 2 threads.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "lib/method/max_product.hpp"
#include "lib/method/slab_schedule.hpp"
#include "lib/method/thread_count.hpp"

namespace sphconv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the solver's CFL bound was before: m = max(m, a[k] b[k]) from +0.
double serial_max_product(const double* a, const double* b, std::size_t n) {
  double m = 0.0;
  for (std::size_t k = 0; k < n; ++k) m = std::max(m, a[k] * b[k]);
  return m;
}

bool same_bits(double x, double y) { return std::signbit(x) == std::signbit(y) && (x == y || (x != x && y != y)); }

// Products of every kind at every position of 0..40 elements (the eight
// lanes, the tail, one piece or several).
TEST(MaxProduct, IsTheSerialMaximumHoweverTheRangeIsCut) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(0.0, 3.0);
  const std::vector<double> odd = {kNaN, -0.0, 0.0, -1.0, kInf, 1e308, 5.0};
  for (std::size_t n = 0; n <= 40; ++n)
    for (std::size_t at = 0; at < std::max<std::size_t>(n, 1); ++at)
      for (double v : odd) {
        std::vector<double> a(n), b(n);
        for (std::size_t k = 0; k < n; ++k) a[k] = U(gen), b[k] = U(gen);
        if (n > 0) a[at] = v, b[at] = v == 1e308 ? 10.0 : 1.0;  // 1e308 · 10 overflows to +inf
        const double whole = serial_max_product(a.data(), b.data(), n);
        ASSERT_TRUE(same_bits(max_product(a.data(), b.data(), n), whole)) << "n " << n << " at " << at << " v " << v;
        ASSERT_FALSE(std::isnan(whole));
        ASSERT_FALSE(std::signbit(whole));
        // Cut in two anywhere, and the pieces' maxima combined.
        for (std::size_t cut = 0; cut <= n; ++cut) {
          const double parts = std::max(max_product(a.data(), b.data(), cut),
                                        max_product(a.data() + cut, b.data() + cut, n - cut));
          ASSERT_TRUE(same_bits(parts, whole)) << "n " << n << " cut " << cut << " v " << v;
        }
      }
}

TEST(MaxProduct, OnlyNaNAndNegativeProductsGivePositiveZero) {
  const std::vector<double> a = {kNaN, -0.0, -2.0, 0.0, kNaN, -0.0, -1.0, -3.0, kNaN};
  const std::vector<double> b(a.size(), 1.0);
  const double m = max_product(a.data(), b.data(), a.size());
  EXPECT_EQ(m, 0.0);
  EXPECT_FALSE(std::signbit(m));
}

// The data's range after a step: std::minmax_element's two values, to the
// sign of a zero extreme (the first least, the last greatest element), on
// arrays of zeros of both signs, ties and random values at every length of
// 1..40 (the eight lanes, the tail).
TEST(ValueRange, IsMinmaxElementToTheSignOfZero) {
  std::mt19937 gen(11);
  std::uniform_int_distribution<int> pick(0, 5);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  const auto draw = [&](int kind) {
    switch (kind) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return 1.0;
      case 3: return -1.0;
      default: return U(gen);
    }
  };
  int zero_extremes = 0;
  for (std::size_t n = 1; n <= 40; ++n)
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<double> u(n);
      const int mode = trial % 4;  // all zeros; zeros and ones (ties); signs mixed; random
      for (double& v : u)
        v = mode == 0 ? draw(pick(gen) % 2) : mode == 1 ? draw(pick(gen) % 3) : mode == 2 ? draw(pick(gen) % 4)
                                                                                               : draw(pick(gen));
      const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
      const auto [mn, mx] = value_range(u.data(), n);
      ASSERT_TRUE(same_bits(mn, *lo)) << "n " << n << " trial " << trial;
      ASSERT_TRUE(same_bits(mx, *hi)) << "n " << n << " trial " << trial;
      zero_extremes += (*lo == 0.0) + (*hi == 0.0);
    }
  EXPECT_GT(zero_extremes, 1000);  // the sign of zero was asked often
}

// The blow-up test's condition, stated directly: not finite, or |u| above
// the limit.
bool serial_beyond(const std::vector<double>& u, double limit) {
  for (double v : u)
    if (!std::isfinite(v) || std::abs(v) > limit) return true;
  return false;
}

TEST(AnyBeyond, IsTheExactConditionForEveryValueAndLimit) {
  const double big = std::numeric_limits<double>::max();
  const std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, big, -big, kInf, -kInf, kNaN, -kNaN};
  const std::vector<double> limits = {0.0, 1.0, 2.0, std::nextafter(2.0, 3.0), big, kInf};
  for (std::size_t n = 1; n <= 19; ++n)
    for (std::size_t at = 0; at < n; ++at)
      for (double v : values)
        for (double limit : limits) {
          std::vector<double> u(n, 0.0);  // never beyond a limit ≥ 0
          u[at] = v;
          ASSERT_EQ(any_beyond(u.data(), n, limit), serial_beyond(u, limit))
              << "n " << n << " at " << at << " v " << v << " limit " << limit;
        }
  EXPECT_FALSE(any_beyond(nullptr, 0, 1.0));
}

class ParallelBlocks : public ::testing::TestWithParam<int> {
 private:
  const ScopedThreadCount thread_count_{GetParam()};
};

TEST_P(ParallelBlocks, CallEveryIndexOnceAndCombineAsTheSerialLoop) {
  for (long n : {0L, 1L, 2L, 3L, 7L, 64L, 1001L}) {
    std::vector<int> calls(static_cast<std::size_t>(n), 0), team(static_cast<std::size_t>(n), 0);
    parallel_blocks(n, [&](long i) {
      ++calls[static_cast<std::size_t>(i)];
      team[static_cast<std::size_t>(i)] = omp_get_num_threads();
    });
    for (long i = 0; i < n; ++i) ASSERT_EQ(calls[static_cast<std::size_t>(i)], 1) << "n " << n << " i " << i;
    // The case of 2 threads ran on 2 (not on one thread because OpenMP gave
    // no more).
    if (n > 1) {
      for (long i = 0; i < n; ++i) ASSERT_EQ(team[static_cast<std::size_t>(i)], GetParam()) << "n " << n;
    }

    // The maximum of i-dependent values, the largest at each position in turn.
    for (long top = 0; top < std::min(n, 70L); ++top) {
      const auto value = [&](long i) { return i == top ? 1e9 : static_cast<double>((i * 37) % 101); };
      EXPECT_EQ(parallel_blocks_max(n, value), 1e9) << "n " << n << " top " << top;
      // `any` of one true index, every index still called.
      std::vector<int> seen(static_cast<std::size_t>(n), 0);
      EXPECT_TRUE(parallel_blocks_any(n, [&](long i) {
        ++seen[static_cast<std::size_t>(i)];
        return i == top;
      }));
      for (long i = 0; i < n; ++i) ASSERT_EQ(seen[static_cast<std::size_t>(i)], 1);
    }
    EXPECT_EQ(parallel_blocks_max(n, [](long) { return 0.0; }), 0.0);
    EXPECT_FALSE(parallel_blocks_any(n, [](long) { return false; }));
    // A general combination (the count of odd i: exact in any order).
    EXPECT_EQ(parallel_blocks_reduce(n, 0L, [](long i) { return i % 2; }, [](long a, long b) { return a + b; }),
              n / 2);
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, ParallelBlocks, ::testing::Values(1, 2));

}  // namespace
}  // namespace sphconv
