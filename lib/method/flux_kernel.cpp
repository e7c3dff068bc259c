#include "lib/method/flux_kernel.hpp"

#include <algorithm>
#include <stdexcept>

#include "lib/method/fault_injection.hpp"
#include "lib/method/isa_clones.hpp"
#include "lib/method/pair_geometry.hpp"
#include "lib/method/terms_kernel.hpp"

namespace sphconv {

namespace {

// One pair's contribution, the single definition both loops use: the flow
// w_k w_l coef g out of k into l, and both incremental coefficients.
template <class G>
struct PairContribution {
  double flow, c_kl, c_lk;
};

template <class G>
[[gnu::always_inline]] inline PairContribution<G> contribution(const G& g, double wk, double wl, double coef, double s, double uk,
                                        double ul) {
  const PairFlux f = pair_flux(g, s, uk, ul);
  return {wk * wl * coef * f.g, f.c_kl, f.c_lk};
}

// The row sums of particle k: k's own rate, CFL sum and C in registers while
// its pairs scatter to the l; added to the arrays once per row.
struct RowSums {
  std::uint32_t k = 0;
  double uk = 0.0, wk = 0.0, rate = 0.0, gamma = 0.0, c = 0.0;
};

// A row is processed in chunks: the contributions of a chunk into a buffer,
// then added in pair order.
constexpr std::size_t kRowChunk = 64;
struct RowBuffer {
  alignas(64) double flow[kRowChunk], c_kl[kRowChunk], c_lk[kRowChunk];
};

// (The pointers are restrict and the sums locals: otherwise every store to
// rate[l] may alias the row's sums and buffers, and they are reloaded per pair.)
inline void scatter(const RowBuffer& buf, std::size_t n, const std::uint32_t* __restrict L, RowSums& row,
                    double* __restrict rate, double* __restrict c_max) {
  const double* __restrict flow = buf.flow;
  const double* __restrict c_kl = buf.c_kl;
  const double* __restrict c_lk = buf.c_lk;
  double sum = row.rate, c = row.c;
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t l = L[j];
    sum += flow[j];
    rate[l] -= flow[j];
    c = std::max(c, c_kl[j]);
    c_max[l] = std::max(c_max[l], c_lk[j]);
  }
  row.rate = sum, row.c = c;
}

// The on-the-fly pairs of (35): the cell list hands over each pair of row k
// (l, d = x_l − x_k, r²); a chunk of them gets its geometry as
// build_pair_geometry computes it (lib/method/pair_geometry.hpp), then the
// contribution above, then the scatter: the same operations in the same
// order as the stored loop, so both give the same bits.
template <int dim, class G>
struct OnTheFlyVisitor {
  OnTheFlyVisitor(const G& g_, const OnTheFlyPairs<dim>& in_, bool constant, const Vec<dim>& v0, const double* w_,
                  const double* u_, double* rate_, double* c_max_, double* gamma_)
      : g(g_), in(in_), constant_velocity(constant), velocity(v0), w(w_), u(u_), rate(rate_), c_max(c_max_),
        gamma(gamma_) {}
  const G& g;
  const OnTheFlyPairs<dim>& in;
  const bool constant_velocity;
  const Vec<dim> velocity;  // V when it depends neither on x nor on t
  const double *w, *u;
  double *rate, *c_max, *gamma;
  RowSums row{};
  std::size_t n = 0;
  std::uint32_t l_of[kRowChunk];
  double d2_of[kRowChunk];
  Vec<dim> d_of[kRowChunk];
  double coef_of[kRowChunk], s_of[kRowChunk], r_of[kRowChunk];
  RowBuffer buf;

