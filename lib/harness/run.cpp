#include "lib/harness/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "lib/harness/boundary_data.hpp"
#include "lib/harness/build_identity.hpp"
#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/domain.hpp"
#include "lib/harness/atomic_file.hpp"
#include "lib/method/finite_volume.hpp"
#include "lib/method/max_product.hpp"
#include "lib/harness/json.hpp"
#include "lib/harness/model_fields.hpp"
#include "lib/harness/provenance.hpp"
#include "lib/harness/scene_particles.hpp"
#include "lib/method/solver.hpp"
#include "lib/harness/vtk.hpp"
#include "lib/harness/work_estimate.hpp"
#include "reference/quadrature.hpp"
#include "lib/method/slab_schedule.hpp"
#include "lib/method/thread_count.hpp"

#include <omp.h>

namespace sphconv {

FluxChoice flux_choice(const Scene& s) {
  FluxChoice c;
  c.flux = flux_from_name(s.model.flux.kind);
  if (auto it = s.model.flux.params.find("a"); it != s.model.flux.params.end())
    c.buckley_leverett_a = std::get<double>(it->second);
  if (auto it = s.model.flux.params.find("coefficients"); it != s.model.flux.params.end())
    c.polynomial_coefficients = std::get<std::vector<double>>(it->second);
  for (const auto& t : s.model.terms) {  // [[model.terms]], two or more
    TermFluxChoice term{flux_from_name(t.flux.kind), {}};
    if (auto it = t.flux.params.find("coefficients"); it != t.flux.params.end())
      term.polynomial_coefficients = std::get<std::vector<double>>(it->second);
    c.terms.push_back(term);
  }
  c.numerical_flux = numerical_flux_from_name(s.discretization.numerical_flux);
  return c;
}

double thread_cpu_seconds() { return this_thread_cpu_seconds(); }  // lib/method/slab_schedule.hpp

namespace {

// This thread's CPU seconds and those the cell quadrature's other threads
// have spent for it (lib/harness/cell_quadrature.hpp): the clock of the
// initial averages and the norms, which run their cells on the run's threads.
double quadrature_cpu_seconds() { return this_thread_cpu_seconds() + quadrature_worker_seconds(); }

// The threads of the cell quadrature (the initial averages and the norms):
// the run's --threads, or every core when none is given, whatever the pair
// loops use (default_threads keeps a small scene's pair loops on one thread
// because a parallel region per step costs more than its step; the
// quadrature is one region per evaluation of the norms, and its cells cost
// microseconds to seconds each).  Set by the run, taken by QuadratureThreads
// around each quadrature.
thread_local int quadrature_threads = 1;
struct QuadratureThreads : ScopedThreadCount {
  QuadratureThreads() : ScopedThreadCount(quadrature_threads) {}
};

// The cell of a moving particle at time t.  Without advection it is the
// initial cell.  With advection: a ring cell (disc) is turned by the angle its
// particle turned about the centre — exact for the rigid rotations a disc
// admits with a·n = 0; a box cell is approximated by the initial cell's box
// translated to x_k(t) and scaled isotropically to volume w_k(t): exact for
// translations, first order in the cell size otherwise (docs/scheme.md, "Initial values and error norms").
template <int dim>
ParticleSet<dim> cells_at_final_time(ParticleSet<dim> p, const std::vector<double>& w0,
                                     const std::vector<Vec<dim>>& x0, bool moved) {
  if (!moved) return p;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p.polar_cell.empty()) {
      if constexpr (dim == 2) {
        const Vec<dim> a = x0[p.id[k]] - p.disc_center, b = p.x[k] - p.disc_center;
        if (a.norm() > 0.0) {
          const double turn = std::atan2(a[0] * b[1] - a[1] * b[0], a.dot(b));
          // Keep θ0 in [0, 2π): the sector is the same set.
          const double two_pi = 2.0 * std::numbers::pi;
          const double th0 = std::fmod(p.polar_cell[k][2] + turn + two_pi, two_pi);
          p.polar_cell[k][3] = th0 + (p.polar_cell[k][3] - p.polar_cell[k][2]);
          p.polar_cell[k][2] = th0;
        }
      }
      continue;
    }
    const double scale = std::pow(p.w[k] / w0[p.id[k]], 1.0 / dim);
    const Vec<dim> half = 0.5 * scale * (p.cell_hi[k] - p.cell_lo[k]);
    p.cell_lo[k] = p.x[k] - half;
    p.cell_hi[k] = p.x[k] + half;
  }
  return p;
}

