#include "lib/method/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lib/method/fault_injection.hpp"
#include "lib/method/max_product.hpp"
#include "lib/method/slab_schedule.hpp"

namespace sphconv {

namespace {
// The cells' radius: ε, or the largest ε_k of the initial particles.
template <int dim>
double cell_radius(const SolverConfig<dim>& c, const ParticleSet<dim>& particles) {
  if (c.smoothing == Smoothing::fixed) return c.eps;
  if (!(c.n_sph > 0.0)) throw std::invalid_argument("smoothing " + smoothing_name(c.smoothing) + " needs n_sph > 0");
  if (!(c.smoothing_bound >= 1.0)) throw std::invalid_argument("smoothing_bound must be >= 1");
  std::vector<double> eps;
  smoothing_lengths<dim>(c.smoothing_rule, c.box, particles.x, particles.w, c.n_sph, c.smoothing_bound, eps);
  return eps.empty() ? c.eps : *std::max_element(eps.begin(), eps.end());
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

}  // namespace

BlowUp::BlowUp(const std::string& what, long step_, std::uint32_t particle_, std::vector<double> x_, double u_,
               double time_, double bound_)
    : std::runtime_error(what), step(step_), particle(particle_), x(std::move(x_)), u(u_), time(time_), bound(bound_) {}

BlowUp::BlowUp(long step_, std::uint32_t particle_, std::vector<double> x_, double u_, double time_, double bound_)
    : BlowUp("numerical blow-up at step " + std::to_string(step_) + " (t = " + number(time_) + "): particle " +
                 std::to_string(particle_) + " has u = " + number(u_) + ", beyond the bound " + number(bound_) +
                 " (blowup_factor × the largest |u| the data, boundary values, weight ratios and source admit)",
             step_, particle_, std::move(x_), u_, time_, bound_) {}

QuadratureLost::QuadratureLost(long step_, std::uint32_t particle_, std::vector<double> x_, double u_, double time_,
                               double threshold, double sum_ratio_, double w_ratio_min_, double w_ratio_max_)
    : BlowUp("quadrature lost at step " + std::to_string(step_) + " (t = " + number(time_) +
                 "): the particle weights sum to " + number(sum_ratio_) + " × their initial sum |Ω| (tolerance " +
                 number(threshold) + "); w(t)/w(0) in [" + number(w_ratio_min_) + ", " + number(w_ratio_max_) +
                 "], smallest at particle " + std::to_string(particle_) + " (u = " + number(u_) + ")",
             step_, particle_, std::move(x_), u_, time_, threshold),
      sum_ratio(sum_ratio_),
      w_ratio_min(w_ratio_min_),
      w_ratio_max(w_ratio_max_) {}

template <int dim>
Solver<dim>::Solver(SolverConfig<dim> config, ParticleSet<dim> particles, std::unique_ptr<FluxKernel> flux)
    : config_(std::move(config)),
      particles_(std::move(particles)),
      flux_(std::move(flux)),
      kernel_(config_.kernel, config_.eps),
      cells_(config_.box, cell_radius(config_, particles_)),
      t_(config_.t0) {
  if (!config_.velocity) throw std::invalid_argument("solver: the flux velocity V is required");
  if (config_.terms.size() != (flux_->terms() == 1 ? 0 : flux_->terms()))
    throw std::invalid_argument("solver: " + std::to_string(config_.terms.size()) +
                                " term velocities for a flux of " + std::to_string(flux_->terms()) + " terms");
  for (const auto& v : config_.terms) {
    if (!v) throw std::invalid_argument("solver: a term velocity V_j is required");
    term_fields_.push_back(v.get());
  }
  if (!term_fields_.empty() && !stored())
    throw std::invalid_argument("several flux terms need stored pairs (pairs = \"stored\")");
  if (!(config_.tau > 0.0) && !(config_.cfl > 0.0))
    throw std::invalid_argument("solver: cfl must be > 0 (or tau given)");
  if (!stored() && config_.boundary)
    throw std::invalid_argument("pairs on the fly do not support a boundary model yet (use stored pairs)");
  if (variable() && !stored())
    throw std::invalid_argument("smoothing " + smoothing_name(config_.smoothing) +
                                " needs stored pairs (its pair coefficients are built with the pairs)");
  if (variable() && config_.boundary)
    throw std::invalid_argument("smoothing " + smoothing_name(config_.smoothing) +
                                " does not support a boundary model yet (θ_k and the ghosts assume one ε)");
  if (lattice()) {
    // (lattice_stencil.hpp) One geometry for every pair: only what keeps it one.
    const auto refuse = [](const std::string& why) {
      throw std::invalid_argument("pairs = \"lattice\" needs " + why);
    };
    if (config_.boundary) refuse("no boundary model (a box periodic on every axis)");
    if (config_.advection) refuse("particles that do not move (no [model] advection)");
    if (!term_fields_.empty()) refuse("one flux term");
    if (variable()) refuse("a fixed smoothing length");
    if (config_.velocity->depends_on_x()) refuse("a flux velocity that does not depend on x");
  }
  bool periodic_last = config_.box.periodic[dim - 1];
  passes_ = slab_passes(cells_.slabs(), periodic_last);
  keep_geometry_ = velocity_depends_on_t() || config_.advection;
  // Cell order: neighbours in memory are neighbours in space.  On a
  // lattice: its row-major order, which the stencil's loop needs.
  if (lattice()) {
    std::vector<long> sites;
    const std::vector<std::uint32_t> order = lattice_order<dim>(config_.box, particles_.x, sites);
    if (order.empty())
      throw std::invalid_argument("pairs = \"lattice\" needs the particles on a lattice of a box periodic on "
                                  "every axis (one particle per site)");
    particles_.permute(order);
    stencil_.n = sites;
  } else {
    particles_.permute(cells_.cell_order(particles_.x));
  }
  const auto [lo, hi] = std::minmax_element(particles_.u.begin(), particles_.u.end());
  data_lo_ = particles_.size() ? *lo : 0.0;
  data_hi_ = particles_.size() ? *hi : 0.0;
  const std::size_t n = particles_.size();
  mass_rate_.resize(n);
  c_max_.resize(n);
  gamma_.resize(n);
  w_old_.resize(n);
  w_initial_ = particles_.w;
  rebuild_geometry();
  // (75 i) with boundary data: the bounds are min/max of u⁰ and of b.
  if (!one_sided_.b.empty()) {
    const auto [blo, bhi] = std::minmax_element(one_sided_.b.begin(), one_sided_.b.end());
    data_lo_ = std::min(data_lo_, *blo);
    data_hi_ = std::max(data_hi_, *bhi);
    update_directions(t_);  // the Lax–Friedrichs viscosity over the widened interval
  }
  bound_ = std::max(std::abs(data_lo_), std::abs(data_hi_));
  for (double w : particles_.w) weights_.sum_initial += w;
  weights_.sum = weights_.sum_initial;
}

template <int dim>
void Solver<dim>::rebuild_geometry() {
  if (steps_ > 0) {
    // Moving particles drift out of cell order: restore it (O(N)), so that
    // the pair loops keep neighbours close in memory.
    const std::vector<std::uint32_t> order = cells_.cell_order(particles_.x);
    bool identity = true;
    for (std::size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == k;
    if (!identity) {
      particles_.permute(order);
      std::vector<double> w0(w_initial_.size());
      for (std::size_t k = 0; k < order.size(); ++k) w0[k] = w_initial_[order[k]];
      w_initial_.swap(w0);
    }
  }
  if (lattice()) {
    stencil_ = build_lattice_stencil<dim>(config_.box, stencil_.n, kernel_, (*config_.velocity)(Vec<dim>::Zero(), t_));
    // (54): Σ_l Γ_kl = Σ_o 2 w_l |A|, fixed (the particles do not move).
    const long m = stencil_.n.back();
    const double* w = particles_.w.data();
    std::fill(gamma_.begin(), gamma_.end(), 0.0);
    for (long row = 0; row < static_cast<long>(particles_.size()) / m; ++row) {
      double* g = gamma_.data() + row * m;
      for_each_stencil_run(stencil_, row, [&](std::size_t p, long j0, long j1, long shift) {
        for (long j = j0; j < j1; ++j) g[j] += w[shift + j] * stencil_.coef[p];
      });
    }
    update_directions(t_);
    return;
  }
  if (!stored()) {
    // After the first step the points were just sorted by cell_order above:
    // they are binned from that sort.
    if (steps_ > 0) cells_.bin_in_cell_order(particles_.x);
    else cells_.bin(particles_.x);
    update_directions(t_);
    return;
  }
  if (variable()) {
    update_smoothing_lengths();
    build_pair_geometry(cells_, kernel_.kind(), config_.smoothing, eps_, particles_.x, geometry_);
  } else {
    build_pair_geometry(cells_, kernel_, particles_.x, geometry_);
  }
  const std::size_t np = geometry_.size();
  terms_.k.assign(geometry_.list.k.begin(), geometry_.list.k.end());
  terms_.l.assign(geometry_.list.l.begin(), geometry_.list.l.end());
  terms_.slab_start = geometry_.list.slab_start;
  terms_.passes = passes_;
  terms_.coef.resize(np);
  terms_.s.resize(np * std::max<std::size_t>(1, term_fields_.size()));  // J directions per pair
  // (35) with χ^κ ≡ 1 unless the boundary model cuts pairs off: coef = 2 χ_kl |A_kl|.
  for (std::size_t p = 0; p < np; ++p) terms_.coef[p] = 2.0 * geometry_.abs_a[p];
  if (config_.boundary) config_.boundary->build(particles_, geometry_, terms_, one_sided_);
  // (54): Σ_l Γ_kl = Σ_l 2 w_l χ_kl |A_kl|, plus θ_k (forces) or the ghost Γ_kl.
  std::fill(gamma_.begin(), gamma_.end(), 0.0);
  add_cfl_sums(terms_, particles_.w.data(), gamma_.data());
  for (std::size_t i = 0; i < one_sided_.size(); ++i) gamma_[one_sided_.k[i]] += one_sided_.coef[i];
  update_directions(t_);
  if (!keep_geometry_) geometry_ = PairGeometry<dim>{};  // the terms are all the loop needs
}

template <int dim>
void Solver<dim>::update_smoothing_lengths() {
  // ε_k from the current positions and weights (moved: (37)/(38)); the cells must be
  // at least max_k ε_k wide, so that every pair within its support is found.
  eps_stats_.clamped += static_cast<long>(sphconv::smoothing_lengths<dim>(
      config_.smoothing_rule, config_.box, particles_.x, particles_.w, config_.n_sph, config_.smoothing_bound, eps_));
  if (eps_.empty()) return;
  const auto [lo, hi] = std::minmax_element(eps_.begin(), eps_.end());
  double sum = 0.0;
  for (double e : eps_) sum += e;
  eps_stats_.mean = sum / static_cast<double>(eps_.size());
  const bool first = eps_stats_.max == 0.0;
  eps_stats_.min = first ? *lo : std::min(eps_stats_.min, *lo);
  eps_stats_.max = std::max(eps_stats_.max, *hi);
  if (*hi != cells_.radius()) {
    cells_ = CellList<dim>(config_.box, *hi);
    passes_ = slab_passes(cells_.slabs(), config_.box.periodic[dim - 1]);
  }
}

namespace {
// max |V(x_kl, t)·n_kl| over the pairs, found on the fly.
template <int dim>
struct DirectionMax {
  const PeriodicBox<dim>& box;
  const std::vector<Vec<dim>>& x;
  const VectorField<dim>& V;
  double t;
  double s_max = 0.0;
  void begin_row(std::uint32_t) {}
  void end_row(std::uint32_t) {}
  void pair(std::uint32_t k, std::uint32_t, const Vec<dim>& d, double d2) {
    const Vec<dim> n = pair_direction(d, std::sqrt(d2));
    s_max = std::max(s_max, std::abs(V(box.wrap(x[k] + 0.5 * d), t).dot(n)));
  }
};

// Neighbour counts on the fly.
template <int dim>
struct CountNeighbours {
  std::vector<long>& count;
  void begin_row(std::uint32_t) {}
  void end_row(std::uint32_t) {}
  void pair(std::uint32_t k, std::uint32_t l, const Vec<dim>&, double) { ++count[k], ++count[l]; }
};
}  // namespace

template <int dim>
OnTheFlyPairs<dim> Solver<dim>::on_the_fly_pairs(double t) const {
  return {&cells_, &particles_.x, &kernel_, config_.velocity.get(), t, passes_};
}

template <int dim>
bool Solver<dim>::velocity_depends_on_t() const {
  bool any = config_.velocity->depends_on_t();
  for (const auto* V : term_fields_) any = any || V->depends_on_t();
  return any;
}

template <int dim>
void Solver<dim>::update_boundary(double t) {
  if (term_fields_.empty()) return config_.boundary->update(*config_.velocity, t, one_sided_);
  // The boundary model writes one s per one-sided term: once per V_j, gathered
  // into the stride-J layout of the terms kernel.
  const std::size_t J = term_fields_.size(), n = one_sided_.size();
  std::vector<double> s(n * J);
  for (std::size_t j = 0; j < J; ++j) {
    one_sided_.s.resize(n);
    config_.boundary->update(*term_fields_[j], t, one_sided_);
    for (std::size_t i = 0; i < n; ++i) s[i * J + j] = one_sided_.s[i];
  }
  one_sided_.s = std::move(s);
}

template <int dim>
void Solver<dim>::update_term_directions(double t) {
  // (29) per term: s_j = V_j(x_kl, t)·n_kl, J of them per pair.  Global
  // Lax–Friedrichs: α = max over pairs and one-sided terms of Σ_j |s_j| m_j,
  // m_j = sup_{[data]} |f_j'| — a bound of sup |φ'| = sup |Σ_j s_j f_j'|
  // (equal to it when the f_j' are proportional, as for F = (f, f)).
  const std::size_t J = term_fields_.size();
  std::vector<double> m(J);
  for (std::size_t j = 0; j < J; ++j) m[j] = flux_->term_max_abs_df(j, data_lo_, data_hi_);
  double alpha = 0.0;
  const auto speed = [&](const double* s) {
    double a = 0.0;
    for (std::size_t j = 0; j < J; ++j) a += std::abs(s[j]) * m[j];
    alpha = std::max(alpha, a);
  };
  if (geometry_.size() == terms_.size())
    for (std::size_t p = 0; p < geometry_.size(); ++p) {
      for (std::size_t j = 0; j < J; ++j)
        terms_.s[p * J + j] = (*term_fields_[j])(geometry_.mid[p], t).dot(geometry_.n[p]);
      speed(&terms_.s[p * J]);
    }
  if (config_.boundary) {
    update_boundary(t);
    for (std::size_t i = 0; i < one_sided_.size(); ++i) speed(&one_sided_.s[i * J]);
  }
  flux_->set_global_viscosity(alpha);
}

template <int dim>
void Solver<dim>::update_directions(double t) {
  if (!term_fields_.empty()) return update_term_directions(t);
  const VectorField<dim>& V = *config_.velocity;
  if (lattice()) {
    update_lattice_directions(stencil_, V(Vec<dim>::Zero(), t));
    pair_s_max_ = 0.0;
    for (double s : stencil_.s) pair_s_max_ = std::max(pair_s_max_, std::abs(s));
  } else if (stored() && geometry_.size() == terms_.size()) {
    pair_s_max_ = 0.0;
    for (std::size_t p = 0; p < geometry_.size(); ++p) {
      // (29): the flux of a pair is evaluated at its midpoint x_kl.
      terms_.s[p] = V(geometry_.mid[p], t).dot(geometry_.n[p]);
      pair_s_max_ = std::max(pair_s_max_, std::abs(terms_.s[p]));
    }
  } else if (!stored() && flux_->needs_global_viscosity()) {
    DirectionMax<dim> m{config_.box, particles_.x, V, t};
    for (long j = 0; j < cells_.slabs(); ++j) cells_.for_each_pair_in_slab(j, particles_.x, m);
    pair_s_max_ = m.s_max;
  }
  double s_max = pair_s_max_;
  if (config_.boundary) {
    config_.boundary->update(V, t, one_sided_);
    for (double s : one_sided_.s) s_max = std::max(s_max, std::abs(s));
  }
  // Global Lax–Friedrichs: α = sup_n |V·n| sup_{[data]} |f'|.
  flux_->set_global_viscosity(s_max * flux_->max_abs_df(data_lo_, data_hi_));
}

template <int dim>
void Solver<dim>::move_particles(double t, double tau) {
  // (37)/(38) by classical RK4 for (x, log w): dx/dt = a, d(log w)/dt = div a.
  // The flux CFL bound does not see a (with F = 0 it is infinite), so each
  // particle takes as many RK4 substeps as keep its motion per substep below
  // ε/20: the flow is then integrated to ~(ε/20)^4 per substep.
  // Each particle's motion is its own: they move on the threads of the run
  // (in blocks, as the lattice rows do), bitwise as on one.
  const VectorField<dim>& a = *config_.advection;
  const double max_move = 0.05 * config_.eps;
  if (!a.depends_on_x() && !a.depends_on_t()) {
    // A translation: the stages are all a(x, t) and div a, so the substeps'
    // increments are computed once, by the same expressions as below (the
    // same bits), not with eight calls of the field per particle and substep.
    const Vec<dim> k1 = a(Vec<dim>::Zero(), t);
    const double d1 = a.divergence(Vec<dim>::Zero(), t);
    const int substeps = std::max(1, static_cast<int>(std::ceil(tau * k1.norm() / max_move)));
    const double dt = tau / substeps;
    const Vec<dim> dx = dt / 6.0 * (k1 + 2.0 * k1 + 2.0 * k1 + k1);
    const double dlog_w = dt / 6.0 * (d1 + 2.0 * d1 + 2.0 * d1 + d1);
    // Divergence-free (every translation): log w stays 0 and w_k *= e^0 = 1
    // changes no bit, so the exp per particle is left out.
    const bool volume_preserving = dlog_w == 0.0;
    parallel_blocks(static_cast<long>(particles_.size()), [&](long kk) {
      const auto k = static_cast<std::size_t>(kk);
      Vec<dim> x = particles_.x[k];
      double log_w = 0.0;
      for (int i = 0; i < substeps; ++i) x += dx, log_w += dlog_w;
      for (int i = 0; i < dim; ++i) particles_.x[k][i] = config_.box.wrap_coordinate(i, x[i]);
      if (!volume_preserving) particles_.w[k] *= std::exp(log_w);
    });
    return;
  }
  parallel_blocks(static_cast<long>(particles_.size()), [&](long kk) {
    const auto k = static_cast<std::size_t>(kk);
    Vec<dim> x = particles_.x[k];
    const int substeps = std::max(1, static_cast<int>(std::ceil(tau * a(x, t).norm() / max_move)));
    const double dt = tau / substeps;
    double log_w = 0.0, s = t;
    for (int i = 0; i < substeps; ++i, s += dt) {
      const Vec<dim> k1 = a(x, s);
      const double d1 = a.divergence(x, s);
      const Vec<dim> x1 = x + 0.5 * dt * k1;
      const Vec<dim> k2 = a(x1, s + 0.5 * dt);
      const double d2 = a.divergence(x1, s + 0.5 * dt);
      const Vec<dim> x2 = x + 0.5 * dt * k2;
      const Vec<dim> k3 = a(x2, s + 0.5 * dt);
      const double d3 = a.divergence(x2, s + 0.5 * dt);
      const Vec<dim> x3 = x + dt * k3;
      const Vec<dim> k4 = a(x3, s + dt);
      const double d4 = a.divergence(x3, s + dt);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      log_w += dt / 6.0 * (d1 + 2.0 * d2 + 2.0 * d3 + d4);
    }
    particles_.x[k] = config_.box.wrap(x);
    particles_.w[k] *= std::exp(log_w);
  });
}

template <int dim>
StepReport Solver<dim>::step(double t_max) {
  const std::size_t n = particles_.size();
  auto& u = particles_.u;
  const auto& w = particles_.w;
  if (steps_ > 0) {
    if (velocity_depends_on_t()) update_directions(t_);
    else if (config_.boundary) update_boundary(t_);  // b(x̄, t)
  }

  // The local CFL bound of (46)/(54), max_k Γ_k c_max[k]: the lattice's
  // loop takes it on its threads with its rows (and zeroes its own sums).
  double bound = 0.0;
  if (lattice()) {
    bound = flux_->pairs(stencil_, w.data(), u.data(), gamma_.data(), mass_rate_.data(), c_max_.data());
  } else {
    std::fill(mass_rate_.begin(), mass_rate_.end(), 0.0);
    std::fill(c_max_.begin(), c_max_.end(), 0.0);
    if (stored()) {
      flux_->pairs(terms_, w.data(), u.data(), mass_rate_.data(), c_max_.data());
    } else {
      std::fill(gamma_.begin(), gamma_.end(), 0.0);  // (54), summed by the same loop
      flux_->pairs(on_the_fly_pairs(t_), w.data(), u.data(), mass_rate_.data(), c_max_.data(), gamma_.data());
    }
  }
  const double boundary_rate =
      one_sided_.size() ? flux_->one_sided(one_sided_, w.data(), u.data(), mass_rate_.data(), c_max_.data()) : 0.0;
  if (!lattice() || one_sided_.size()) bound = max_product(gamma_.data(), c_max_.data(), n);
  StepReport report;
  report.tau = config_.tau > 0.0 ? config_.tau
               : bound > 0.0     ? config_.cfl / bound
                                 : std::numeric_limits<double>::infinity();
  if (t_max - t_ < report.tau && !fault_injection::injected(fault_injection::Fault::last_step_not_cut)) {
    report.tau = t_max - t_;
    report.clipped = true;
  }
  report.cfl_number = report.tau * bound;
  const double tau = report.tau;
  report.boundary_outflow = tau * boundary_rate;

  // The admissible bound M^{n+1} (header: admissible_bound()).  Under the CFL
  // condition (46), (57)/(58) make ũ_k a convex combination of u^n and b^n
  // plus τ S(u_k^n), and (36 iii) scales it by w_k^n/w_k^{n+1}; so
  //   max_k |u_k^{n+1}| ≤ M^{n+1} = (max(M^n, |b^n|) + τ sup_{|u| ≤ M, k} |S(u, x_k, t^n)|)
  //                                  × max_k w_k^n/w_k^{n+1},
  // with M^0 = max |u⁰, b⁰|.  The sources are affine in u with a constant
  // slope (lib/method/source.hpp): sup_{|u| ≤ M} |S| = |S(u_k) − slope u_k| + |slope| M
  // from the evaluation the step makes anyway; a compressive flux velocity
  // adds its term below.  Without a source, advection or div V, M is
  // max(|data_lo|, |data_hi|) of (75 i).
  for (double b : one_sided_.b) bound_ = std::max(bound_, std::abs(b));
  double growth = 0.0;

  // (36 ii): ũ_k = u_k − τ (1/w_k) Σ_l w_k w_l 2χ|A| g + τ S(u_k^n, x_k^n, t^n).
  if (config_.source) {
    const Source<dim>& S = *config_.source;
    const double slope = S.slope();
    for (std::size_t k = 0; k < n; ++k) {
      const double s_k = S(u[k], particles_.x[k], t_);
      mass_rate_[k] -= w[k] * s_k;
      growth = std::max(growth, std::abs(s_k - slope * u[k]) + std::abs(slope) * bound_);
    }
  }
  // A flux velocity with div V ≠ 0 acts as a source: u_t + V·∇f(u) =
  // −(div V) f(u), so u may grow by τ sup_k |div V(x_k)| sup_{|u| ≤ M} |f(u)|
  // a step (the exact solution of a compressive V = −(x − c) grows as e^{d t}),
  // with sup |f| ≤ |f(0)| + M sup_{|u| ≤ M} |f'|.  (Several terms: not added;
  // their fields are constant, rotating or the user's risk.)
  if (term_fields_.empty() && config_.velocity->depends_on_x()) {
    if (max_div_velocity_ < 0.0 || config_.advection || config_.velocity->depends_on_t()) {
      max_div_velocity_ = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        max_div_velocity_ = std::max(max_div_velocity_, std::abs(config_.velocity->divergence(particles_.x[k], t_)));
    }
    const double div = max_div_velocity_;
    if (div > 0.0)
      growth += div * (std::abs(flux_->physical(1.0, 0.0)) + bound_ * flux_->max_abs_df(-bound_, bound_));
  }
  bound_ += tau * growth;
  // The update, and without advection (the bound is then final) the
  // blow-up check's test in the same pass, block by block on the threads.
  double limit = config_.blowup_factor * bound_;
  constexpr long block = 4096;
  const bool check_now = !config_.advection;
  bool beyond = parallel_blocks_any((static_cast<long>(n) + block - 1) / block, [&](long b) {
    const std::size_t k0 = static_cast<std::size_t>(b * block), k1 = std::min(n, k0 + block);
    for (std::size_t k = k0; k < k1; ++k) u[k] -= tau * mass_rate_[k] / w[k];
    return check_now && any_beyond(u.data() + k0, k1 - k0, limit);
  });
  if (config_.advection) {
    const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
    if (lo != u.end()) report.convex_lo = *lo, report.convex_hi = *hi;
    std::copy(w.begin(), w.end(), w_old_.begin());
    move_particles(t_, tau);
    // (36 iii): u^{n+1} = ũ^{n+1} w^n / w^{n+1}.
    double compression = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double ratio = w_old_[k] / w[k];
      u[k] *= ratio;
      compression = std::max(compression, ratio);
    }
    bound_ *= compression;
    limit = config_.blowup_factor * bound_;
    beyond = any_beyond(u.data(), n, limit);
  }
  t_ += tau;
  ++steps_;
  if (beyond)
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(u[k]) || std::abs(u[k]) > limit) {
        const Vec<dim>& xk = particles_.x[k];
        throw BlowUp(steps_, particles_.id[k], std::vector<double>(xk.data(), xk.data() + dim), u[k], t_, limit);
      }
  if (config_.advection) check_quadrature();
  if (config_.advection || config_.rebuild_every_step) rebuild_geometry();
  return report;
}

template <int dim>
void Solver<dim>::check_quadrature() {
  // Σ_k w_k(t) is the particle quadrature of |Ω| (the error norms and the
  // cells of the final time rest on it); the exact flow keeps ∫ J = |Ω|, so a
  // drift is the particles no longer sampling the flow map (all of them
  // swept into a contracting region while the expanding one is left empty).
  const auto& w = particles_.w;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  std::size_t most_compressed = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    sum += w[k];
    const double r = w[k] / w_initial_[k];
    if (r < lo) lo = r, most_compressed = k;
    hi = std::max(hi, r);
  }
  weights_.sum = sum;
  const double ratio = weights_.sum_initial > 0.0 ? sum / weights_.sum_initial : 1.0;
  weights_.loss_max = std::max(weights_.loss_max, std::abs(ratio - 1.0));
  if (!w.empty()) weights_.ratio_min = std::min(weights_.ratio_min, lo), weights_.ratio_max = std::max(weights_.ratio_max, hi);
  if (!(std::abs(ratio - 1.0) <= config_.max_quadrature_loss)) {
    const Vec<dim>& xk = particles_.x[most_compressed];
    throw QuadratureLost(steps_, particles_.id[most_compressed], std::vector<double>(xk.data(), xk.data() + dim),
                         particles_.u[most_compressed], t_, config_.max_quadrature_loss, ratio, lo, hi);
  }
}

