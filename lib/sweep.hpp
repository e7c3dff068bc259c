// Sweeps: a study file is a scene plus a [sweep] table that ties ε and κ' to
// h along a named regime (DESIGN.md, "Regimes"):
//
//   theory            ε = ε0 (h/h0)^α with 0 < α < 1/2, so h/ε² → 0
//   fixed-neighbours  ε = ε0 h/h0 (ε/h constant: common SPH practice)
//
// and κ' = kappa_ratio × ε in both.  Each point is the scene with
// discretization.h, .eps and .kappa_prime set; its result is one row of
// errors.csv, and the observed rates against h and against ε go to rates.csv.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/run.hpp"
#include "lib/scene.hpp"

namespace sphconv {

struct Study {
  std::string file;
  toml::table scene_table;  // the scene part, [sweep] removed
  std::string regime;
  std::vector<double> h;
  double eps0 = 0.0, h0 = 0.0, alpha = 0.0, kappa_ratio = 0.0;
  std::string title;
};

Study load_study(const std::string& path, const std::vector<std::string>& overrides = {});
Study parse_study(toml::table table, const std::string& name);

struct SweepPoint {
  int index = 0;
  std::vector<std::string> sets;  // the --set assignments that make this point
  Scene scene;
};

std::vector<SweepPoint> sweep_points(const Study& study);

struct PointOutcome {
  double h = 0.0, eps = 0.0, kappa_prime = 0.0;
  bool stable = true;
  std::string reason;  // for an unstable point: step and cause
  std::optional<RunResult> result;
};

struct Rate {
  std::string norm;
  std::string against;            // "h" or "eps"
  std::vector<double> successive; // between points i-1 and i (NaN where undefined)
  double slope = 0.0, ci95 = 0.0; // least squares over the stable points, ± its 95% half-width
};

struct SweepOutcome {
  std::vector<PointOutcome> points;
  std::vector<Rate> rates;
};

struct SweepOptions {
  std::string out_dir;  // empty: nothing written
  int jobs = 1;
  bool progress = false;
  int only_point = -1;        // >= 0: run this point alone (a job-array task)
  bool collect_only = false;  // build tables from finished points, run none
};

// Thrown by --collect when a point has no finished record.
class MissingPoints : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SweepOutcome run_sweep(const Study& study, const SweepOptions& options);

std::string sweep_table_markdown(const Study& study, const SweepOutcome& outcome);
// Writes errors.csv, rates.csv, table.md, table.tex and provenance.json to dir.
void write_sweep_outputs(const Study& study, const SweepOutcome& outcome, const std::string& dir);

// The embedded default study: 1D periodic linear advection of sin 2πx in the
// theory regime (the README's first command).
Study default_study();

}  // namespace sphconv