// What a run records after each step, for either scheme: the boundary
// outflow, (75 i) against the data's bounds and against the bounds of the
// step itself (uⁿ and the boundary values bⁿ it used), the CFL steps, and
// the step limit.
struct StepTracking {
  RunResult& r;
  const Scene& s;
  const Progress& progress;
  double step_lo = 0.0, step_hi = 0.0;
  StepTracking(RunResult& result, const Scene& scene, const Progress& p, const std::vector<double>& u0)
      : r(result), s(scene), progress(p) {
    auto [u_lo, u_hi] = std::minmax_element(u0.begin(), u0.end());
    step_lo = u0.size() ? *u_lo : 0.0, step_hi = u0.size() ? *u_hi : 0.0;
  }
  void operator()(const std::vector<double>& b, const std::vector<double>& u, const StepReport& rep, long steps,
                  double time) {
    r.boundary_outflow += rep.boundary_outflow;
    for (double v : b) step_lo = std::min(step_lo, v), step_hi = std::max(step_hi, v);
    if (std::isfinite(rep.convex_lo))  // moving particles: (75 i) on ũ^{n+1}, before the weight ratio
      r.convex_step_violation = std::max({std::isfinite(r.convex_step_violation) ? r.convex_step_violation : 0.0,
                                          rep.convex_hi - step_hi, step_lo - rep.convex_lo});
    if (!u.empty()) {
      // std::minmax_element's values (u is finite: the step checked it), 11%
      // of a 1D step's time before it vectorised.
      const auto [mn, mx] = value_range(u.data(), u.size());
      r.max_principle_step_violation = std::max({r.max_principle_step_violation, mx - step_hi, step_lo - mn});
      r.max_principle_violation = std::max({r.max_principle_violation, mx - r.data_hi, r.data_lo - mn});
      step_lo = mn, step_hi = mx;
    }
    // The last step, cut to land on t_end, says nothing of the CFL bound.
    if (!rep.clipped || steps == 1) {
      r.tau_min = std::min(r.tau_min, rep.tau);
      r.tau_max = std::max(r.tau_max, rep.tau);
    }
    r.cfl_max = std::max(r.cfl_max, rep.cfl_number);
    // The estimate before the run (lib/harness/work_estimate.hpp) can be wrong (τ
    // shrinks as the data steepen or grow): the limit holds while running too.
    if (static_cast<double>(steps) >= s.limits.max_steps && time < s.t_end)
      throw std::runtime_error("the run reached [limits] max_steps = " + std::to_string(steps) + " steps at t = " +
                               std::to_string(time) + " of t_end = " + std::to_string(s.t_end) +
                               " (τ = " + std::to_string(rep.tau) + "); raise the limit with --max-steps S");
    if (progress) progress(time, s.t_end, steps);
  }
};

