#include "lib/method/flux_kernel.hpp"

#include <algorithm>
#include <stdexcept>

#include "lib/method/fault_injection.hpp"
#include "lib/method/isa_clones.hpp"
#include "lib/method/max_product.hpp"
#include "lib/method/near_candidates.hpp"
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
// With CFL sums (pairs on the fly: (54) summed by the same loop), also
// Σ_l w_l 2|A| into the row's gamma and w_k 2|A| into gamma[l], in pair
// order as add_cfl_sums takes them; the arrays are distinct, so taking them
// in one pass changes no sum.
template <bool cfl_sums = false>
inline void scatter(const double* __restrict flow, const double* __restrict c_kl, const double* __restrict c_lk,
                    std::size_t n, const std::uint32_t* __restrict L, RowSums& row, double* __restrict rate,
                    double* __restrict c_max, const double* __restrict coef = nullptr,
                    const double* __restrict w = nullptr, double* __restrict gamma = nullptr) {
  double sum = row.rate, c = row.c, g = row.gamma;
  const double wk = row.wk;
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t l = L[j];
    sum += flow[j];
    rate[l] -= flow[j];
    c = std::max(c, c_kl[j]);
    c_max[l] = std::max(c_max[l], c_lk[j]);
    if constexpr (cfl_sums) {
      g += w[l] * coef[j];
      gamma[l] += wk * coef[j];
    }
  }
  row.rate = sum, row.c = c;
  if constexpr (cfl_sums) row.gamma = g;
}

// The on-the-fly pairs of (35): the cell list hands over each cell's
// candidates (or, on a periodic axis of one cell, each pair of row k: l,
// d = x_l − x_k, r²).  The near ones gather in a chunk of up to kRowChunk
// pairs (lib/method/near_candidates.hpp), several rows of about twenty pairs
// each, so that the maps over it run on full vectors.  A flush gives the
// chunk its geometry as build_pair_geometry computes it
// (lib/method/pair_geometry.hpp) and the contributions above, then takes the
// rows in turn: each one's scatter, and its sums added to k once the row is
// complete (a row cut by the chunk's end goes on in the next).  The same
// operations in the same order as the stored loop, so both give the same
// bits.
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

  // The chunk: n pairs (l, d = x_l − x_k axis by axis, |d|²) and the rows
  // k they belong to, row i's pairs from row_begin[i] to row_end(i).
  std::size_t n = 0;
  alignas(64) std::uint32_t l_of[kRowChunk];
  alignas(64) double d_of[dim][kRowChunk];
  alignas(64) double d2_of[kRowChunk];
  alignas(64) double coef_of[kRowChunk], s_of[kRowChunk], r_of[kRowChunk];
  // u_k and w_k per pair, filled eight at a time (a row's last eight may
  // spill up to seven past its end: the next row overwrites them).
  static constexpr std::size_t kFill = 8;
  alignas(64) double uk_of[kRowChunk + kFill], wk_of[kRowChunk + kFill];
  RowBuffer buf;
  static constexpr std::size_t kRows = kRowChunk;
  std::size_t rows = 0;
  std::uint32_t row_k[kRows], row_begin[kRows];
  bool last_row_open = false;  // the last row's pairs may go on
  bool first_row_carried = false;
  RowSums carried{};  // the sums of a row cut by the previous chunk's end

  std::size_t row_end(std::size_t i) const { return i + 1 < rows ? row_begin[i + 1] : n; }
  NearChunk<dim> chunk() {
    NearChunk<dim> c{l_of, {}, d2_of};
    for (int i = 0; i < dim; ++i) c.d[i] = d_of[i];
    return c;
  }
  void begin_row(std::uint32_t k) {
    if (rows == kRows) flush();
    row_k[rows] = k, row_begin[rows] = static_cast<std::uint32_t>(n);
    ++rows;
    last_row_open = true;
  }
  void end_row(std::uint32_t) { last_row_open = false; }
  // After the slab's last row.
  void finish() {
    if (rows > 0) flush();
  }
  // A pair found on a periodic axis of one cell (minimum image per candidate).
  void pair(std::uint32_t, std::uint32_t l, const Vec<dim>& d, double d2) {
    l_of[n] = l;
    for (int i = 0; i < dim; ++i) d_of[i][n] = d[i];
    d2_of[n] = d2;
    if (++n == kRowChunk) flush();
  }

  // The rows of one cell's points, their near candidates found without a
  // branch on nearness: eight at a time by AVX-512 where the CPU has it.
  void cell(const CellCandidates<dim>& c) {
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
    if (near_candidates_use_avx512()) return cell_rows_avx512(c);
#endif
    cell_rows<false>(c);
  }
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
  // (flatten: the rows and the filter inlined, compiled for AVX-512.)
  __attribute__((target("avx512f,avx512vl"), flatten)) void cell_rows_avx512(const CellCandidates<dim>& c) {
    cell_rows<true>(c);
  }
