#include "lib/method/terms_kernel.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "lib/method/numerical_flux.hpp"
#include "lib/method/slab_schedule.hpp"
#include "lib/method/term_sum_flux.hpp"

namespace sphconv {

namespace {

// One term's f_j as the coefficients of TermSumFlux: a polynomial, or sin u, cos u.
TermSumFlux term_flux(const TermFluxChoice& t) {
  TermSumFlux f;
  switch (t.flux) {
    case FluxKind::linear: f.p[1] = 1.0; break;
    case FluxKind::burgers: f.p[2] = 0.5; break;
    case FluxKind::cubic: f.p[3] = 1.0; break;
    case FluxKind::polynomial: {
      const PolynomialFlux poly(t.polynomial_coefficients);  // the checks of a one-term polynomial flux
      for (int i = 0; i <= poly.degree(); ++i) f.p[i] = poly.coefficients()[i];
      break;
    }
    case FluxKind::sine: f.A = 1.0; break;
    case FluxKind::cosine: f.B = 1.0; break;
    case FluxKind::buckley_leverett:
      throw std::invalid_argument("buckley-leverett is not available as one of several flux terms");
  }
  f.normalise();
  return f;
}

// The pair loop of (35) for F = Σ_j V_j f_j: pair p carries s_j = V_j(x_kl)·n_kl
// at s[p J + j]; its Riemann problem is that of φ = Σ_j s_j f_j (a
// TermSumFlux), solved by the numerical flux NF with s = 1.  A plain loop in
// pair order within each slab (the one-term kernel of lib/method/flux_kernel.cpp
// keeps its specialised row loop: a one-term scene never comes here).
template <template <class> class NF>
class TermsKernel final : public FluxKernel {
 public:
  explicit TermsKernel(const std::vector<TermFluxChoice>& terms) {
    for (const auto& t : terms) terms_.push_back(term_flux(t));
  }

  TermSumFlux phi(const double* s) const {
    TermSumFlux f;
    for (std::size_t j = 0; j < terms_.size(); ++j) {
      const TermSumFlux& t = terms_[j];
      for (int i = 0; i <= t.n; ++i) f.p[i] += s[j] * t.p[i];
      f.A += s[j] * t.A;
      f.B += s[j] * t.B;
    }
    f.normalise();
    return f;
  }
  PairFlux evaluate(const double* s, double u, double v) const {
    NF<TermSumFlux> g{phi(s)};
    if constexpr (requires { g.global_viscosity; }) g.global_viscosity = alpha_;
    return pair_flux(g, 1.0, u, v);
  }

  void pairs(const PairTerms& t, const double* w, const double* u, double* rate, double* c_max) const override {
    const std::size_t J = terms_.size();
    const auto rows = [&](std::size_t b, std::size_t e) {
      for (std::size_t q = b; q < e; ++q) {
        const std::uint32_t k = t.k[q], l = t.l[q];
        const PairFlux f = evaluate(&t.s[q * J], u[k], u[l]);
        const double flow = w[k] * w[l] * t.coef[q] * f.g;
        rate[k] += flow;
        rate[l] -= flow;
        c_max[k] = std::max(c_max[k], f.c_kl);
        c_max[l] = std::max(c_max[l], f.c_lk);
      }
    };
    if (t.slab_start.empty()) return rows(0, t.size());
    for_each_slab(t.passes, [&](long j) { rows(t.slab_start[j], t.slab_start[j + 1]); });
  }

  [[noreturn]] static void no_on_the_fly() {
    throw std::invalid_argument("several flux terms need stored pairs (pairs = \"stored\")");
  }
  void pairs(const OnTheFlyPairs<1>&, const double*, const double*, double*, double*, double*) const override {
    no_on_the_fly();
  }
  void pairs(const OnTheFlyPairs<2>&, const double*, const double*, double*, double*, double*) const override {
    no_on_the_fly();
  }
  void pairs(const OnTheFlyPairs<3>&, const double*, const double*, double*, double*, double*) const override {
    no_on_the_fly();
  }

  double one_sided(const OneSidedTerms& t, const double* w, const double* u, double* rate,
                   double* c_max) const override {
    const std::size_t J = terms_.size();
    double total = 0.0;
    for (std::size_t p = 0; p < t.size(); ++p) {
      const std::uint32_t k = t.k[p];
      const PairFlux f = evaluate(&t.s[p * J], u[k], t.b[p]);
      const double flow = w[k] * t.coef[p] * f.g;
      rate[k] += flow;
      total += flow;
      c_max[k] = std::max(c_max[k], f.c_kl);
    }
    return total;
  }

  void faces(std::size_t, const double*, const double*, const double*, double*, double*, double*) const override {
    throw std::invalid_argument("several flux terms: the finite-volume scheme takes one term only");
  }
  double physical(double, double) const override {
    throw std::logic_error("several flux terms: physical(s, u) needs one s per term");
  }
  // Σ_j sup |f_j'|: with max_j |s_j| ≤ |V_j| a bound of sup |φ'|.
  double max_abs_df(double lo, double hi) const override {
    double m = 0.0;
    for (std::size_t j = 0; j < terms_.size(); ++j) m += term_max_abs_df(j, lo, hi);
    return m;
  }
  std::size_t terms() const override { return terms_.size(); }
  double term_max_abs_df(std::size_t j, double lo, double hi) const override {
    return terms_.at(j).max_abs_df(lo, hi);
  }
  void set_global_viscosity(double alpha) override { alpha_ = alpha; }
  bool needs_global_viscosity() const override { return requires(NF<TermSumFlux> g) { g.global_viscosity; }; }

 private:
  std::vector<TermSumFlux> terms_;
  double alpha_ = 0.0;
};

}  // namespace

std::unique_ptr<FluxKernel> make_terms_kernel(const std::vector<TermFluxChoice>& terms, NumericalFluxKind kind) {
  if (terms.size() < 2) throw std::invalid_argument("make_terms_kernel: two or more terms");
  switch (kind) {
    case NumericalFluxKind::godunov: return std::make_unique<TermsKernel<Godunov>>(terms);
    case NumericalFluxKind::rusanov: return std::make_unique<TermsKernel<Rusanov>>(terms);
    case NumericalFluxKind::lax_friedrichs: return std::make_unique<TermsKernel<LaxFriedrichs>>(terms);
    case NumericalFluxKind::engquist_osher: return std::make_unique<TermsKernel<EngquistOsher>>(terms);
  }
  return nullptr;
}

}  // namespace sphconv