// The final measurements of a run, SPH or finite volume: the error norms at
// t_end of the cells make_cells() gives (timed as norms), the space–time
// L¹_loc by the trapezoid rule over the snapshots and t_end, and the final
// state q in creation order with u_exact at its points.  Returns the thread
// CPU time at which the output loop began: that loop is dominated by
// u_exact, a norm's cost, which the caller adds to norms_seconds once it has
// read cpu_seconds.
template <int dim, class MakeCells>
double record_final_state(RunResult& r, const ParticleSet<dim>& q, const reference::Field<dim>* exact,
                          const PeriodicBox<dim>& box, const Scene& s, const MakeCells& make_cells) {
  if (exact) {
    const double norms0 = quadrature_cpu_seconds();
    {
      const QuadratureThreads threads;
      r.errors = error_norms(make_cells(), *exact, r.t_end, box, s.errors.loc_distance, s.errors.p);
    }
    r.lp_loc = r.errors->lp_loc;
    if (!r.snapshot_t.empty()) {  // trapezoid rule over the snapshots and t_end
      r.l1_loc_spacetime = 0.0;
      for (std::size_t i = 0; i < r.snapshot_t.size(); ++i) {
        const double t1 = i + 1 < r.snapshot_t.size() ? r.snapshot_t[i + 1] : r.t_end;
        const double e1 = i + 1 < r.snapshot_t.size() ? r.snapshot_l1_loc[i + 1] : r.errors->l1_loc;
        r.l1_loc_spacetime += 0.5 * (t1 - r.snapshot_t[i]) * (r.snapshot_l1_loc[i] + e1);
      }
    }
    r.norms_seconds += quadrature_cpu_seconds() - norms0;
  }
  std::vector<std::size_t> at(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) at[q.id[k]] = k;
  const double output0 = thread_cpu_seconds();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::size_t k = at[i];
    for (int a = 0; a < dim; ++a) r.x.push_back(q.x[k][a]);
    r.w.push_back(q.w[k]);
    r.u.push_back(q.u[k]);
    r.u_exact.push_back(exact ? (*exact)(to_reference_point(q.x[k]), r.t_end) : std::numeric_limits<double>::quiet_NaN());
  }
  return output0;
}

// What both schemes start from: the lattice's particles (the finite-volume
// cells are the same cells), the exact solution, and the initial values as
// cell averages (36 i), of the exact solution at t = 0 or of [initial].
template <int dim>
struct InitialState {
  ParticleSet<dim> p;
  std::shared_ptr<const reference::Field<dim>> exact;
};

template <int dim>
InitialState<dim> initial_state(const Scene& s, RunResult& r) {
  InitialState<dim> st;
  Vec<dim> spacing;
  st.p = make_scene_particles<dim>(s, &spacing);
  r.spacing.assign(spacing.data(), spacing.data() + dim);
  if (s.exact) st.exact = reference::make_exact<dim>(*s.exact, problem_of(s));
  const double averages0 = quadrature_cpu_seconds();
  {
    const QuadratureThreads threads;
    if (s.initial.kind == "exact") {
      set_cell_averages(st.p, *st.exact, 0.0);
    } else {
      set_cell_averages(st.p, *reference::make_initial<dim>(s.initial));
    }
  }
  r.initial_average_seconds = quadrature_cpu_seconds() - averages0;
  return st;
}

