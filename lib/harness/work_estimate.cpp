#include "lib/harness/work_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/kernel.hpp"
#include "lib/harness/model_fields.hpp"
#include "lib/harness/run.hpp"
#include "reference/catalogue.hpp"

namespace sphconv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ∫_{R^d} |∇ζ| = σ_d |S^{d−1}| ∫_0^1 |w'(q)| q^{d−1} dq (midpoint rule; an
// estimate needs no more).  Σ_l Γ_kl ≈ 2 ∫|∇ζ^ε| = (2/ε) this.
double gradient_integral(KernelKind kind, int dim) {
  const double sphere = dim == 1 ? 2.0 : dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
  constexpr int n = 400;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double q = (i + 0.5) / n;
    s += std::abs(kernel_profile_derivative(kind, dim, q)) * std::pow(q, dim - 1) / n;
  }
  return kernel_normalisation(kind, dim) * sphere * s;
}

// The domain's bounding box, its volume and boundary length (area in 3D).
struct Extent {
  double lo[3]{}, hi[3]{};
  double volume = 0.0, boundary = 0.0;
  std::size_t edges = 0;  // polygon vertices
};

Extent extent_of(const Scene& s) {
  Extent e;
  const int d = s.dimension;
  const auto& dom = s.domain;
  if (dom.shape == "ball") {
    for (int a = 0; a < 3; ++a) e.lo[a] = dom.center[a] - dom.radius, e.hi[a] = dom.center[a] + dom.radius;
    e.volume = 4.0 / 3.0 * std::numbers::pi * dom.radius * dom.radius * dom.radius;
    e.boundary = 4.0 * std::numbers::pi * dom.radius * dom.radius;
  } else if (dom.shape == "disc") {
    for (int a = 0; a < 2; ++a) e.lo[a] = dom.center[a] - dom.radius, e.hi[a] = dom.center[a] + dom.radius;
    e.volume = std::numbers::pi * dom.radius * dom.radius;
    e.boundary = 2.0 * std::numbers::pi * dom.radius;
  } else if (dom.shape == "polygon") {
    const auto& v = dom.vertices;
    e.edges = v.size();
    for (int a = 0; a < 2; ++a) e.lo[a] = e.hi[a] = v[0][a];
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto &p = v[i], &q = v[(i + 1) % v.size()];
      for (int a = 0; a < 2; ++a) e.lo[a] = std::min(e.lo[a], p[a]), e.hi[a] = std::max(e.hi[a], p[a]);
      e.volume += 0.5 * (p[0] * q[1] - q[0] * p[1]);
      e.boundary += std::hypot(q[0] - p[0], q[1] - p[1]);
    }
  } else {
    e.volume = 1.0;
    for (int a = 0; a < d; ++a) {
      e.lo[a] = dom.lo[a], e.hi[a] = dom.hi[a];
      e.volume *= dom.hi[a] - dom.lo[a];
    }
    for (int a = 0; a < d; ++a) e.boundary += d == 1 ? 2.0 : 2.0 * e.volume / (dom.hi[a] - dom.lo[a]);
  }
  return e;
}

// Breaks per cell along each axis, counted on the line through the box's
// centre (whole_line) or on the one cell there; ∞ if the field has more
// than its budget (a square wave of period 1e-9 on [0, 1] has 2e9).  The
// data's profiles have that budget (reference/profile.hpp); an exact
// solution is probed on one cell only, so that its own break list stays
// short whatever it holds.
template <int dim>
double pieces_per_cell(const reference::Field<dim>& f, const Extent& e, double h, double t, bool whole_line) {
  reference::Point<dim> c;
  for (int a = 0; a < dim; ++a) c[a] = 0.5 * (e.lo[a] + e.hi[a]);
  double pieces = 1.0;
  for (int a = 0; a < dim; ++a) {
    const double lo = whole_line ? e.lo[a] : std::max(e.lo[a], c[a] - 0.5 * h);
    const double hi = whole_line ? e.hi[a] : std::min(e.hi[a], c[a] + 0.5 * h);
    double n = 0.0;
    try {
      n = static_cast<double>(f.breaks(c, a, lo, hi, t).size());
    } catch (const std::length_error&) {
      return kInf;
    }
    pieces *= 1.0 + n / std::max(1.0, (hi - lo) / h);
  }
  return pieces;
}

