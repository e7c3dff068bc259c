// The time left of a sweep's progress line (lib/harness/sweep_progress.hpp) on a
// synthetic clock: points whose phases cost exactly b N + b0, s W + c S and
// a N + a0 seconds, run one after another (largest first) or two at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/harness/sweep_progress.hpp"

namespace sphconv {
namespace {

// The phases' true costs: setup 2e-5 s a particle + 0.01 s, the steps 1e-8 s
// a unit of pair work + 2e-3 s a step (the fixed cost that makes small points
// slow), the norms 5e-5 s a particle + 0.02 s.
struct Cost {
  double before(const PointWork& w) const { return 2e-5 * w.particles + 0.01; }
  double steps(const PointWork& w) const { return 1e-8 * w.pair_work + 2e-3 * w.steps; }
  double after(const PointWork& w) const { return 5e-5 * w.particles + 0.02; }
  double total(const PointWork& w) const { return before(w) + steps(w) + after(w); }
};

// A refinement path: h halves, N doubles, neighbours × 1.5, steps × 1.3;
// largest first, as run_sweep orders them.
std::vector<PointWork> path() {
  std::vector<PointWork> v;
  double n = 8000, nb = 160, steps = 450;
  for (int i = 0; i < 6; ++i, n /= 2, nb /= 1.5, steps /= 1.3) v.push_back({n, n * nb * steps, steps});
  return v;
}

struct Estimate {
  double now, estimate, truth;
  bool lower_bound;
};

// One job: every point in turn, ten step reports each, the estimate taken at
// each report and during the norms; truth is the time still to run.
std::vector<Estimate> run_one_job(const std::vector<PointWork>& work) {
  const Cost cost;
  double end = 0.0;
  for (const auto& w : work) end += cost.total(w);
  SweepProgress p(work, 1);
  std::vector<Estimate> out;
  auto record = [&](double now) {
    if (const auto left = p.time_left(now)) out.push_back({now, left->seconds, end - now, left->lower_bound});
  };
  double t = 0.0;
  for (std::size_t i = 0; i < work.size(); ++i) {
    p.start(i, t);
    t += cost.before(work[i]);
    for (int k = 1; k <= 10; ++k) {
      // The first report comes after the first of the point's steps.
      const double f = k == 1 ? 1.0 / work[i].steps : k / 10.0;
      const double at = t + f * cost.steps(work[i]);
      p.step(i, f, at);
      record(at);
    }
    t += cost.steps(work[i]);
    record(t + 0.5 * cost.after(work[i]));  // half way through the norms
    t += cost.after(work[i]);
    p.finish(i, t, true);
    record(t);
  }
  return out;
}

// Once two points' steps are timed the fits are those costs exactly, so the
// estimate is the time left to rounding; before, it is flagged as a lower
// bound and is one.  (The previous rule, elapsed × work left / work done by
// N × neighbours × steps alone, gives 0.69 of the time left half way through
// the first point here, 0.26 after the second, and under 0.5 s, shown as
// "~0 s", for the last 1.9 s of 12.1: the fixed cost of a step is most of
// the small points' time.)
TEST(SweepProgress, ExactOnceTwoPointsAreTimedALowerBoundBefore) {
  const auto est = run_one_job(path());
  ASSERT_GT(est.size(), 40u);
  int exact = 0;
  for (const auto& e : est) {
    if (e.lower_bound) {
      EXPECT_LE(e.estimate, e.truth * (1 + 1e-9)) << "at " << e.now;
      EXPECT_GT(e.estimate, 0.3 * e.truth) << "at " << e.now;  // a useful bound, not 0
    } else {
      EXPECT_NEAR(e.estimate, e.truth, 1e-6 * (1.0 + e.truth)) << "at " << e.now;
      ++exact;
    }
  }
  EXPECT_GT(exact, 30);
}

// The estimate never rises on a steady machine, and it is not 0 while a point
// still computes its error norms (the old line said "~0 s" then).
TEST(SweepProgress, NonIncreasingAndNotZeroDuringTheNorms) {
  const auto est = run_one_job(path());
  for (std::size_t k = 1; k < est.size(); ++k) {
    EXPECT_TRUE(std::isfinite(est[k].estimate));
    if (!est[k - 1].lower_bound && !est[k].lower_bound) {
      EXPECT_LE(est[k].estimate, est[k - 1].estimate + 1e-9) << k;
    }
  }
  // The last record before the sweep's end is half way through the last
  // point's norms: 0.5 × (5e-5 × 250 + 0.02) s are left.
  const auto& mid_norms = est[est.size() - 2];
  EXPECT_NEAR(mid_norms.estimate, 0.5 * (5e-5 * 250 + 0.02), 1e-9);
  EXPECT_DOUBLE_EQ(est.back().estimate, 0.0);
}

// Two jobs and two equal points left: the time is that of one of them, not
// half of it (the queue's work shared by the jobs would say half).
TEST(SweepProgress, TwoJobsTheLongestRunningPointSetsTheTime) {
  const std::vector<PointWork> work{{1000, 1e8, 100}, {1000, 1e8, 100}, {1000, 1e8, 100}};
  const Cost cost;
  SweepProgress p(work, 2);
  // Point 0 ran alone and finished; points 1 and 2 started together.
  double t = 0.0;
  p.start(0, t);
  p.step(0, 0.5, t + cost.before(work[0]) + 0.5 * cost.steps(work[0]));
  t += cost.total(work[0]);
  p.step(0, 1.0, t - cost.after(work[0]));
  p.finish(0, t, true);
  p.start(1, t), p.start(2, t);
  const double now = t + 0.5 * cost.before(work[1]);
  const auto left = p.time_left(now);
  ASSERT_TRUE(left);
  EXPECT_NEAR(left->seconds, cost.total(work[1]) - 0.5 * cost.before(work[1]), 1e-9);
  EXPECT_EQ(p.finished(), 1u);
}

// Points taken from their records are neither work nor rate: with every
// point skipped but one, nothing is estimated until that one has stepped.
TEST(SweepProgress, SkippedPointsAreNotWork) {
  SweepProgress p({{1000, 1e8, 100}, {1000, 1e8, 100}}, 1);
  p.skip(0);
  EXPECT_EQ(p.finished(), 1u);
  p.start(1, 0.0);
  EXPECT_FALSE(p.time_left(0.1));
  p.step(1, 0.01, 0.2);
  p.step(1, 0.5, 1.2);
  const auto left = p.time_left(1.2);
  ASSERT_TRUE(left);
  EXPECT_TRUE(left->lower_bound);                       // the norms are not timed yet
  EXPECT_NEAR(left->seconds, 1.0 / 0.49 * 0.5, 1e-9);   // its own rate: 0.49 of t_end in 1 s
}

}  // namespace
}  // namespace sphconv