// Running a built stepper (Solver or FiniteVolume) to t_end and measuring it
// the same way for both: the bounds of (75 i), every step through
// StepTracking, the snapshots of the space–time L¹_loc (the run stops at each
// snapshot time, the step before it cut to land on it), the final mass, range
// and admissible bound, and the final state (record_final_state).
//   state(stepper)        the particles or cells now
//   wall_values(stepper)  the boundary values the last step used
//   cells(stepper)        the cells the norms integrate over now (for moving
//                         particles, the cells advected with them)
// Returns the thread CPU time at which the output loop began (see
// record_final_state).
template <int dim, class Stepper, class State, class WallValues, class Cells>
double run_and_measure(RunResult& r, const Scene& s, const RunOptions& options, const Progress& progress,
                       Stepper& stepper, const reference::Field<dim>* exact, const PeriodicBox<dim>& box,
                       const State& state, const WallValues& wall_values, const Cells& cells) {
  r.mass_initial = state(stepper).mass();
  r.data_lo = stepper.data_lo();
  r.data_hi = stepper.data_hi();
  r.tau_min = std::numeric_limits<double>::infinity();
  StepTracking track(r, s, progress, state(stepper).u);
  const auto on_step = [&](const Stepper& v, const StepReport& rep) {
    track(wall_values(v), state(v).u, rep, v.steps(), v.time());
  };
  for (double ts : options.snapshot_times) {
    if (!exact || !(ts < s.t_end)) break;
    const double run0 = thread_cpu_seconds();
    stepper.run(ts, on_step);
    r.stepping_seconds += thread_cpu_seconds() - run0;
    const double norms0 = quadrature_cpu_seconds();
    r.snapshot_t.push_back(stepper.time());
    const QuadratureThreads threads;
    r.snapshot_l1_loc.push_back(
        error_norms(cells(stepper), *exact, stepper.time(), box, s.errors.loc_distance, s.errors.p).l1_loc);
    r.norms_seconds += quadrature_cpu_seconds() - norms0;
  }
  const double run0 = thread_cpu_seconds();
  stepper.run(s.t_end, on_step);
  r.stepping_seconds += thread_cpu_seconds() - run0;
  const ParticleSet<dim>& q = state(stepper);
  r.particles = q.size();
  r.steps = stepper.steps();
  r.t_end = stepper.time();
  r.mass_final = q.mass();
  const auto [mn, mx] = std::minmax_element(q.u.begin(), q.u.end());
  r.u_min = *mn;
  r.u_max = *mx;
  r.max_principle_violation = std::max({r.max_principle_violation, r.u_max - r.data_hi, r.data_lo - r.u_min});
  r.admissible_bound = stepper.admissible_bound();
  return record_final_state(r, q, exact, box, s, [&]() -> decltype(auto) { return cells(stepper); });
}