#endif
  template <bool avx512>
  inline void cell_rows(const CellCandidates<dim>& c) {
    CandidateRun<dim> run{c.x, c.id, Vec<dim>::Zero(), c.r2};
    const Vec<dim> none = Vec<dim>::Zero();
    for (std::uint32_t a = c.begin; a < c.end; ++a) {
      for (int i = 0; i < dim; ++i) run.xk[i] = c.x[i][a];
      begin_row(c.id[a]);
      std::size_t m = near_run<avx512, false>(run, none, a + 1, c.end, n);
      for (int q = 0; q < c.forward; ++q)
        m = near_run<avx512, true>(run, c.shift[q], c.forward_begin[q], c.forward_end[q], m);
      n = m;
      end_row(c.id[a]);
    }
  }
  // The near ones of e0 .. e1 appended to the chunk (m pairs in it), which
  // is flushed whenever it has no room; returns the chunk's count.
  template <bool avx512, bool shifted>
  inline std::size_t near_run(const CandidateRun<dim>& run, const Vec<dim>& s, std::uint32_t e0, std::uint32_t e1,
                              std::size_t m) {
    const NearChunk<dim> out = chunk();
#ifdef SPHCONV_NEAR_CANDIDATES_AVX512
    if constexpr (avx512) {
      for (std::uint32_t e = e0; e < e1; e += 8) {
        if (m > kRowChunk - 8) n = m, flush(), m = n;
        m = near_candidates_avx512<dim, shifted>(run, s, e, e1, out, m);
      }
      return m;
    }
#endif
    while (e0 < e1) {
      const std::uint32_t take = static_cast<std::uint32_t>(std::min<std::size_t>(e1 - e0, kRowChunk - m));
      m = near_candidates_scalar<dim, shifted>(run, s, e0, e0 + take, out, m);
      e0 += take;
      if (m == kRowChunk) n = m, flush(), m = n;
    }
    return m;
  }

  SPHCONV_VECTOR_CLONES void flush() {
    const std::size_t count = n;
    const std::uint32_t* __restrict ls = l_of;
    const double* __restrict d2s = d2_of;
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
      // V·n with n = pair_direction(d, r), axis by axis as Vec::dot sums.
      const double* __restrict d0 = d_of[0];
#pragma omp simd
      for (std::size_t j = 0; j < count; ++j) {
        const double r = rs[j], inv = 1.0 / r;
        double dot = velocity[0] * (r > 0.0 ? d0[j] * inv : 0.0);
        for (int i = 1; i < dim; ++i) dot += velocity[i] * (r > 0.0 ? d_of[i][j] * inv : 0.0);
        ss[j] = dot;
      }
    } else {
      for (std::size_t i = 0; i < rows; ++i) {
        const Vec<dim>& xk = (*in.x)[row_k[i]];
        for (std::size_t j = row_begin[i]; j < row_end(i); ++j) {
          Vec<dim> d;
          for (int a = 0; a < dim; ++a) d[a] = d_of[a][j];
          ss[j] = (*in.velocity)(in.cells->box().wrap(xk + 0.5 * d), in.t).dot(pair_direction(d, rs[j]));
        }
      }
    }
    // u_k and w_k pair by pair, row by row (contiguous: not gathered by k),
    // in whole vectors: a row of twenty pairs is three stores, not twenty.
    double* __restrict uks = uk_of;
    double* __restrict wks = wk_of;
    for (std::size_t i = 0; i < rows; ++i) {
      const std::uint32_t k = row_k[i];
      const double uk = u[k], wk = w[k];
      for (std::size_t j = row_begin[i]; j < row_end(i); j += kFill) {
#pragma omp simd
        for (std::size_t q = 0; q < kFill; ++q) uks[j + q] = uk, wks[j + q] = wk;
      }
    }
    double* __restrict flow = buf.flow;
    double* __restrict c_kl = buf.c_kl;
    double* __restrict c_lk = buf.c_lk;