  void begin_row(std::uint32_t k) {
    row = {k, u[k], w[k], 0.0, 0.0, c_max[k]};
    n = 0;
  }
  void pair(std::uint32_t, std::uint32_t l, const Vec<dim>& d, double d2) {
    l_of[n] = l;
    d_of[n] = d;
    d2_of[n] = d2;
    if (++n == kRowChunk) flush();
  }
  SPHCONV_VECTOR_CLONES void flush() {
    const std::size_t count = n;
    const std::uint32_t* __restrict ls = l_of;
    const double* __restrict d2s = d2_of;
    const Vec<dim>* __restrict ds = d_of;
    double* __restrict coefs = coef_of;
    double* __restrict ss = s_of;
    const double* __restrict wl = w;
    const double* __restrict ul = u;
    double* __restrict rs = r_of;
#pragma omp simd
    for (std::size_t j = 0; j < count; ++j) rs[j] = std::sqrt(d2s[j]);
    in.kernel->gradient_norms(rs, coefs, count);
#pragma omp simd
    for (std::size_t j = 0; j < count; ++j) coefs[j] *= 2.0;
    if (constant_velocity) {
#pragma omp simd
      for (std::size_t j = 0; j < count; ++j) ss[j] = velocity.dot(pair_direction(ds[j], rs[j]));
    } else {
      for (std::size_t j = 0; j < count; ++j)
        ss[j] = (*in.velocity)(in.cells->box().wrap((*in.x)[row.k] + 0.5 * ds[j]), in.t)
                    .dot(pair_direction(ds[j], rs[j]));
    }
    const double wk = row.wk, uk = row.uk;
    double* __restrict flow = buf.flow;
    double* __restrict c_kl = buf.c_kl;
    double* __restrict c_lk = buf.c_lk;
#pragma omp simd
    for (std::size_t j = 0; j < count; ++j) {
      const std::uint32_t l = ls[j];
      const auto c = contribution(g, wk, wl[l], coefs[j], ss[j], uk, ul[l]);
      flow[j] = c.flow;
      c_kl[j] = c.c_kl;
      c_lk[j] = c.c_lk;
    }
    scatter(buf, count, ls, row, rate, c_max);
    // (54): the CFL sums, in pair order as add_cfl_sums takes them.
    double* __restrict gam = gamma;
    double sum = row.gamma;
    for (std::size_t j = 0; j < count; ++j) {
      sum += wl[ls[j]] * coefs[j];
      gam[ls[j]] += wk * coefs[j];
    }
    row.gamma = sum;
    n = 0;
  }
  void end_row(std::uint32_t k) {
    flush();
    rate[k] += row.rate;
    gamma[k] += row.gamma;
    c_max[k] = row.c;
  }
};

template <class G>
class FluxKernelOf final : public FluxKernel {
 public:
  explicit FluxKernelOf(G g) : g_(std::move(g)) {}

  void pairs(const PairTerms& t, const double* w, const double* u, double* mass_rate,
             double* c_max) const override {
    const auto rows = [&](std::size_t p, std::size_t end) { stored_rows(t, w, u, mass_rate, c_max, p, end); };
    if (t.slab_start.empty()) return rows(0, t.size());
    for_each_slab(t.passes, [&](long j) { rows(t.slab_start[j], t.slab_start[j + 1]); });
  }

  void pairs(const OnTheFlyPairs<1>& p, const double* w, const double* u, double* rate, double* c_max,
             double* gamma) const override {
    on_the_fly(p, w, u, rate, c_max, gamma);
  }
  void pairs(const OnTheFlyPairs<2>& p, const double* w, const double* u, double* rate, double* c_max,
             double* gamma) const override {
    on_the_fly(p, w, u, rate, c_max, gamma);
  }
  void pairs(const OnTheFlyPairs<3>& p, const double* w, const double* u, double* rate, double* c_max,
             double* gamma) const override {
    on_the_fly(p, w, u, rate, c_max, gamma);
  }

  void pairs(const LatticeStencil& p, const double* w, const double* u, double* rate,
             double* c_max) const override {
    lattice(p, w, u, rate, c_max);
  }

  double one_sided(const OneSidedTerms& t, const double* w, const double* u, double* mass_rate,
                   double* c_max) const override {
    double total = 0.0;
    for (std::size_t p = 0; p < t.size(); ++p) {
      const std::uint32_t k = t.k[p];
      const double g = g_(t.s[p], u[k], t.b[p]);
      const double flow = w[k] * t.coef[p] * g;
      mass_rate[k] += flow;
      total += flow;
      c_max[k] = std::max(c_max[k], incremental_coefficient(g_, t.s[p], u[k], t.b[p], g));
    }
    return total;
  }

  void faces(std::size_t n, const double* s, const double* left, const double* right, double* g, double* c_left,
             double* c_right) const override {
    face_fluxes(n, s, left, right, g, c_left, c_right);
  }