template <int dim>
RunResult run_in(const Scene& s, const RunOptions& options, const Progress& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const int threads = options.threads > 0 ? options.threads : default_threads(s, omp_get_num_procs());
  omp_set_num_threads(threads);
  quadrature_threads = options.threads > 0 ? options.threads : omp_get_num_procs();
  const double cpu0 = quadrature_cpu_seconds();
  const double worker0 = worker_cpu_seconds();
  RunResult r;
  r.threads = threads;
  r.quadrature_threads = quadrature_threads;
  r.dimension = dim;
  const auto& z = s.discretization;
  const PeriodicBox<dim> box = scene_box<dim>(s);
  InitialState<dim> init = initial_state<dim>(s, r);
  const std::vector<double> w0(init.p.w);
  const std::vector<Vec<dim>> x0(init.p.x);

  const ModelFields<dim> fields = make_model_fields<dim>(s);
  SolverConfig<dim> c;
  c.box = box;
  c.kernel = kernel_from_name(z.kernel);
  c.eps = z.eps;
  c.cfl = z.cfl;
  c.tau = z.tau;
  c.velocity = fields.velocity;
  c.terms = fields.terms;
  c.advection = fields.advection;
  c.source = fields.source;
  r.modelled.push_back(fields.advection ? "moving particles (advection " + s.model.advection.kind + ")"
                                        : "fixed particles and neighbour data (no advection)");
  r.modelled.push_back(fields.source ? "source " + s.model.source.kind : "no source term");
  r.modelled.push_back(fields.velocity->depends_on_x() ? "space-dependent flux velocity" : "constant flux velocity");
  if (s.boundary.method != "none") {
    std::shared_ptr<const Domain<dim>> domain;
    if (s.domain.shape == "disc" || s.domain.shape == "ball") {
      domain = std::make_shared<DiscDomain<dim>>(scene_disc_center<dim>(s), s.domain.radius);
    } else if (s.domain.shape == "polygon") {
      if constexpr (dim == 2)
        domain = std::make_shared<PolygonDomain<dim>>(s.domain.vertices, s.boundary.corners == "edge-mirrors"
                                                                               ? PolygonCorners::edge_mirrors_only
                                                                               : PolygonCorners::dihedral);
    } else {
      domain = std::make_shared<BoxDomain<dim>>(box);
    }
    const Kernel<dim> kernel(c.kernel, c.eps);
    auto data = make_boundary_data<dim>(s, init.exact);
    if (s.boundary.method == "forces")
      c.boundary = std::make_shared<BoundaryForces<dim>>(domain, kernel, z.kappa_prime, data);
    else
      c.boundary = std::make_shared<GhostParticles<dim>>(domain, kernel, data);
    r.modelled.push_back("boundary " + s.boundary.method + " with data " + s.boundary.data.kind);
  } else {
    r.modelled.push_back(s.domain.periodic ? "periodic domain, no boundary model"
                                           : "no boundary model (data away from the boundary)");
  }

  c.smoothing = smoothing_from_name(z.smoothing);
  if (c.smoothing != Smoothing::fixed) {
    c.n_sph = *z.n_sph;
    c.smoothing_bound = z.smoothing_bound;
    c.smoothing_rule = smoothing_rule_from_name(z.smoothing_rule);
    r.modelled.push_back("variable smoothing length (" + z.smoothing + ", rule " + z.smoothing_rule + ")");
  }
  c.pair_storage = pair_storage_of(s, estimate_size(s));
  c.rebuild_every_step = options.rebuild_every_step;
  r.pairs = pair_storage_name(c.pair_storage);
  r.modelled.push_back(c.pair_storage == PairStorage::stored    ? "pairs stored"
                       : c.pair_storage == PairStorage::lattice ? "pairs as one lattice stencil"
                                                                : "pairs computed on the fly");
  std::unique_ptr<Solver<dim>> solver;
  try {
    solver = std::make_unique<Solver<dim>>(c, std::move(init.p), make_flux_kernel(flux_choice(s)));
  } catch (const std::invalid_argument& e) {
    throw SceneError(s.file + ": [discretization] " + e.what());
  }
  r.setup_seconds = quadrature_cpu_seconds() - cpu0;
  const bool moving = static_cast<bool>(fields.advection);
  const double output0 = run_and_measure<dim>(
      r, s, options, progress, *solver, init.exact.get(), box,
      [](const Solver<dim>& v) -> const ParticleSet<dim>& { return v.particles(); },
      [](const Solver<dim>& v) -> const std::vector<double>& { return v.boundary_terms().b; },
      [&](const Solver<dim>& v) { return cells_at_final_time(v.particles(), w0, x0, moving); });
  r.eps = z.eps;
  if (c.smoothing != Smoothing::fixed) {
    const SmoothingStats& e = solver->smoothing_stats();
    r.eps_min = e.min, r.eps_mean = e.mean, r.eps_max = e.max, r.eps_clamped = e.clamped;
  }
  const auto ns = solver->neighbour_stats();
  r.mean_neighbours = ns.mean;
  r.min_neighbours = ns.min;
  r.max_neighbours = ns.max;
  r.quadrature_loss = solver->weight_stats().loss_max;
  r.w_ratio_min = solver->weight_stats().ratio_min;
  r.w_ratio_max = solver->weight_stats().ratio_max;
  r.weight_sum_initial = solver->weight_stats().sum_initial;
  r.weight_sum_final = solver->weight_stats().sum;
  if (c.boundary) {
    r.boundary_terms = solver->boundary_terms().size();
    r.equilibrium_defect = c.boundary->equilibrium_defect();
  }
  // All threads: this one's, and what the pair loops' other threads spent.
  const double workers = worker_cpu_seconds() - worker0;
  r.stepping_seconds += workers;
  r.cpu_seconds = quadrature_cpu_seconds() - cpu0 + workers;
  // The output loop is dominated by u_exact at the particles: a norm's cost.
  if (init.exact) r.norms_seconds += thread_cpu_seconds() - output0;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}


