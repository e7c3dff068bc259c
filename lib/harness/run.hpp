// Running one scene: building exactly the solver the scene needs, stepping it
// to t_end, and measuring it (errors against the exact solution, mass
// defect, maximum-principle violation, neighbours, steps, times).
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/flux_kernel.hpp"
#include "lib/harness/scene.hpp"

namespace sphconv {

struct RunResult {
  // What was modelled, in words ("fixed particles", "no source", ...).
  std::vector<std::string> modelled;
  std::size_t particles = 0;
  std::vector<double> spacing;  // the lattice spacing actually used, per axis
  double eps = 0.0;
  // A variable smoothing length (lib/method/smoothing.hpp): the extremes of
  // ε_k over the run's geometries and their mean at the end; NaN if fixed.
  double eps_min = std::numeric_limits<double>::quiet_NaN();
  double eps_mean = std::numeric_limits<double>::quiet_NaN();
  double eps_max = std::numeric_limits<double>::quiet_NaN();
  long eps_clamped = 0;  // ε_k clamped by smoothing_bound, summed over the geometries
  double mean_neighbours = 0.0;
  long min_neighbours = 0, max_neighbours = 0;
  long steps = 0;
  double t_end = 0.0;
  double tau_min = 0.0, tau_max = 0.0;
  double cfl_max = 0.0;  // the largest max_k τ (θ_k + ΣΓ_kl) C_k of any step
  double wall_seconds = 0.0, cpu_seconds = 0.0;
  int threads = 1;             // threads of the pair loops (finite volumes: of the cell quadrature)
  int quadrature_threads = 1;  // threads of the initial averages and the norms
  std::string pairs;           // "stored" | "on-the-fly" (lib/method/pair_storage.hpp)
  // cpu_seconds counts every thread of the run (the pair loops' threads
  // included in stepping_seconds, the cell quadrature's in
  // initial_average_seconds and norms_seconds).  Its split: setup (particles, initial cell
  // averages, solver construction), of which initial_average_seconds the
  // averages (36 i); stepping (the solver's runs); norms (error norms at t_end
  // and at the snapshots, and u_exact at the particles).  The rest of
  // cpu_seconds (reading out the final state) is small.
  double setup_seconds = 0.0, initial_average_seconds = 0.0, stepping_seconds = 0.0, norms_seconds = 0.0;
  double mass_initial = 0.0, mass_final = 0.0;
  double data_lo = 0.0, data_hi = 0.0;  // the bounds of (75 i)
  double u_min = 0.0, u_max = 0.0;
  // (75 i) over the whole run: the largest max(0, u − data_hi, data_lo − u)
  // at any step (not only at t_end).  Zero to round-off where the paper
  // proves (75 i); elsewhere the steps' excesses accumulate, so at fixed h
  // and ε it does not fall with τ (tests/lib/max_principle_test.cpp).
  double max_principle_violation = 0.0;
  // The largest excess of one step over that step's own bounds
  // [min(uⁿ, bⁿ), max(uⁿ, bⁿ)], bⁿ the boundary values the step used: this is
  // the O(τ h/ε²) remainder of the convex decomposition (57)/(58) (linear in
  // τ at fixed h, ε; docs/max-principle.md).
  double max_principle_step_violation = 0.0;
  // Moving particles only (NaN when nothing moves): the largest excess of the
  // convex part ũ^{n+1} of (36 ii), before (36 iii) scales it by w^n/w^{n+1},
  // over that step's bounds [min(uⁿ, bⁿ), max(uⁿ, bⁿ)].  This is what
  // (75 i) bounds when the weights change; u itself follows w(0)/w(t).
  double convex_step_violation = std::numeric_limits<double>::quiet_NaN();
  // Σ over steps of τ Σ_k w_k coef g(s, u_k, b): the discrete boundary flux.
  // Without a source, mass_final − mass_initial + boundary_outflow is round-off.
  double boundary_outflow = 0.0;
  // Moving particles (zero / one without advection): the largest
  // |Σ w(t)/Σ w(0) − 1| of any step, and the extremes of w_k(t)/w_k(0).
  double quadrature_loss = 0.0, w_ratio_min = 1.0, w_ratio_max = 1.0;
  double weight_sum_initial = 0.0, weight_sum_final = 0.0;  // Σ_k w_k at t0 (|Ω| up to the cells' quadrature) and t_end
  // M at t_end: the largest |u| the data, boundary values, weight ratios and
  // source admit (Solver::admissible_bound(); blow-up is |u| > 10 M).
  double admissible_bound = 0.0;
  std::size_t boundary_terms = 0;   // one-sided terms at the end (θ_k > 0, or real–ghost pairs)
  double equilibrium_defect = 0.0;  // BoundaryModel::equilibrium_defect()
  std::optional<ErrorNorms> errors;
  std::vector<double> lp_loc;  // (Σ_k ∫_{B_k ∩ K_δ} |u_k − u|^p)^{1/p} for each p of [errors]
  // Space–time L¹_loc on K_δ × [t0, t_end], t0 the first snapshot time: the
  // trapezoid rule over the L¹(K_δ) errors at the snapshots and at t_end
  // (NaN without snapshots).
  std::vector<double> snapshot_t, snapshot_l1_loc;
  double l1_loc_spacetime = std::numeric_limits<double>::quiet_NaN();
  // Final particles, in creation order: positions (dimension columns), w, u, exact u.
  int dimension = 1;
  std::vector<double> x, w, u, u_exact;
};

// Progress: (time reached, t_end, steps so far).
using Progress = std::function<void(double, double, long)>;

// Throws BlowUp (lib/method/solver.hpp) if the run blows up, SceneError for a scene
// the library cannot build.
RunResult run_scene(const Scene& scene, const Progress& progress = {});

// What a run measures besides the final state: snapshot times (increasing,
// in (0, t_end)) at which the run stops to measure L¹(K_δ) for the space–time
// norm.  Landing on a snapshot cuts one step short, so a run with snapshots
// takes up to one more step per snapshot than the same run without.
struct RunOptions {
  std::vector<double> snapshot_times;
  // Threads of the pair loops and of the cell quadrature (initial averages,
  // norms); 0: default_threads for the pair loops (work_estimate.hpp) and
  // every core for the quadrature.
  int threads = 0;
  // SolverConfig::rebuild_every_step (a measurement of the static path; the
  // results are bitwise the same).
  bool rebuild_every_step = false;
};
RunResult run_scene(const Scene& scene, const RunOptions& options, const Progress& progress = {});

// DIR/summary.json, DIR/particles.csv and DIR/particles.vtu, all written to
// temporaries and renamed only when all three were written, so that a failed
// or interrupted write leaves none of them (and no temporary) behind; DIR is
// removed again if this call created it.
// command_line: the command that made the run (lib/harness/provenance.hpp; empty for
// a library call), recorded with the run-time provenance in summary.json.
void write_run_outputs(const Scene& scene, const RunResult& result, const std::string& dir,
                       const std::string& command_line = "");

std::string summary_json(const Scene& scene, const RunResult& result, const std::string& command_line = "");

// x[,y[,z]],w,u,u_exact of the final particles (particles.csv, and the
// per-point files of sweeps that keep particles for plots).
std::string particles_csv(const RunResult& result);

// The scalar flux and numerical flux the scene names.
FluxChoice flux_choice(const Scene& scene);

// Seconds of CPU time of the calling thread (its own, also when several
// sweep points run side by side).
double thread_cpu_seconds();

}  // namespace sphconv
