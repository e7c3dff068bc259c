// Work–precision: the error of several studies of one problem against the
// CPU seconds their points cost, so that a reader sees, for a target error,
// which setting is cheapest (docs/work-precision.md).  Each study is a
// refinement sweep (SPH along h, or the finite-volume baseline in h-alone);
// its errors.csv gives, per point, the error in the chosen norm and the CPU
// seconds split into setup, stepping and norms.
//
// The work of a point is the solver's own thread CPU time: cpu_seconds less
// norms_seconds (the error-norm quadrature is the harness's cost, not the
// scheme's; the table says how large it was).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sphconv {

struct WorkPrecisionPoint {
  int index = 0;               // the point's index in its study (refinement order)
  double h = 0.0;
  double solver_seconds = 0.0; // cpu_seconds − norms_seconds
  double norms_seconds = 0.0;
  double error = 0.0;
  bool pareto = false;         // on the front of all curves (no point is both cheaper and more accurate)
};

struct WorkPrecisionCurve {
  std::string name;    // the setting (the study's name without the family's prefix)
  std::string scheme;  // sph | fv1 | fv2-minmod | fv2-mc
  std::vector<WorkPrecisionPoint> points;  // finished points above round-off, in refinement order
  int skipped = 0;     // unstable, failed or round-off points (never on a curve)
};

// The curve of one study's results directory: rows with status ok and an
// error above round-off (sweep.hpp, at_round_off) in column `norm`.  Throws
// std::runtime_error naming the file (and the column or point) when
// errors.csv is missing, lacks a column, or a finished point has no CPU split.
WorkPrecisionCurve read_work_precision_curve(const std::string& dir, const std::string& name, const std::string& norm);

// The solver seconds at which the curve first reaches `target`: log–log
// interpolation between the successive points that bracket it (the first
// crossing in refinement order); the first point's seconds if that point is
// already below the target (then at_first is set); nullopt if no point
// reaches it.
std::optional<double> seconds_at_error(const WorkPrecisionCurve& curve, double target, bool* at_first = nullptr);

// Marks the points no other point of any curve dominates (cheaper and at
// least as accurate, or as cheap and more accurate).
void mark_pareto_front(std::vector<WorkPrecisionCurve>& curves);

// The markdown table: for each target error, the cheapest SPH setting and
// its seconds, and the seconds of each finite-volume curve for the same
// error ("not reached" where a sweep does not get there); then each curve's
// points, its share of norm quadrature, and the Pareto front.
std::string work_precision_table(const std::string& title, const std::string& norm,
                                 const std::vector<WorkPrecisionCurve>& curves, const std::vector<double>& targets);

// One row per point of every curve: name,scheme,index,h,solver_seconds,norms_seconds,error,pareto.
std::string work_precision_csv(const std::vector<WorkPrecisionCurve>& curves);

}  // namespace sphconv
