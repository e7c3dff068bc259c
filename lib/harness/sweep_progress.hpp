// The time left of a sweep, for the progress line of `sphconv sweep` (shown
// on a terminal only; docs/cli.md, "The progress line").
//
// A point's run has three phases, each timed in this run and carried over to
// the other points by lib/harness/work_estimate.hpp's estimate of their size:
//   before  setting up the particles and the initial averages, up to the
//           first step:          t = b N + b0
//   steps   the steps, over the fraction t/t_end covered between a point's
//           first and last report:  t = s W + c S   (W = N × neighbours ×
//           steps, the pair work; S the steps; c is what a step costs
//           whatever its size: the threads' synchronisation, which on a
//           loaded machine makes a point of 250 particles as slow as one of
//           8000)
//   after   the error norms, from the last step to the end:  t = a N + a0
// Each pair of coefficients is the least-squares fit (relative residuals,
// both ≥ 0) over the points that have been through the phase; with one
// point, or points of one shape, the size term alone.  A queued point takes
// the sum of its three phases; a running one what is left of its phase (the
// fit less the time spent in it, at least 0; its steps at its own rate once
// measured over 10 % of t_end or 1 s) and the phases after it.  With
// J' = min(jobs, points not finished):
//   left = max( Σ time left / J',  the largest time left of a running point )
// the whole queue shared by the jobs, or the point that finishes last.
// Before the first two phases are measured there is no estimate.  The
// estimate is a lower bound (lower_bound) while no point has finished (the
// norms count 0) or a phase is timed on one point only (or on points of one
// shape): its size term alone, fitted on the largest point (points run
// largest first), is too fast for smaller points when the phase carries a
// fixed cost.  So it is "~" from the second finished point on.  Points taken from their records (skip) are neither work
// nor rate.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "lib/harness/scene.hpp"

namespace sphconv {

struct PointWork {
  double particles = 0.0;  // N: the before and after phases
  double pair_work = 0.0;  // N × neighbours × steps: the steps
  double steps = 0.0;      // t_end / τ
};

// A scene's work, from estimate_work.
PointWork point_work(const Scene& scene);

struct TimeLeft {
  double seconds = 0.0;
  bool lower_bound = false;  // the norms' rate is not measured yet
};

class SweepProgress {
 public:
  SweepProgress(std::vector<PointWork> work, int jobs);

  // The events of point i at time now (seconds on any one clock).
  void skip(std::size_t i);                               // a record reused: not run
  void start(std::size_t i, double now);                  // its run begins
  void step(std::size_t i, double fraction, double now);  // t/t_end reached after a step
  void finish(std::size_t i, double now, bool completed); // done (completed: it reached t_end)

  std::size_t points() const { return state_.size(); }
  std::size_t finished() const;
  // The fraction t/t_end point i last reported (0 before its first step).
  double fraction(std::size_t i) const { return state_[i].fraction; }
  // By the rule above; nullopt until the first two phases are measured.
  std::optional<TimeLeft> time_left(double now) const;

 private:
  enum class Phase { queued, before, steps, after, done };
  struct State {
    PointWork work;
    Phase phase = Phase::queued;
    bool stepped = false, completed = false;
    double started = 0.0, first_step = 0.0, last_step = 0.0, ended = 0.0;  // times
    double first_fraction = 0.0, fraction = 0.0;
  };
  std::vector<State> state_;
  int jobs_;
};

}  // namespace sphconv
