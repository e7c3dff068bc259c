#include "lib/harness/critical_cfl.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "lib/harness/run.hpp"
#include "lib/method/solver.hpp"
#include "lib/harness/sweep.hpp"

namespace sphconv {

namespace {

// The class of one run at CFL number c (stability_class of its outcome).
struct Classified {
  std::string klass;
  std::string reason;
};

class Classifier {
 public:
  Classifier(const Scene& scene, int threads) : scene_(scene), threads_(threads) {}
  const Classified& at(double cfl) {
    if (auto it = seen_.find(cfl); it != seen_.end()) return it->second;
    Scene s = scene_;
    s.discretization.cfl = cfl;
    s.discretization.tau = 0.0;
    PointOutcome o;
    RunOptions options;
    options.threads = threads_;
    try {
      o.result = run_scene(s, options);
    } catch (const BlowUp& e) {
      o.stable = false;
      o.unstable_step = e.step;
      o.reason = e.what();
    }
    ++runs_;
    Classified c{stability_class(o), o.stable ? "" : "step " + std::to_string(o.unstable_step)};
    if (c.klass == "violating") {
      std::ostringstream m;
      m << "excess " << o.result->max_principle_violation;
      c.reason = m.str();
    }
    return seen_.emplace(cfl, c).first->second;
  }
  int runs() const { return runs_; }

 private:
  const Scene& scene_;
  int threads_;
  int runs_ = 0;
  std::map<double, Classified> seen_;
};

CriticalCfl bisect(Classifier& classify, double lo, double hi, int digits, bool (*passes)(const std::string&)) {
  CriticalCfl r;
  const int before = classify.runs();
  const auto& at_lo = classify.at(lo);
  if (!passes(at_lo.klass)) {
    r.fail = lo, r.fail_reason = at_lo.klass + (at_lo.reason.empty() ? "" : ", " + at_lo.reason);
    r.runs = classify.runs() - before;
    return r;
  }
  r.pass = lo;
  const auto& at_hi = classify.at(hi);
  if (passes(at_hi.klass)) {
    r.pass = hi;
    r.runs = classify.runs() - before;
    return r;
  }
  r.fail = hi, r.fail_reason = at_hi.klass + (at_hi.reason.empty() ? "" : ", " + at_hi.reason);
  const double width = 1.0 + std::pow(10.0, -digits);
  while (*r.fail / *r.pass > width) {
    const double mid = std::sqrt(*r.pass * *r.fail);
    const auto& c = classify.at(mid);
    if (passes(c.klass)) r.pass = mid;
    else r.fail = mid, r.fail_reason = c.klass + (c.reason.empty() ? "" : ", " + c.reason);
  }
  r.runs = classify.runs() - before;
  return r;
}

}  // namespace

CriticalCflResult find_critical_cfl(const Scene& scene, double lo, double hi, int digits, int threads) {
  if (!(lo > 0.0 && hi > lo)) throw std::invalid_argument("critical-cfl: need 0 < lo < hi");
  if (digits < 1 || digits > 6) throw std::invalid_argument("critical-cfl: digits must be in 1..6");
  Classifier classify(scene, threads);
  CriticalCflResult r;
  r.bounded = bisect(classify, lo, hi, digits, [](const std::string& k) { return k == "bounded"; });
  r.stable = bisect(classify, lo, hi, digits, [](const std::string& k) { return k != "blown-up"; });
  return r;
}

}  // namespace sphconv
