// `sphconv bench` (lib/harness/bench.hpp): what it reports besides times —
// the checksums that show a faster path computes the same thing, and the
// one-thread comparison of --compare-threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>

#include "lib/harness/bench.hpp"
#include "lib/harness/json.hpp"

namespace sphconv {
namespace {

BenchConfig small(int dim, const std::string& pairs, bool moving) {
  BenchConfig c;
  c.dimension = dim;
  c.particles = dim == 3 ? 4096 : 6400;
  c.eps_over_h = dim == 3 ? 2.2 : 3.5;
  c.pairs = pairs;
  c.moving = moving;
  c.repeats = 3;
  c.plain = false;
  return c;
}

Json bench(const BenchConfig& c) { return Json::parse(run_pair_loop_benchmark(c)); }

// The one-thread solver of --compare-threads steps the same particles as the
// two-thread one: the bits must agree (the loops' sums are taken in one
// order whatever the threads), and the checksum is that of a one-thread run.
TEST(Bench, CompareThreadsReportsTheSameBitsAsOneThread) {
  for (const auto& [dim, pairs, moving] : {std::tuple{2, "stored", false}, std::tuple{2, "lattice", false},
                                           std::tuple{2, "on-the-fly", true}, std::tuple{3, "on-the-fly", true},
                                           std::tuple{1, "stored", true}}) {
    SCOPED_TRACE(std::to_string(dim) + "D " + pairs + (moving ? " moving" : " static"));
    BenchConfig c = small(dim, pairs, moving);
    const Json single = bench(c);
    c.threads = 2;
    c.compare_threads = true;
    const int before = omp_get_max_threads();
    const Json both = bench(c);
    EXPECT_EQ(omp_get_max_threads(), before);  // the caller's thread count restored
    EXPECT_TRUE(both.at("threads_bitwise_equal").get<bool>());
    EXPECT_EQ(both.at("checksum").get<double>(), single.at("checksum").get<double>());
    EXPECT_GT(both.at("one_thread_seconds_per_step").get<double>(), 0.0);
    EXPECT_GT(both.at("thread_speedup").get<double>(), 0.0);
    EXPECT_FALSE(single.contains("thread_speedup"));
  }
}

TEST(Bench, CompareThreadsNeedsMoreThanOneThread) {
  BenchConfig c = small(2, "stored", false);
  c.compare_threads = true;
  EXPECT_THROW(run_pair_loop_benchmark(c), std::invalid_argument);
}

}  // namespace
}  // namespace sphconv
