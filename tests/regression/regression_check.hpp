// The regression check of error values and observed rates: a coarse set of
// studies (set.toml) is run afresh and every error and every fitted rate is
// compared with the committed baseline (tests/baselines/NAME.toml), each
// within a relative tolerance stated and justified in
// tests/baselines/tolerances.toml.
//
// Rates are checked by the least-squares slope and its 95% half-width (the
// slope and ci95 of fits.csv), never by one pair of points.  Their
// tolerance is not a free number: it is the largest change of the slope (and of
// its half-width) that errors each within the error tolerance can produce
// (rate_tolerance below), so the rate check is exactly as tight as the error
// check and cannot pass a change the error check would not.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sphconv::regression {

// One study of the regression set: the first `points` points of studies/NAME.toml.
struct Entry {
  std::string name;
  int points = 0;
  std::string covers;  // what the study stands for in the set (1D shock, ghosts on a disc, ...)
};
std::vector<Entry> load_set(const std::string& set_file);

struct PointValues {
  int index = 0;
  double h = 0.0, eps = 0.0, kappa_prime = 0.0, cfl = 0.0;  // cfl NaN under a fixed τ
  std::string status;      // ok | unstable | failed
  long unstable_step = -1;
  long particles = 0, steps = 0;
  std::map<std::string, double> errors;  // L1, L2, L1_loc, L<p>_loc, L1_loc_spacetime (not L∞: measure())
  // The value of a rate axis of lib/harness/sweep.hpp (h, eps, kappa_ratio, cfl).
  double axis(const std::string& against) const;
};

struct RateValues {
  std::string norm, against;
  double slope = 0.0, ci95 = 0.0;
  int fitted = 0;
};

struct Measurement {
  std::string name;
  std::string definition;  // FNV-1a of the study file's parsed TOML: a changed study is not a regression
  std::vector<PointValues> points;
  std::vector<RateValues> rates;
};

// Runs the first e.points points of SOURCE_DIR/studies/NAME.toml in-process
// (nothing written).
Measurement measure(const std::string& source_dir, const Entry& e, int jobs = 1);

struct Provenance {
  std::string commit, compiler, date, command;
};
void write_baseline(const std::string& file, const Measurement& m, const Provenance& p);
Measurement read_baseline(const std::string& file, Provenance* p = nullptr);

struct Tolerance {
  double error_rtol = 0.0;
};
// [default] and [study.NAME] of tolerances.toml.
Tolerance load_tolerance(const std::string& tolerances_file, const std::string& name);

// The largest change of the least-squares slope of log e against log x, and
// of its 95% half-width, when every log e_i moves by at most
// δ = log(1 + rtol): |Δb| ≤ δ Σ|x_i − x̄| / Sxx, and the residual vector moves
// by at most √n (2δ + |Δb| max|x_i − x̄|) in the 2-norm; plus 1e-12 each for the
// fit's own round-off (the slope bound is attained).
struct RateTolerance {
  double slope = 0.0, ci95 = 0.0;
};
RateTolerance rate_tolerance(const std::vector<double>& x, double rtol);

struct Comparison {
  int failures = 0;
  int values = 0;
  double max_error_deviation = 0.0;  // the largest relative deviation of an error value
  std::vector<std::string> lines;     // one per value: expected, observed, deviation, tolerance, verdict
  std::string report() const;         // every line, with a heading
};
Comparison compare(const Measurement& expected, const Measurement& observed, const Tolerance& tolerance);

}  // namespace sphconv::regression
