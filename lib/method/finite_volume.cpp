#include "lib/method/finite_volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace sphconv {

namespace {
std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}
}  // namespace

CellBlowUp::CellBlowUp(long step_, std::uint32_t cell_, std::vector<double> x_, double u_, double time_,
                       double bound_)
    : BlowUp("numerical blow-up of the finite-volume scheme at step " + std::to_string(step_) + " (t = " +
                 number(time_) + "): cell " + std::to_string(cell_) + " has u = " + number(u_) + ", beyond the bound " +
                 number(bound_) + " (blowup_factor × the largest |u| the data, wall values and source admit)",
             step_, cell_, std::move(x_), u_, time_, bound_) {}

template <int dim>
FiniteVolume<dim>::FiniteVolume(FiniteVolumeConfig<dim> config, ParticleSet<dim> cells, std::unique_ptr<FluxKernel> flux)
    : config_(std::move(config)), cells_(std::move(cells)), flux_(std::move(flux)), t_(config_.t0) {
  if (!config_.velocity) throw std::invalid_argument("finite volumes: the flux velocity V is required");
  if (!(config_.tau > 0.0) && !(config_.cfl > 0.0))
    throw std::invalid_argument("finite volumes: cfl must be > 0 (or tau given)");
  if (config_.order != 1 && config_.order != 2) throw std::invalid_argument("finite volumes: order must be 1 or 2");
  const std::size_t N = cells_.size();
  if (N == 0 || cells_.cell_lo.size() != N || !cells_.polar_cell.empty() || cells_.clip_disc_radius > 0.0 ||
      !cells_.clip_polygon.empty())
    throw std::invalid_argument("finite volumes: the cells must be a lattice of the box");
  const PeriodicBox<dim>& box = config_.box;
  long total = 1;
  for (int a = 0; a < dim; ++a) {
    const double L = box.hi[a] - box.lo[a];
    n_[a] = std::max(1L, std::lround(L / (cells_.cell_hi[0][a] - cells_.cell_lo[0][a])));
    spacing_[a] = L / static_cast<double>(n_[a]);
    stride_[a] = total;
    total *= n_[a];
  }
  if (static_cast<std::size_t>(total) != N) throw std::invalid_argument("finite volumes: the cells are not a full grid");
  // Grid order (axis 0 fastest) from the cells' positions, each index once.
  std::vector<std::uint32_t> order(N, std::numeric_limits<std::uint32_t>::max());
  for (std::size_t k = 0; k < N; ++k) {
    long index = 0;
    for (int a = 0; a < dim; ++a) {
      const long j = std::lround((cells_.x[k][a] - box.lo[a]) / spacing_[a] - 0.5);
      if (j < 0 || j >= n_[a]) throw std::invalid_argument("finite volumes: a cell outside the grid");
      index += j * stride_[a];
    }
    if (order[index] != std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("finite volumes: two cells at one grid position");
    order[index] = static_cast<std::uint32_t>(k);
  }
  cells_.permute(order);
  for (int a = 0; a < dim; ++a) {
    area_[a] = 1.0;
    for (int b = 0; b < dim; ++b)
      if (b != a) area_[a] *= spacing_[b];
    lower_wall_[a].assign(N, -1);
    upper_wall_[a].assign(N, -1);
    for (std::size_t k = 0; k < N; ++k) {
      const long j = (static_cast<long>(k) / stride_[a]) % n_[a];
      Vec<dim> face = cells_.x[k];
      face[a] += 0.5 * spacing_[a];
      if (j + 1 < n_[a] || box.periodic[a]) {
        // The last cell of a periodic line meets the first one (itself if n = 1: a flux that cancels).
        const long r = j + 1 < n_[a] ? static_cast<long>(k) + stride_[a] : static_cast<long>(k) - (n_[a] - 1) * stride_[a];
        face_left_[a].push_back(static_cast<std::uint32_t>(k));
        face_right_[a].push_back(static_cast<std::uint32_t>(r));
        face_x_[a].push_back(face);
      } else {
        upper_wall_[a][k] = static_cast<std::int64_t>(wall_cell_.size());
        wall_cell_.push_back(static_cast<std::uint32_t>(k)), wall_axis_.push_back(a), wall_side_.push_back(1);
        wall_x_.push_back(face);
      }
      if (j == 0 && !box.periodic[a]) {
        Vec<dim> lower = cells_.x[k];
        lower[a] -= 0.5 * spacing_[a];
        lower_wall_[a][k] = static_cast<std::int64_t>(wall_cell_.size());
        wall_cell_.push_back(static_cast<std::uint32_t>(k)), wall_axis_.push_back(a), wall_side_.push_back(-1);
        wall_x_.push_back(lower);
      }
    }
    face_s_[a].resize(face_left_[a].size());
  }
  if (!wall_cell_.empty() && !config_.boundary)
    throw std::invalid_argument("finite volumes: a box with walls needs boundary data b");
  wall_s_.resize(wall_cell_.size());
  wall_b_.resize(wall_cell_.size());
  // (75 i): the bounds are min/max of u⁰ and of b at t0.
  const auto [lo, hi] = std::minmax_element(cells_.u.begin(), cells_.u.end());
  data_lo_ = *lo, data_hi_ = *hi;
  for (std::size_t w = 0; w < wall_cell_.size(); ++w) {
    wall_b_[w] = config_.boundary(wall_x_[w], t_);
    data_lo_ = std::min(data_lo_, wall_b_[w]), data_hi_ = std::max(data_hi_, wall_b_[w]);
  }
  bound_ = std::max(std::abs(data_lo_), std::abs(data_hi_));
  update_directions(t_);
  const std::size_t faces = std::max<std::size_t>(N, wall_cell_.size());
  for (auto* v : {&left_, &right_, &g_, &c_left_, &c_right_}) v->resize(faces);
  slope_.assign(N, 0.0);
  csum_.resize(N);
  u1_.resize(N);
  rates1_.mass.resize(N);
  rates2_.mass.resize(N);
}

template <int dim>
std::size_t FiniteVolume<dim>::interior_faces() const {
  std::size_t n = 0;
  for (int a = 0; a < dim; ++a) n += face_left_[a].size();
  return n;
}

template <int dim>
void FiniteVolume<dim>::update_directions(double t) {
  const VectorField<dim>& V = *config_.velocity;
  double s_max = 0.0;
  for (int a = 0; a < dim; ++a)
    for (std::size_t i = 0; i < face_x_[a].size(); ++i) {
      face_s_[a][i] = V(face_x_[a][i], t)[a];  // n_f = e_a
      s_max = std::max(s_max, std::abs(face_s_[a][i]));
    }
  for (std::size_t w = 0; w < wall_cell_.size(); ++w) {
    wall_s_[w] = wall_side_[w] * V(wall_x_[w], t)[wall_axis_[w]];  // n_f = ±e_a, outward
    s_max = std::max(s_max, std::abs(wall_s_[w]));
  }
  // Global Lax–Friedrichs: α = sup_f |V·n_f| sup_{[data]} |f'|, as for the SPH pairs.
  flux_->set_global_viscosity(s_max * flux_->max_abs_df(data_lo_, data_hi_));
}

template <int dim>
void FiniteVolume<dim>::evaluate(const std::vector<double>& u, double t, Rates& r) {
  const std::size_t N = cells_.size();
  if (config_.velocity->depends_on_t()) update_directions(t);
  for (std::size_t w = 0; w < wall_cell_.size(); ++w) {
    wall_b_[w] = config_.boundary(wall_x_[w], t);
    step_b_.push_back(wall_b_[w]);
    bound_ = std::max(bound_, std::abs(wall_b_[w]));
  }
  std::fill(r.mass.begin(), r.mass.end(), 0.0);
  std::fill(csum_.begin(), csum_.end(), 0.0);
  r.wall_rate = 0.0;
  const bool muscl = config_.order == 2;
  for (int a = 0; a < dim; ++a) {
    if (muscl) {
      // σ_k from the one-sided differences along e_a; a wall's ghost holds b.
      const long stride = stride_[a], n = n_[a];
      for (std::size_t k = 0; k < N; ++k) {
        const long j = (static_cast<long>(k) / stride) % n;
        const double below = lower_wall_[a][k] >= 0 ? wall_b_[lower_wall_[a][k]]
                             : j > 0                ? u[k - stride]
                                                    : u[k + (n - 1) * stride];
        const double above = upper_wall_[a][k] >= 0 ? wall_b_[upper_wall_[a][k]]
                             : j + 1 < n            ? u[k + stride]
                                                    : u[k - (n - 1) * stride];
        slope_[k] = limited_slope(config_.limiter, u[k] - below, above - u[k]);
      }
    }
    const auto& L = face_left_[a];
    const auto& R = face_right_[a];
    const std::size_t nf = L.size();
    for (std::size_t i = 0; i < nf; ++i) {
      left_[i] = muscl ? u[L[i]] + 0.5 * slope_[L[i]] : u[L[i]];
      right_[i] = muscl ? u[R[i]] - 0.5 * slope_[R[i]] : u[R[i]];
    }
    flux_->faces(nf, face_s_[a].data(), left_.data(), right_.data(), g_.data(), c_left_.data(), c_right_.data());
    const double A = area_[a];
    for (std::size_t i = 0; i < nf; ++i) {
      r.mass[L[i]] += A * g_[i];
      r.mass[R[i]] -= A * g_[i];
      csum_[L[i]] += A * c_left_[i];
      csum_[R[i]] += A * c_right_[i];
    }
    // The walls of this axis: g(s_out, u_k^f, b).
    std::size_t nw = 0;
    std::vector<double> wall_s;
    std::vector<std::uint32_t> wall_index;
    for (std::size_t w = 0; w < wall_cell_.size(); ++w) {
      if (wall_axis_[w] != a) continue;
      const std::uint32_t k = wall_cell_[w];
      left_[nw] = muscl ? u[k] + 0.5 * wall_side_[w] * slope_[k] : u[k];
      right_[nw] = wall_b_[w];
      wall_s.push_back(wall_s_[w]);
      wall_index.push_back(static_cast<std::uint32_t>(w));
      ++nw;
    }
    if (nw == 0) continue;
    flux_->faces(nw, wall_s.data(), left_.data(), right_.data(), g_.data(), c_left_.data(), c_right_.data());
    for (std::size_t i = 0; i < nw; ++i) {
      const std::uint32_t k = wall_cell_[wall_index[i]];
      r.mass[k] += A * g_[i];
      csum_[k] += A * c_left_[i];
      r.wall_rate += A * g_[i];
    }
  }
  r.source_growth = 0.0;
  if (config_.source) {
    const Source<dim>& S = *config_.source;
    const double slope = S.slope();
    for (std::size_t k = 0; k < N; ++k) {
      const double s_k = S(u[k], cells_.x[k], t);
      r.mass[k] -= cells_.w[k] * s_k;
      r.source_growth = std::max(r.source_growth, std::abs(s_k - slope * u[k]) + std::abs(slope) * bound_);
    }
  }
  r.bound = 0.0;
  for (std::size_t k = 0; k < N; ++k) r.bound = std::max(r.bound, csum_[k] / cells_.w[k]);
}

template <int dim>
StepReport FiniteVolume<dim>::step(double t_max) {
  const std::size_t N = cells_.size();
  auto& u = cells_.u;
  const auto& w = cells_.w;
  step_b_.clear();
  evaluate(u, t_, rates1_);
  const double factor = config_.order == 2 ? 0.5 : 1.0;
  StepReport report;
  report.tau = config_.tau > 0.0      ? config_.tau
               : rates1_.bound > 0.0 ? config_.cfl * factor / rates1_.bound
                                     : std::numeric_limits<double>::infinity();
  if (t_max - t_ < report.tau) {
    report.tau = t_max - t_;
    report.clipped = true;
  }
  const double tau = report.tau;
  for (std::size_t k = 0; k < N; ++k) u1_[k] = u[k] - tau * rates1_.mass[k] / w[k];
  double growth = rates1_.source_growth;
  if (config_.order == 1) {
    u.swap(u1_);
    report.boundary_outflow = tau * rates1_.wall_rate;
    report.cfl_number = tau * rates1_.bound / factor;
  } else {
    evaluate(u1_, t_ + tau, rates2_);
    for (std::size_t k = 0; k < N; ++k) u[k] = 0.5 * u[k] + 0.5 * (u1_[k] - tau * rates2_.mass[k] / w[k]);
    report.boundary_outflow = 0.5 * tau * (rates1_.wall_rate + rates2_.wall_rate);
    report.cfl_number = tau * std::max(rates1_.bound, rates2_.bound) / factor;
    growth = std::max(growth, rates2_.source_growth);
  }
  // M^{n+1} = max(M^n, |b|) + τ sup_{|u| ≤ M} |S| (the SPH solver's bound without weights).
  bound_ += tau * growth;
  t_ += tau;
  ++steps_;
  const double limit = config_.blowup_factor * bound_;
  for (std::size_t k = 0; k < N; ++k)
    if (!std::isfinite(u[k]) || std::abs(u[k]) > limit) {
      const Vec<dim>& xk = cells_.x[k];
      throw CellBlowUp(steps_, cells_.id[k], std::vector<double>(xk.data(), xk.data() + dim), u[k], t_, limit);
    }
  return report;
}

template <int dim>
void FiniteVolume<dim>::run(double t_end, const std::function<void(const FiniteVolume&, const StepReport&)>& on_step) {
  // A step shorter than this fraction of t_end is the round-off remainder (as the SPH solver's run).
  const double eps_t = 1e-14 * std::max(1.0, std::abs(t_end));
  while (t_ < t_end - eps_t) {
    const StepReport r = step(t_end);
    if (on_step) on_step(*this, r);
  }
}

template class FiniteVolume<1>;
template class FiniteVolume<2>;
template class FiniteVolume<3>;

}  // namespace sphconv