template <int dim>
void Solver<dim>::run(double t_end, const std::function<void(const Solver&, const StepReport&)>& on_step) {
  // A step shorter than this fraction of t_end is the round-off remainder.
  const double eps_t = 1e-14 * std::max(1.0, std::abs(t_end));
  while (t_ < t_end - eps_t) {
    const StepReport r = step(t_end);
    if (on_step) on_step(*this, r);
  }
}

template <int dim>
NeighbourStats Solver<dim>::neighbour_stats() const {
  std::vector<long> count(particles_.size(), 0);
  if (lattice()) {
    std::fill(count.begin(), count.end(), static_cast<long>(stencil_.size()));
  } else if (stored()) {
    for (std::size_t p = 0; p < terms_.size(); ++p) ++count[terms_.k[p]], ++count[terms_.l[p]];
  } else {
    CountNeighbours<dim> c{count};
    for (long j = 0; j < cells_.slabs(); ++j) cells_.for_each_pair_in_slab(j, particles_.x, c);
  }
  NeighbourStats s;
  if (count.empty()) return s;
  const auto [mn, mx] = std::minmax_element(count.begin(), count.end());
  s.min = *mn;
  s.max = *mx;
  double total = 0.0;
  for (long c : count) total += static_cast<double>(c);
  s.mean = total / static_cast<double>(count.size());
  return s;
}

template class Solver<1>;
template class Solver<2>;
template class Solver<3>;

}  // namespace sphconv