// The range of the data and sup |V|, sampled at the centres of a grid of at
// most 4096 points over the bounding box (points where a field cannot be
// evaluated, outside Ω, are skipped).
// The exact solution, if any, is sampled at t = 0 and t_end too: data that
// enter through the boundary (an injection) are in it, not in u0.
template <int dim>
void sample_data(const Scene& s, const Extent& e, const reference::Field<dim>& u0, const reference::Field<dim>* exact,
                 const VectorField<dim>& v, double& lo, double& hi, double& vmax) {
  const int n = dim == 1 ? 4096 : dim == 2 ? 64 : 16;
  lo = kInf, hi = -kInf, vmax = 0.0;
  // Thousands of evaluations at t_end follow: a Lax–Oleinik solution then
  // searches each foot in its grid's bracket, not the whole range (in 1D
  // the whole-range searches were a third of a small run's CPU time).  Only
  // a saving: a field that cannot build its tables (data with more periods
  // than its budget) is sampled without them, its errors caught below.
  // The narrower searches can move a value by round-off, so the estimate's
  // τ and steps by as much (they set only the limits and the order of a
  // sweep's points; a run's τ is the solver's).
  if (exact) {
    try {
      exact->prepare(s.t_end);
    } catch (const std::exception&) {
    }
  }
  for (int i = 0; i < std::pow(n, dim); ++i) {
    reference::Point<dim> x;
    Vec<dim> y;
    for (int a = 0, r = i; a < dim; ++a, r /= n) x[a] = y[a] = e.lo[a] + (e.hi[a] - e.lo[a]) * (r % n + 0.5) / n;
    try {
      vmax = std::max(vmax, v(y, 0.0).norm());
      for (double u : {u0(x, 0.0), exact ? (*exact)(x, s.t_end) : u0(x, 0.0)}) lo = std::min(lo, u), hi = std::max(hi, u);
    } catch (const std::exception&) {
    }
  }
  for (const char* k : {"value", "b_left", "b_right"})
    if (auto it = s.boundary.data.params.find(k); it != s.boundary.data.params.end())
      if (const double* b = std::get_if<double>(&it->second)) lo = std::min(lo, *b), hi = std::max(hi, *b);
  if (!(lo <= hi)) lo = hi = 0.0;
}

// The sizes: N, the neighbours and the pairs, with the ghosts and the
// lattice cells they are counted from.
struct Sizes {
  WorkEstimate w;
  double ghosts = 0.0, box_cells = 1.0;
};

Sizes sizes_of(const Scene& s, const Extent& e) {
  Sizes r;
  WorkEstimate& w = r.w;
  const int dim = s.dimension;
  const auto& z = s.discretization;
  const double h = z.h, cell = std::pow(h, dim);
  // Lattice cells: the box's exactly as make_lattice rounds them (in double:
  // no overflow), the others by volume.
  for (int a = 0; a < dim; ++a) r.box_cells *= std::max(1.0, std::round((e.hi[a] - e.lo[a]) / h));
  w.particles = s.domain.shape == "interval" || s.domain.shape == "box" ? r.box_cells : std::max(1.0, e.volume / cell);
  const bool fv = s.scheme_method == "fv";
  // The finite-volume scheme: 2d faces a cell (each shared by two), one flux each.
  w.neighbours = fv ? 2.0 * dim : unit_ball_volume(dim) * std::pow(z.eps / h, dim);
  // Ghosts add the layer of width ε along the boundary.
  r.ghosts = s.boundary.method == "ghost" ? e.boundary * z.eps / cell : 0.0;
  w.pairs = fv ? 0.0 : 0.5 * (w.particles + r.ghosts) * w.neighbours;  // fv stores no pairs
  return r;
}

template <int dim>
WorkEstimate estimate_in(const Scene& s) {
  const auto& z = s.discretization;
  const Extent e = extent_of(s);
  const double h = z.h;
  const auto [sizes, ghosts, box_cells] = sizes_of(s, e);
  WorkEstimate w = sizes;
  const bool fv = s.scheme_method == "fv";

  const std::unique_ptr<reference::Field<dim>> exact =
      s.exact ? reference::make_exact<dim>(*s.exact, problem_of(s)) : nullptr;
  const std::unique_ptr<reference::Field<dim>> u0 =
      s.initial.kind == "exact" ? reference::make_exact<dim>(*s.exact, problem_of(s)) : reference::make_initial<dim>(s.initial);
  const ModelFields<dim> fields = make_model_fields<dim>(s);
  if (z.tau > 0.0) {
    w.tau = z.tau;
  } else {
    double lo, hi, vmax;
    sample_data<dim>(s, e, *u0, exact.get(), *fields.velocity, lo, hi, vmax);
    const double df = make_flux_kernel(flux_choice(s))->max_abs_df(lo, hi);
    w.max_speed = vmax, w.max_df = df;
    // fv: the bound of lib/method/finite_volume.hpp with C ≈ sup|V| sup|f'| on d
    // faces a cell (upwind), halved at order 2.
    const double rate = fv ? (s.scheme_order == 2 ? 2.0 : 1.0) * dim * vmax * df / h
                           : 2.0 * gradient_integral(kernel_from_name(z.kernel), dim) / z.eps * vmax * df;
    w.tau = rate > 0.0 ? z.cfl / rate : s.t_end;
  }
  w.steps = std::max(1.0, std::ceil(s.t_end / w.tau));
  w.pair_work = (w.particles + ghosts) * w.neighbours * w.steps * (fields.advection || s.scheme_order == 2 ? 2.0 : 1.0);

  // Quadrature: the initial values, and the error norms at t_end (several
  // integrals a cell).  One piece of one cell, for one field, costs about
  // kPieceCost · 2^(d−1) pair evaluations (fitted over the studies' points
  // whose time is mostly quadrature: 7e-9 s and 6e-10 s per unit of
  // 84 × 300 resp. 1764 × 300 against 2.5 ns per pair evaluation); a point
  // of a polygon's cell tests every edge of the m-gon (fitted on a
  // 1000-gon: about m/30 pieces more; 50 s at h = 0.01).
  constexpr double kPieceCost = 7e4;
  const double piece = kPieceCost * std::pow(2.0, dim - 1);
  double pieces = pieces_per_cell<dim>(*u0, e, h, 0.0, s.initial.kind != "exact");
  if (exact && std::isfinite(pieces) && w.steps <= s.limits.max_steps)  // else refused already
    pieces += pieces_per_cell<dim>(*exact, e, h, s.t_end, false);
  const double m = static_cast<double>(e.edges);
  w.quadrature_work = w.particles * pieces * piece * (1.0 + m / 30.0);
  w.setup_work = box_cells * m;  // polygons: Sutherland–Hodgman, every cell by every edge
  return w;
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

}  // namespace