#pragma omp simd
    for (std::size_t j = 0; j < count; ++j) {
      const std::uint32_t l = ls[j];
      const auto c = contribution(g, wks[j], wl[l], coefs[j], ss[j], uks[j], ul[l]);
      flow[j] = c.flow;
      c_kl[j] = c.c_kl;
      c_lk[j] = c.c_lk;
    }
    // The rows in turn: scatter with (54)'s CFL sums, and k's sums once its
    // row is complete.
    double* __restrict gam = gamma;
    for (std::size_t i = 0; i < rows; ++i) {
      const std::uint32_t k = row_k[i];
      const std::size_t b = row_begin[i], e = row_end(i);
      RowSums row = i == 0 && first_row_carried ? carried : RowSums{k, u[k], w[k], 0.0, 0.0, c_max[k]};
      scatter<true>(flow + b, c_kl + b, c_lk + b, e - b, ls + b, row, rate, c_max, coefs + b, wl, gam);
      if (i + 1 < rows || !last_row_open) {
        rate[k] += row.rate;
        gam[k] += row.gamma;  // (through gam: the restrict pointer of the scatter's writes)
        c_max[k] = row.c;
      } else {
        carried = row;
      }
    }
    first_row_carried = rows > 0 && last_row_open;
    if (first_row_carried) row_k[0] = row_k[rows - 1], row_begin[0] = 0;
    rows = first_row_carried ? 1 : 0;
    n = 0;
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

  double pairs(const LatticeStencil& p, const double* w, const double* u, const double* gamma, double* rate,
               double* c_max) const override {
    return lattice(p, w, u, gamma, rate, c_max);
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
        scatter(flow, c_kl, c_lk, n, L + q, row, mass_rate, c_max);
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
      visitor.finish();
    });
  }

  // The gather over the stencil (lattice_stencil.hpp): rows along the last
  // axis on the threads, in each row the offsets in their order, and for
  // each offset the sites of the row in up to three runs of contiguous l
  // (the periodic wrap of the last axis), each a vectorised map with k's
  // sums in place.  A row's sites are its own (a gather writes only k), so
  // the row is zeroed first and its part of the bound taken last, on the
  // thread that sums it.
  double lattice(const LatticeStencil& st, const double* w, const double* u, const double* gamma, double* rate,
                 double* c_max) const {
    const long m = st.n.back();
    const long rows = static_cast<long>(st.sites()) / std::max(1L, m);
    return parallel_blocks_max(rows, [&](long row) { return lattice_row(st, row, w, u, gamma, rate, c_max); });
  }
  SPHCONV_VECTOR_CLONES double lattice_row(const LatticeStencil& st, long row, const double* w, const double* u,
                                           const double* gamma, double* rate, double* c_max) const {
    const long m = st.n.back();
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(m);
    double* __restrict rk = rate + base;
    double* __restrict ck = c_max + base;
    const double* __restrict uk = u + base;
    const double* __restrict wk = w + base;
    std::fill(rk, rk + m, 0.0);
    std::fill(ck, ck + m, 0.0);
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
    return max_product(gamma + base, ck, static_cast<std::size_t>(m));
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
double FluxKernel::pairs(const LatticeStencil&, const double*, const double*, const double*, double*,
                         double*) const {
  no_lattice();
}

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