// The finite-volume baseline (lib/method/finite_volume.hpp) on the lattice's cells,
// measured as an SPH run is: particles = cell centres with w = |B_k|, u the
// cell averages; the same initial averages, norms, bounds and timings.
template <int dim>
RunResult run_fv_in(const Scene& s, const RunOptions& options, const Progress& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  // The face loops are serial; threads serve the cell quadrature only.
  const int threads = options.threads > 0 ? options.threads : omp_get_num_procs();
  quadrature_threads = threads;
  const double cpu0 = quadrature_cpu_seconds();
  RunResult r;
  r.threads = r.quadrature_threads = threads;
  r.dimension = dim;
  r.pairs = "none";
  const auto& z = s.discretization;
  const PeriodicBox<dim> box = scene_box<dim>(s);
  InitialState<dim> init = initial_state<dim>(s, r);

  const ModelFields<dim> fields = make_model_fields<dim>(s);
  FiniteVolumeConfig<dim> c;
  c.box = box;
  c.order = s.scheme_order;
  if (s.scheme_order == 2) c.limiter = slope_limiter_from_name(s.scheme_limiter);
  c.cfl = z.cfl;
  c.tau = z.tau;
  c.velocity = fields.velocity;
  c.source = fields.source;
  r.modelled.push_back(s.scheme_order == 1 ? "finite volumes, order 1 (forward Euler)"
                                           : "finite volumes, order 2 (MUSCL, " + s.scheme_limiter + " limiter, SSP-RK2)");
  r.modelled.push_back(fields.source ? "source " + s.model.source.kind : "no source term");
  r.modelled.push_back(fields.velocity->depends_on_x() ? "space-dependent flux velocity" : "constant flux velocity");
  bool walls = false;
  for (int a = 0; a < dim; ++a) walls = walls || !box.periodic[a];
  if (walls) c.boundary = make_boundary_data<dim>(s, init.exact);
  r.modelled.push_back(walls ? "walls: ghost cells with data " + s.boundary.data.kind : "periodic domain");
  std::unique_ptr<FiniteVolume<dim>> fv;
  try {
    fv = std::make_unique<FiniteVolume<dim>>(c, std::move(init.p), make_flux_kernel(flux_choice(s)));
  } catch (const std::invalid_argument& e) {
    throw SceneError(s.file + ": [scheme] " + e.what());
  }
  r.setup_seconds = quadrature_cpu_seconds() - cpu0;
  const auto cells_of = [](const FiniteVolume<dim>& v) -> const ParticleSet<dim>& { return v.cells(); };
  const double output0 = run_and_measure<dim>(
      r, s, options, progress, *fv, init.exact.get(), box, cells_of,
      [](const FiniteVolume<dim>& v) -> decltype(auto) { return v.step_wall_values(); }, cells_of);
  r.eps = 0.0;
  // "Neighbours": the faces of a cell (periodic images and walls included).
  r.mean_neighbours = 2.0 * dim;
  r.min_neighbours = r.max_neighbours = 2 * dim;
  r.weight_sum_initial = r.weight_sum_final = fv->cells().total_weight();
  r.boundary_terms = fv->wall_faces();
  r.cpu_seconds = quadrature_cpu_seconds() - cpu0;
  if (init.exact) r.norms_seconds += thread_cpu_seconds() - output0;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace

RunResult run_scene(const Scene& s, const RunOptions& options, const Progress& progress) {
  if (s.scheme_method == "fv") {
    switch (s.dimension) {
      case 1: return run_fv_in<1>(s, options, progress);
      case 2: return run_fv_in<2>(s, options, progress);
      default: return run_fv_in<3>(s, options, progress);
    }
  }
  switch (s.dimension) {
    case 1: return run_in<1>(s, options, progress);
    case 2: return run_in<2>(s, options, progress);
    default: return run_in<3>(s, options, progress);
  }
}

RunResult run_scene(const Scene& s, const Progress& progress) { return run_scene(s, RunOptions{}, progress); }

std::string summary_json(const Scene& s, const RunResult& r, const std::string& command_line) {
  const auto& z = s.discretization;
  const bool fv = s.scheme_method == "fv";
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Json params;
  params["dimension"] = s.dimension;
  params["t_end"] = s.t_end;
  params["domain"] = s.domain.shape;
  params["periodic"] = s.domain.periodic;
  params["flux"] = s.model.flux.kind;
  if (!s.model.terms.empty()) {  // [[model.terms]]: each term's flux (flux is term 0's)
    std::vector<std::string> names;
    for (const auto& t : s.model.terms) names.push_back(t.flux.kind);
    params["terms"] = names;
  }
  // f itself, where the name does not say it (only polynomial scenes carry the key).
  if (auto it = s.model.flux.params.find("coefficients"); it != s.model.flux.params.end())
    params["coefficients"] = std::get<std::vector<double>>(it->second);
  params["numerical_flux"] = z.numerical_flux;
  params["kernel"] = fv ? "" : z.kernel;
  params["particles"] = z.particles;
  params["h"] = z.h;
  params["spacing"] = r.spacing;
  params["eps"] = fv ? kNaN : z.eps;
  const bool variable = !fv && z.smoothing != "fixed";
  if (variable) {
    // ε is then the nominal h (n_sph/ω_d)^{1/d}; the regime uses min_k ε_k.
    params["smoothing"] = z.smoothing;
    params["n_sph"] = *z.n_sph;
    params["smoothing_bound"] = z.smoothing_bound;
    params["smoothing_rule"] = z.smoothing_rule;
  }
  params["kappa_prime"] = fv ? kNaN : z.kappa_prime;
  params["cfl"] = z.tau > 0.0 ? kNaN : z.cfl;
  params["tau_fixed"] = z.tau > 0.0 ? z.tau : kNaN;
  params["initial"] = s.initial.kind;
  params["exact"] = s.exact ? s.exact->kind : "";
  if (fv) params["order"] = s.scheme_order, params["limiter"] = s.scheme_limiter;
  Json regime;
  regime["h_over_eps2"] = fv ? kNaN : variable ? z.h / (r.eps_min * r.eps_min) : z.h / (z.eps * z.eps);
  if (variable) regime["h_over_eps_mean2"] = z.h / (r.eps_mean * r.eps_mean);
  regime["eps_over_sqrt_tau_min"] = fv ? kNaN : z.eps / std::sqrt(r.tau_min);
  regime["kappa_prime_over_eps"] = fv ? kNaN : z.kappa_prime / z.eps;
  regime["eps_over_h"] = fv ? kNaN : z.eps / z.h;
  Json o;
  o["scene"] = s.file;
  o["scheme"] = scheme_label(s);
  o["parameters"] = params;
  o["regime"] = regime;
  o["modelled"] = r.modelled;
  o["N"] = r.particles;
  if (variable) {
    o["eps_min"] = r.eps_min;
    o["eps_mean"] = r.eps_mean;
    o["eps_max"] = r.eps_max;
    o["eps_clamped"] = r.eps_clamped;
  }
  o["mean_neighbours"] = r.mean_neighbours;
  o["min_neighbours"] = r.min_neighbours;
  o["max_neighbours"] = r.max_neighbours;
  o["steps"] = r.steps;
  o["t_final"] = r.t_end;
  o["tau_min"] = r.tau_min;
  o["tau_max"] = r.tau_max;
  o["cfl_number_max"] = r.cfl_max;
  o["wall_seconds"] = r.wall_seconds;
  o["threads"] = r.threads;
  o["quadrature_threads"] = r.quadrature_threads;
  o["pairs"] = r.pairs;
  o["cpu_seconds"] = r.cpu_seconds;
  o["setup_seconds"] = r.setup_seconds;
  o["initial_average_seconds"] = r.initial_average_seconds;
  o["stepping_seconds"] = r.stepping_seconds;
  o["norms_seconds"] = r.norms_seconds;
  o["mass_initial"] = r.mass_initial;
  o["mass_final"] = r.mass_final;
  o["mass_defect"] = r.mass_final - r.mass_initial;
  o["boundary_outflow"] = r.boundary_outflow;
  o["mass_balance_defect"] = r.mass_final - r.mass_initial + r.boundary_outflow;
  o["boundary"] = s.boundary.method;
  o["boundary_corners"] = s.domain.shape == "polygon" && s.boundary.method == "ghost" ? s.boundary.corners : "";
  o["boundary_terms"] = r.boundary_terms;
  o["equilibrium_defect"] = r.equilibrium_defect;
  o["data_min"] = r.data_lo;
  o["data_max"] = r.data_hi;
  o["u_min"] = r.u_min;
  o["u_max"] = r.u_max;
  o["max_principle_violation"] = r.max_principle_violation;
  o["max_principle_step_violation"] = r.max_principle_step_violation;
  if (std::isfinite(r.convex_step_violation)) o["convex_step_violation"] = r.convex_step_violation;
  o["admissible_bound"] = r.admissible_bound;
  o["weight_sum_initial"] = r.weight_sum_initial;
  o["weight_sum_final"] = r.weight_sum_final;
  o["quadrature_loss"] = r.quadrature_loss;
  o["w_ratio_min"] = r.w_ratio_min;
  o["w_ratio_max"] = r.w_ratio_max;
  if (r.errors) {
    Json e;
    e["L1"] = r.errors->l1;
    e["L2"] = r.errors->l2;
    e["Linf_at_particles"] = r.errors->linf;
    e["loc_distance"] = r.errors->loc_distance;
    e["L1_loc"] = r.errors->l1_loc;
    e["L1_boundary_strip"] = r.errors->l1 - r.errors->l1_loc;
    Json lp = Json::object();
    for (std::size_t i = 0; i < s.errors.p.size(); ++i) {
      char key[32];
      std::snprintf(key, sizeof key, "%g", s.errors.p[i]);
      lp[key] = r.lp_loc[i];
    }
    e["Lp_loc"] = lp;
    o["errors"] = e;
  }
  Json prov;
  add_provenance(prov, command_line);
  prov["binary"] = binary_identity();
  o["provenance"] = prov;
  return json_text(o) + "\n";
}

std::string particles_csv(const RunResult& r) {
  std::ostringstream csv;
  csv.precision(17);
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < r.dimension; ++a) csv << axes[a] << ",";
  csv << "w,u,u_exact\n";
  for (std::size_t k = 0; k < r.w.size(); ++k) {
    for (int a = 0; a < r.dimension; ++a) csv << r.x[k * r.dimension + a] << ",";
    csv << r.w[k] << "," << r.u[k] << ",";
    if (std::isfinite(r.u_exact[k])) csv << r.u_exact[k];
    csv << "\n";
  }
  return csv.str();
}

void write_run_outputs(const Scene& s, const RunResult& r, const std::string& dir, const std::string& command_line) {
  const std::filesystem::path d(dir);
  const bool existed = std::filesystem::exists(d);
  std::filesystem::create_directories(d);
  try {
    write_files_atomically({{d / "particles.csv", particles_csv(r)},
                            {d / "particles.vtu", vtu_particles(r, "sphconv " + s.file + ", t = " + std::to_string(r.t_end))},
                            {d / "summary.json", summary_json(s, r, command_line)}});
  } catch (...) {
    std::error_code ec;
    if (!existed) std::filesystem::remove(d, ec);  // only if still empty
    throw;
  }
}

}  // namespace sphconv
