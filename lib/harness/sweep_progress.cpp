#include "lib/harness/sweep_progress.hpp"

#include <algorithm>
#include <utility>

#include "lib/harness/work_estimate.hpp"

namespace sphconv {

PointWork point_work(const Scene& scene) {
  const WorkEstimate w = estimate_work(scene);
  return {w.particles, w.pair_work, w.steps};
}

namespace {

// The least-squares t ≈ p x + q y over the samples, residuals relative to t,
// p, q ≥ 0: the full 2×2 solve if it is regular and non-negative, else the
// better of the two one-term fits; `determined` says whether the samples
// could tell the two terms apart (not so for one sample, or samples of one
// shape: then p alone).
struct Sample {
  double x, y, t;
};
struct Fit {
  double p = 0.0, q = 0.0;
  bool determined = false;
};
Fit fit_two(const std::vector<Sample>& v) {
  double xx = 0, xy = 0, yy = 0, xt = 0, yt = 0;
  for (const auto& s : v) {
    const double w = 1.0 / (s.t * s.t);
    xx += w * s.x * s.x, xy += w * s.x * s.y, yy += w * s.y * s.y, xt += w * s.x * s.t, yt += w * s.y * s.t;
  }
  const double det = xx * yy - xy * xy;
  if (det > 1e-9 * xx * yy) {
    const double p = (xt * yy - yt * xy) / det, q = (yt * xx - xt * xy) / det;
    if (p >= 0.0 && q >= 0.0) return {p, q, true};
  }
  const auto residual = [&](double p, double q) {
    double r = 0.0;
    for (const auto& s : v) r += (s.t - p * s.x - q * s.y) * (s.t - p * s.x - q * s.y) / (s.t * s.t);
    return r;
  };
  const double p = xx > 0.0 ? xt / xx : 0.0, q = yy > 0.0 ? yt / yy : 0.0;
  if (!(det > 1e-9 * xx * yy)) return {p, 0.0, false};
  return residual(p, 0.0) <= residual(0.0, q) ? Fit{p, 0.0, true} : Fit{0.0, q, true};
}

}  // namespace

SweepProgress::SweepProgress(std::vector<PointWork> work, int jobs) : state_(work.size()), jobs_(std::max(1, jobs)) {
  for (std::size_t i = 0; i < work.size(); ++i) state_[i].work = work[i];
}

void SweepProgress::skip(std::size_t i) {
  state_[i] = State{};
  state_[i].phase = Phase::done;
  state_[i].fraction = 1.0;
}

void SweepProgress::start(std::size_t i, double now) {
  auto& s = state_[i];
  s.phase = Phase::before;
  s.started = now;
}

void SweepProgress::step(std::size_t i, double fraction, double now) {
  auto& s = state_[i];
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (!s.stepped) s.stepped = true, s.first_step = now, s.first_fraction = fraction;
  s.phase = fraction >= 1.0 ? Phase::after : Phase::steps;
  s.fraction = fraction;
  s.last_step = now;
}

void SweepProgress::finish(std::size_t i, double now, bool completed) {
  auto& s = state_[i];
  s.phase = Phase::done;
  s.completed = completed && s.fraction >= 1.0;
  s.ended = now;
}

std::size_t SweepProgress::finished() const {
  return static_cast<std::size_t>(
      std::count_if(state_.begin(), state_.end(), [](const State& s) { return s.phase == Phase::done; }));
}

std::optional<TimeLeft> SweepProgress::time_left(double now) const {
  // The three phases' fits, from every point that has been through (part
  // of) them.
  std::vector<Sample> before, steps, after;
  std::size_t unfinished = 0;
  for (const auto& s : state_) {
    if (s.phase != Phase::done) ++unfinished;
    if (s.stepped) {
      // A rate over a few steps is noise: 10 % of t_end or 1 s at least.
      const double df = s.fraction - s.first_fraction, spent = s.last_step - s.first_step;
      const bool timed = df > 0.0 && spent > 0.0 && (df >= 0.1 || spent >= 1.0);
      if (timed) steps.push_back({df * s.work.pair_work, df * s.work.steps, spent});
      // The first report comes after the steps up to first_fraction: at the
      // point's own rate (known once timed), they are not part of the setup.
      const double setup = timed ? s.first_step - s.started - s.first_fraction * spent / df : 0.0;
      if (setup > 0.0) before.push_back({s.work.particles, 1.0, setup});
    }
    if (s.phase == Phase::done && s.completed && s.ended > s.last_step)
      after.push_back({s.work.particles, 1.0, s.ended - s.last_step});
  }
  if (unfinished == 0) return TimeLeft{};
  if (before.empty() || steps.empty()) return std::nullopt;
  const Fit fb = fit_two(before), fs = fit_two(steps), fa = after.empty() ? Fit{} : fit_two(after);
  const double b = fb.p, b0 = fb.q, r = fs.p, c = fs.q, a = fa.p, a0 = fa.q;
  // A lower bound: the norms not yet timed, or a phase's fixed cost not told
  // apart from its size term (the points run largest first, so the size term
  // alone is the largest point's rate, too fast for smaller points when the
  // phase carries a fixed cost).
  const bool lower = after.empty() || !fb.determined || !fs.determined || !fa.determined;
  double total = 0.0, longest = 0.0;
  for (const auto& s : state_) {
    const double n = s.work.particles, w = s.work.pair_work;
    const double t_before = b * n + b0, t_steps = r * w + c * s.work.steps, t_after = a * n + a0;
    double t = 0.0;
    switch (s.phase) {
      case Phase::queued: t = t_before + t_steps + t_after; break;
      case Phase::before: t = std::max(t_before - (now - s.started), 0.0) + t_steps + t_after; break;
      case Phase::steps: {
        // Its own rate once measured over 10 % of t_end or 1 s.
        const double df = s.fraction - s.first_fraction, spent = s.last_step - s.first_step;
        const double own = df > 0.0 && (df >= 0.1 || spent >= 1.0) ? spent / df : t_steps;  // seconds per t_end
        t = std::max(own * (1.0 - s.fraction) - (now - s.last_step), 0.0) + t_after;
        break;
      }
      case Phase::after: t = std::max(t_after - (now - s.last_step), 0.0); break;
      case Phase::done: continue;
    }
    total += t;
    if (s.phase != Phase::queued) longest = std::max(longest, t);
  }
  const double jobs = static_cast<double>(std::min<std::size_t>(static_cast<std::size_t>(jobs_), unfinished));
  return TimeLeft{std::max(total / jobs, longest), lower};
}

}  // namespace sphconv