WorkEstimate estimate_size(const Scene& s) { return sizes_of(s, extent_of(s)).w; }

WorkEstimate estimate_work(const Scene& s) {
  switch (s.dimension) {
    case 1: return estimate_in<1>(s);
    case 2: return estimate_in<2>(s);
    default: return estimate_in<3>(s);
  }
}

PairStorage pair_storage_of(const Scene& s, const WorkEstimate& w) {
  // A variable smoothing length builds its pair coefficients with stored pairs.
  if (s.discretization.smoothing != "fixed" && s.discretization.pairs == "auto") return PairStorage::stored;
  // A lattice of a periodic box: one stencil, nothing per pair (lattice_stencil.hpp).
  if (s.discretization.pairs == "auto" && lattice_pairs_refusal(s).empty()) return PairStorage::lattice;
  return choose_pair_storage(s.discretization.pairs, w.pairs, s.dimension, s.boundary.method != "none",
                             s.model.advection.kind != "none", s.limits.max_pair_memory);
}

void check_work(const Scene& s) {
  const WorkEstimate w = estimate_work(s);
  const auto& lim = s.limits;
  const std::string sizes = "N ≈ " + number(w.particles) + " particles, " + number(w.neighbours) + " neighbours each";
  const bool fixed_tau = s.discretization.tau > 0.0;
  // !(x <= limit): NaN and ∞ are refused too.
  if (!(w.particles <= lim.max_particles))
    throw SceneError(scene_key_error(s, "discretization", "h",
                                     "at most [limits] max_particles = " + number(lim.max_particles) + " particles; " +
                                         sizes + " (raise the limit with --set limits.max_particles=N if the memory is there)"));
  if (pair_storage_of(s, w) == PairStorage::stored && !(w.pairs <= lim.max_pairs))
    throw SceneError(scene_key_error(s, "discretization", "h",
                                     "at most [limits] max_pairs = " + number(lim.max_pairs) + " stored pairs; " + sizes +
                                         " give " + number(w.pairs) +
                                         " (raise the limit with --set limits.max_pairs=P if the memory is there)"));
  if (!(w.steps <= lim.max_steps))
    throw SceneError(scene_key_error(
        s, fixed_tau ? "discretization" : "", fixed_tau ? "tau" : "t_end",
        "at most [limits] max_steps = " + number(lim.max_steps) + " time steps; estimated " + number(w.steps) +
            " (t_end = " + number(s.t_end) + ", τ ≈ " + number(w.tau) +
            (fixed_tau ? " fixed" : " from cfl = " + number(s.discretization.cfl) +
                                        (s.scheme_method == "fv" ? ", h = " + number(s.discretization.h)
                                                                 : ", ε = " + number(s.discretization.eps)) +
                                        ", sup|V| = " + number(w.max_speed) + ", sup|f'| = " + number(w.max_df)) +
            "; raise the limit with --max-steps S or [limits] max_steps)"));
  if (!(w.work() <= lim.max_work)) {
    const bool quadrature = w.quadrature_work > w.pair_work && w.quadrature_work > w.setup_work;
    const bool setup = w.setup_work > w.pair_work && w.setup_work > w.quadrature_work;
    throw SceneError(scene_key_error(
        s, quadrature ? "initial" : setup ? "domain" : "discretization", quadrature ? "kind" : setup ? "vertices" : "h",
        "at most [limits] max_work = " + number(lim.max_work) + " evaluations; estimated " + number(w.work()) + " (" +
            sizes + ", " + number(w.steps) + " steps: " + number(w.pair_work) + "; quadrature of the data's cells: " +
            (std::isfinite(w.quadrature_work) ? number(w.quadrature_work)
                                              : "∞, the data have more than 1e6 periods along a line") + (s.domain.shape == "polygon" ? "; clipping to the polygon: " + number(w.setup_work) : "") +
            "; raise the limit with --max-work W or [limits] max_work)"));
  }
}

int default_threads(const Scene& scene, int available) {
  if (available <= 1) return 1;
  return estimate_size(scene).pairs < kPairsForThreads ? 1 : available;
}

}  // namespace sphconv
