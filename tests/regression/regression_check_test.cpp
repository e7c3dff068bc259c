// The comparison itself: a value outside its tolerance fails and is listed
// with expected and observed; the rate tolerance bounds the slope and
// half-width changes that errors within the error tolerance can cause
// (checked against random perturbations, the fit recomputed by lib).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/harness/sweep.hpp"
#include "tests/regression/regression_check.hpp"

namespace {

using namespace sphconv::regression;

Measurement synthetic() {
  Measurement m;
  m.name = "synthetic";
  m.definition = "0123456789abcdef";
  const double h[] = {0.04, 0.02, 0.01, 0.005};
  for (int i = 0; i < 4; ++i) {
    PointValues p;
    p.index = i, p.h = h[i], p.eps = 0.1 * std::pow(h[i] / 0.04, 0.4), p.cfl = 0.5, p.status = "ok";
    p.particles = 100 << i, p.steps = 50 << i;
    p.errors["L1"] = 0.3 * std::pow(h[i], 0.7) * (1.0 + 0.05 * (i % 2));
    m.points.push_back(p);
  }
  std::vector<double> x, e;
  for (const auto& p : m.points) x.push_back(p.h), e.push_back(p.errors.at("L1"));
  RateValues r{"L1", "h", 0.0, 0.0, 0};
  sphconv::fit_log_slope(x, e, r.slope, r.ci95, &r.fitted);
  m.rates.push_back(r);
  return m;
}

TEST(RegressionCheck, IdenticalPasses) {
  const Measurement m = synthetic();
  const Comparison c = compare(m, m, Tolerance{1e-9});
  EXPECT_EQ(c.failures, 0) << c.report();
  EXPECT_EQ(c.values, 1 + 4 * 5 + 1);  // points, 4 × (parameters, status, N, steps, L1), one rate
}

TEST(RegressionCheck, AnErrorJustOutsideItsToleranceFailsAndIsListed) {
  const Measurement e = synthetic();
  Measurement o = e;
  o.points[2].errors["L1"] *= 1.0 + 2e-9;
  const Comparison c = compare(e, o, Tolerance{1e-9});
  EXPECT_GE(c.failures, 1);
  EXPECT_NE(c.report().find("FAIL  point 2 (h = 0.01) L1: expected"), std::string::npos) << c.report();
  // Every value is listed, the passing ones too.
  EXPECT_NE(c.report().find("ok    point 0 (h = 0.04) L1"), std::string::npos) << c.report();
  o.points[2].errors["L1"] = e.points[2].errors.at("L1") * (1.0 + 0.5e-9);
  EXPECT_EQ(compare(e, o, Tolerance{1e-9}).failures, 0);
}

TEST(RegressionCheck, CountsAndStatusAreExact) {
  const Measurement e = synthetic();
  for (int what = 0; what < 3; ++what) {
    Measurement o = e;
    if (what == 0) o.points[1].steps += 1;
    if (what == 1) o.points[1].particles += 1;
    if (what == 2) o.points[1].status = "unstable";
    EXPECT_EQ(compare(e, o, Tolerance{1.0}).failures, 1) << what;
  }
  Measurement o = e;
  o.definition = "fedcba9876543210";
  EXPECT_NE(compare(e, o, Tolerance{1.0}).report().find("changed since the baseline"), std::string::npos);
}

TEST(RegressionCheck, RateToleranceBoundsEveryPerturbationWithinTheErrorTolerance) {
  const Measurement base = synthetic();
  std::vector<double> x, e;
  for (const auto& p : base.points) x.push_back(p.h), e.push_back(p.errors.at("L1"));
  const double rtol = 1e-6;
  const RateTolerance bound = rate_tolerance(x, rtol);
  double worst_slope = 0.0, worst_ci = 0.0;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> sign(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> p = e;
    // The extreme perturbations (every error at ± its tolerance) are the worst cases.
    for (double& v : p) v *= sign(rng) ? 1.0 + rtol : 1.0 / (1.0 + rtol);
    double slope = 0.0, ci = 0.0;
    sphconv::fit_log_slope(x, p, slope, ci);
    worst_slope = std::max(worst_slope, std::abs(slope - base.rates[0].slope));
    worst_ci = std::max(worst_ci, std::abs(ci - base.rates[0].ci95));
  }
  EXPECT_LE(worst_slope, bound.slope);
  EXPECT_LE(worst_ci, bound.ci95);
  // And the bound is not loose by orders of magnitude (it is what the check uses).
  EXPECT_GT(worst_slope, 0.2 * bound.slope);
  EXPECT_GT(worst_ci, 0.01 * bound.ci95);
}

}  // namespace