  double physical(double s, double u) const override { return s * g_.flux.f(u); }
  double max_abs_df(double lo, double hi) const override {
    return sphconv::max_abs_df(g_.flux, lo, hi);
  }
  void set_global_viscosity(double alpha) override {
    if constexpr (requires { g_.global_viscosity; }) g_.global_viscosity = alpha;
    (void)alpha;
  }
  bool needs_global_viscosity() const override { return requires { g_.global_viscosity; }; }

 private:
  SPHCONV_VECTOR_CLONES void face_fluxes(std::size_t n, const double* s, const double* left, const double* right,
                                         double* g, double* c_left, double* c_right) const {
    for (std::size_t i = 0; i < n; ++i) {
      const PairFlux f = pair_flux(g_, s[i], left[i], right[i]);  // the pairs' own evaluation of g and both C
      g[i] = f.g;
      c_left[i] = f.c_kl;
      c_right[i] = f.c_lk;
    }
  }

  // The stored pairs p .. end (whole rows of equal k).
  SPHCONV_VECTOR_CLONES void stored_rows(const PairTerms& t, const double* w, const double* u, double* mass_rate,
                                         double* c_max, std::size_t p, std::size_t end) const {
    const std::uint32_t* __restrict K = t.k.data();
    const std::uint32_t* __restrict L = t.l.data();
    const double* __restrict coef = t.coef.data();
    const double* __restrict s = t.s.data();
    RowBuffer buf;
    double* __restrict flow = buf.flow;
    double* __restrict c_kl = buf.c_kl;
    double* __restrict c_lk = buf.c_lk;
    while (p < end) {
      const std::uint32_t k = K[p];
      std::size_t row_end = p + 1;
      while (row_end < end && K[row_end] == k) ++row_end;
      RowSums row{k, u[k], w[k], 0.0, 0.0, c_max[k]};
      const double wk = row.wk, uk = row.uk;
      for (std::size_t q = p; q < row_end; q += kRowChunk) {
        const std::size_t n = std::min(kRowChunk, row_end - q);
        // A map over the chunk (it vectorises: gathers of u_l, w_l), then
        // the sums and the scatter to the l in pair order.
#pragma omp simd
        for (std::size_t j = 0; j < n; ++j) {
          const auto c = contribution(g_, wk, w[L[q + j]], coef[q + j], s[q + j], uk, u[L[q + j]]);
          flow[j] = c.flow;
          c_kl[j] = c.c_kl;
          c_lk[j] = c.c_lk;
        }
        scatter(buf, n, L + q, row, mass_rate, c_max);
      }
      p = row_end;
      mass_rate[k] += row.rate;
      c_max[k] = row.c;
    }
  }

  template <int dim>
  void on_the_fly(const OnTheFlyPairs<dim>& p, const double* w, const double* u, double* rate, double* c_max,
                  double* gamma) const {
    const VectorField<dim>& V = *p.velocity;
    const bool constant = !V.depends_on_x() && !V.depends_on_t();
    const Vec<dim> v0 = V(Vec<dim>::Zero(), p.t);
    for_each_slab(p.passes, [&](long j) {
      OnTheFlyVisitor<dim, G> visitor(g_, p, constant, v0, w, u, rate, c_max, gamma);
      p.cells->for_each_pair_in_slab(j, *p.x, visitor);
    });
  }

  // The gather over the stencil (lattice_stencil.hpp): rows along the last
  // axis on the threads, in each row the offsets in their order, and for
  // each offset the sites of the row in up to three runs of contiguous l
  // (the periodic wrap of the last axis), each a vectorised map with k's
  // sums in place.
  void lattice(const LatticeStencil& st, const double* w, const double* u, double* rate, double* c_max) const {
    const long m = st.n.back();
    const long rows = static_cast<long>(st.sites()) / std::max(1L, m);
    parallel_blocks(rows, [&](long row) { lattice_row(st, row, w, u, rate, c_max); });
  }
  SPHCONV_VECTOR_CLONES void lattice_row(const LatticeStencil& st, long row, const double* w, const double* u,
                                         double* rate, double* c_max) const {
    const long m = st.n.back();
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(m);
    double* __restrict rk = rate + base;
    double* __restrict ck = c_max + base;
    const double* __restrict uk = u + base;
    const double* __restrict wk = w + base;
    // (Inlined, so that the loop is compiled for the copy's vector units.)
    for_each_stencil_run(st, row, [&](std::size_t p, long j0, long j1, long shift) __attribute__((always_inline)) {
      const double* __restrict ul = u + shift;
      const double* __restrict wl = w + shift;
      const double coef = st.coef[p], s = st.s[p];
#pragma omp simd
      for (long j = j0; j < j1; ++j) {
        const auto c = contribution(g_, wk[j], wl[j], coef, s, uk[j], ul[j]);
        const double c_old = ck[j];  // a local: std::max of two loads would not vectorise
        rk[j] += c.flow;
        ck[j] = std::max(c_old, c.c_kl);
      }
    });
  }

