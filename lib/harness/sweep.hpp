// Sweeps: a study file is a scene plus a [sweep] table that says which
// discretization parameters vary from point to point (studies/README.md, "[sweep] keys").
//
// Regimes along h (rates against h and against ε):
//   theory            ε = ε0 (h/h0)^α with 0 < α < 1/2, so h/ε² → 0
//   fixed-neighbours  ε = ε0 h/h0 (ε/h constant: common SPH practice)
//   h-alone           h alone varies; ε, κ' and the time step rule are the
//                     scene's (rates against h only).  The only along-h regime
//                     of a finite-volume scene ([scheme] method = "fv": no ε).
// One-parameter regimes at the scene's h (no rate: the swept parameter is not
// a refinement path, and the error need not be a power of it; cfl-alone's
// error is U-shaped in the CFL number):
//   eps-alone         ε = values[i]
//   kappa-alone       κ'/ε = values[i], ε from the scene
//   cfl-alone         cfl = values[i]
// A stability map over a grid of two parameters (no rate):
//   map               x = values of x_values, y = values of y_values; an axis
//                     is "cfl", "eps_over_h" (ε = value × h), "h_over_eps2"
//                     (ε = √(h / value)), "kappa_over_eps" (κ' = value × ε),
//                     "eps_over_sqrt_tau" (a fixed τ = (ε / value)², not the
//                     CFL step) or any numeric scene key "section.key"
//                     (discretization.jitter, discretization.tau,
//                     initial.amplitude, ...); at most one axis sets ε and at
//                     most one the time step; point i is
//                     (x_values[i % nx], y_values[i / nx])
// κ' = kappa_ratio × ε except in kappa-alone (and a map along kappa_over_eps).  The time step comes from the
// scene's CFL number unless the study gives a schedule
//   τ = tau0 (ε/ε0)^γ        (discretization.tau, independent of the CFL bound;
//                             γ > 2 breaks ε/√τ → 0 on purpose)
// Each point is the scene with discretization.h, .eps, .kappa_prime and
// .cfl or .tau set; its result is one row of errors.csv.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/harness/provenance.hpp"
#include "lib/harness/run.hpp"
#include "lib/harness/scene.hpp"

namespace sphconv {

struct TauSchedule {
  double tau0 = 0.0, gamma = 0.0;  // τ = tau0 (ε/eps0)^gamma
};

struct Study {
  std::string file;
  toml::table scene_table;  // the scene part, [sweep] removed
  std::string regime;       // theory | fixed-neighbours | eps-alone | kappa-alone | cfl-alone | map
  std::vector<double> h;       // along-h regimes
  std::vector<double> values;  // one-parameter regimes: the swept parameter
  std::string map_x, map_y;                  // map: the two axes
  std::vector<double> map_x_values, map_y_values;
  double eps0 = 0.0, h0 = 0.0, alpha = 0.0, kappa_ratio = 0.0;
  std::optional<TauSchedule> schedule;
  int quick_points = 3;  // how many leading (coarsest) points --quick runs
  // Space–time L¹_loc on K_δ × [spacetime_t0, t_end] from spacetime_snapshots
  // equally spaced snapshots (0: not measured).
  double spacetime_t0 = 0.0;
  int spacetime_snapshots = 0;
  std::string norm = "L1";  // the headline norm of table.md's rate columns, table.tex and the plots: L1 | L2 | L1_loc | L1_loc_spacetime
  std::string title;
  std::string scheme = "sph";  // scheme_label of the scene (every point has the scene's scheme)