  G g_;
};

#ifdef SPHCONV_FAULT_INJECTION
// The centred flux ½(φ(u) + φ(v)): not an E-flux (Q = 0), a test-only defect.
template <class Flux>
struct Centred {
  Flux flux;
  double operator()(double s, double u, double v) const { return 0.5 * (s * flux.f(u) + s * flux.f(v)); }
  double C_limit(double s, double u) const { return -0.5 * s * flux.df(u); }
};
#endif

template <class Flux>
std::unique_ptr<FluxKernel> with_numerical_flux(NumericalFluxKind kind, Flux flux) {
#ifdef SPHCONV_FAULT_INJECTION
  if (kind == NumericalFluxKind::godunov && fault_injection::injected(fault_injection::Fault::centred_flux))
    return std::make_unique<FluxKernelOf<Centred<Flux>>>(Centred<Flux>{flux});
#endif
  switch (kind) {
    case NumericalFluxKind::godunov:
      return std::make_unique<FluxKernelOf<Godunov<Flux>>>(Godunov<Flux>{flux});
    case NumericalFluxKind::rusanov:
      return std::make_unique<FluxKernelOf<Rusanov<Flux>>>(Rusanov<Flux>{flux});
    case NumericalFluxKind::lax_friedrichs:
      return std::make_unique<FluxKernelOf<LaxFriedrichs<Flux>>>(LaxFriedrichs<Flux>{flux});
    case NumericalFluxKind::engquist_osher:
      return std::make_unique<FluxKernelOf<EngquistOsher<Flux>>>(EngquistOsher<Flux>{flux});
  }
  return nullptr;
}

}  // namespace

namespace {
[[noreturn]] void no_lattice() {
  throw std::invalid_argument("this flux kernel has no lattice form (pairs = \"lattice\" takes one flux term)");
}
}  // namespace
void FluxKernel::pairs(const LatticeStencil&, const double*, const double*, double*, double*) const { no_lattice(); }

std::unique_ptr<FluxKernel> make_flux_kernel(const FluxChoice& c) {
  if (c.terms.size() >= 2) return make_terms_kernel(c.terms, c.numerical_flux);
  switch (c.flux) {
    case FluxKind::linear:
      return with_numerical_flux(c.numerical_flux, LinearFlux{});
    case FluxKind::burgers:
      return with_numerical_flux(c.numerical_flux, BurgersFlux{});
    case FluxKind::cubic:
      return with_numerical_flux(c.numerical_flux, CubicFlux{});
    case FluxKind::buckley_leverett:
      return with_numerical_flux(c.numerical_flux, BuckleyLeverettFlux{c.buckley_leverett_a});
    case FluxKind::polynomial:
      return with_numerical_flux(c.numerical_flux, PolynomialFlux{c.polynomial_coefficients});
    case FluxKind::sine:
      return with_numerical_flux(c.numerical_flux, SineFlux{});
    case FluxKind::cosine:
      return with_numerical_flux(c.numerical_flux, CosineFlux{});
  }
  return nullptr;
}

void add_cfl_sums(const PairTerms& t, const double* w, double* gamma) {
  // Rows and slabs as in the pair loops: the same sums in the same order.
  const auto rows = [&](std::size_t p, std::size_t end) {
    while (p < end) {
      const std::uint32_t k = t.k[p];
      const double wk = w[k];
      double sum = 0.0;
      do {
        sum += w[t.l[p]] * t.coef[p];
        gamma[t.l[p]] += wk * t.coef[p];
      } while (++p < end && t.k[p] == k);
      gamma[k] += sum;
    }
  };
  if (t.slab_start.empty()) return rows(0, t.size());
  for_each_slab(t.passes, [&](long j) { rows(t.slab_start[j], t.slab_start[j + 1]); });
}

}  // namespace sphconv