  bool along_h() const { return regime == "theory" || regime == "fixed-neighbours" || regime == "h-alone"; }
  // The parameters the rates are fitted against: {"h", "eps"} along h ({"h"}
  // in h-alone, where ε does not vary); none for a one-parameter sweep or a map.
  std::vector<std::string> rate_axes() const;
  // The swept parameter, the x axis of the tables and plots: "h" along h,
  // else "eps", "kappa_ratio" or "cfl".
  std::string swept_axis() const;
  bool is_map() const { return regime == "map"; }
  std::size_t point_count() const {
    return along_h() ? h.size() : is_map() ? map_x_values.size() * map_y_values.size() : values.size();
  }
  // A map's point i: its x and y values.
  double map_x_of(std::size_t i) const { return map_x_values[i % map_x_values.size()]; }
  double map_y_of(std::size_t i) const { return map_y_values[i / map_x_values.size()]; }
};

Study load_study(const std::string& path, const std::vector<std::string>& overrides = {});
Study parse_study(toml::table table, const std::string& name);

// One line saying how the parameters are tied (it heads every table).
std::string regime_line(const Study& study);

struct SweepPoint {
  int index = 0;
  std::vector<std::string> sets;  // the --set assignments that make this point
  std::string fingerprint;        // the full resolved scene of the point, as TOML, and its snapshots
  Scene scene;
  RunOptions run_options;         // snapshot times of the space–time norm
};

std::vector<SweepPoint> sweep_points(const Study& study);

struct PointOutcome {
  double h = 0.0, eps = 0.0, kappa_prime = 0.0;
  double cfl = 0.0;        // NaN under a fixed time step
  double tau_fixed = 0.0;  // NaN under the CFL number
  std::string scheme = "sph";  // scheme_label of the point's scene: sph | fv1 | fv2-minmod | fv2-mc
  bool stable = true;
  long unstable_step = -1;  // for an unstable point: the step where it blew up
  std::string reason;       // and why
  bool failed = false;      // the run threw something else than BlowUp (reason says what); not stored, so a rerun retries it
  bool reused = false;      // read back from a finished record instead of run
  // The record was written by another binary (its identity differs from this
  // one's) and reused only because SweepOptions::reuse_stale was given.
  bool stale = false;
  std::string binary;       // the identity of the binary that computed it (build_identity.hpp)
  // Where it was computed (date, host, commit, dirty flag, command line);
  // empty for a record written before records kept it.
  std::optional<PointOrigin> origin;
  double map_x = 0.0, map_y = 0.0;  // a map's point: its axis values
  std::string fingerprint;  // SweepPoint::fingerprint: the point's resolved scene (provenance.json lists it)
  std::optional<RunResult> result;
  // The value of a rate axis ("h", "eps", "kappa_ratio", "cfl").
  double axis(const std::string& name) const;
  // The time step of the table's τ column: the fixed τ, or the smallest CFL step.
  double tau() const;
  // The ε of the regime h/ε²: ε, or min_k ε_k with a variable smoothing length.
  double regime_eps() const;
  bool variable_smoothing() const { return result && std::isfinite(result->eps_min); }
};

// An error at round-off level: below kRoundOffError in absolute value, or
// negative (a sum of cancelling signed terms, as the defect studies' errors
// of a kept uniform state are).  It is reported as round-off and never
// enters a rate.  1e-13 is ~500 ulps of an O(1) error: the measured errors
// of kept states are 1e-18…1e-16, the smallest real ones of the committed
// studies above 1e-6.
inline constexpr double kRoundOffError = 1e-13;
inline bool at_round_off(double error) { return std::isfinite(error) && error < kRoundOffError; }

// The class of a point of a stability map (or of any point):
//   "bounded"    it ran to t_end and kept the bounds of (75 i) to round-off:
//                the excess max(0, u − data_hi, data_lo − u) at any step is
//                at most kExcessRoundOff × max(1, data_hi − data_lo)
//   "violating"  it ran to t_end, bounded by the blow-up test (|u| ≤ 10 M,
//                lib/method/solver.hpp), but left the bounds by more
//   "blown-up"   unstable: |u| > 10 M or the particle quadrature was lost
//   "failed"     an error, not an instability
// 1e-12 is ~4,500 ulps: the excesses measured where (75 i) is proved are
// ≤ 1e-15 on data of size 1 (tests/lib/max_principle_test.cpp).
// With moving particles ([model] advection) u follows w(0)/w(t) and leaves
// the data's bounds by design; (75 i) bounds the convex part ũ^{n+1} before
// (36 iii) scales it, so the class is judged on the largest excess of ũ over
// each step's bounds (RunResult::convex_step_violation), against
// kExcessRoundOff × max(1, data range, range of u at t_end).
inline constexpr double kExcessRoundOff = 1e-12;
std::string stability_class(const PointOutcome& point);
// The excess a run's class is judged on: convex_step_violation for moving
// particles, else max_principle_violation.
double class_excess(const RunResult& result);

struct Rate {
  std::string norm;               // L1, L2, L1_loc or L1_loc_spacetime
  std::string against;            // a rate axis of the study
  std::vector<double> successive; // between points i-1 and i (NaN where undefined: unstable or round-off)
  double slope = 0.0, ci95 = 0.0; // least squares over the stable points above round-off, ± its 95% half-width
  int fitted = 0;                 // how many points the fit used
};

struct SweepOutcome {
  std::vector<PointOutcome> points;
  std::vector<Rate> rates;
  int jobs = 1;
  std::string binary;  // the identity this sweep ran under (and compared records with)
  bool reuse_stale = false;
  std::string command_line;  // SweepOptions::command_line
  // Points that failed (an error, not an instability): the CLI exits 1 if any.
  int failed_points() const;
};

struct SweepOptions {
  std::string out_dir;  // empty: nothing written
  int jobs = 1;
  int threads = 0;            // threads of each point's pair loops; 0: cores / jobs
  bool progress = false;      // a progress line on stderr (set it only when stderr is a terminal)
  int only_point = -1;        // >= 0: run this point alone (a job-array task)
  bool collect_only = false;  // build tables from finished points, run none
  int first_points = -1;      // >= 0: only the first so many points (--quick)
  bool keep_particles = true; // write DIR/points/point-I.particles.csv for the plots
  // A finished record is reused only if it was written by the same binary
  // (build_identity.hpp), unless reuse_stale: then it is reused and marked stale.
  bool reuse_stale = false;
  std::string binary;         // the identity to run under; empty: binary_identity() (tests set it)
  std::string command_line;   // the command that ran the sweep (provenance.json; lib/harness/provenance.hpp)
};

// DIR/points/point-I.toml: the record's TOML, then a last line
//   record_checksum = "fnv1a64:H"
// with H the hash of every byte before that line.  A record without that
// last line, or whose hash differs (truncated, damaged), is not finished.
std::string sealed_record(const std::string& toml_text);
// The TOML text of a sealed record, or nullopt if the seal is missing or wrong.
std::optional<std::string> unseal_record(const std::string& file_text);

// Thrown by --collect when a point has no finished record.
class MissingPoints : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SweepOutcome run_sweep(const Study& study, const SweepOptions& options);

// Least-squares slope of log e against log x over the finite positive pairs,
// with the 95% half-width t_{0.975, n−2} × its standard error (NaN for n < 3).
void fit_log_slope(const std::vector<double>& x, const std::vector<double>& e, double& slope, double& ci95,
                   int* used = nullptr);

std::string sweep_table_markdown(const Study& study, const SweepOutcome& outcome);
// Writes errors.csv, rates.csv, table.md, table.tex and provenance.json to dir.
void write_sweep_outputs(const Study& study, const SweepOutcome& outcome, const std::string& dir);

// The embedded default study: 1D periodic linear advection of sin 2πx in the
// theory regime (the README's first command).
Study default_study();

}  // namespace sphconv
