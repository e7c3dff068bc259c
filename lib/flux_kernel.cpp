#include "lib/flux_kernel.hpp"

#include <algorithm>

#include "lib/fault_injection.hpp"

namespace sphconv {

namespace {

template <class G>
class FluxKernelOf final : public FluxKernel {
 public:
  explicit FluxKernelOf(G g) : g_(std::move(g)) {}

  void pairs(const PairTerms& t, const double* w, const double* u, double* mass_rate,
             double* c_max) const override {
    const std::size_t n = t.size();
    const std::uint32_t* K = t.k.data();
    const std::uint32_t* L = t.l.data();
    const double* coef = t.coef.data();
    const double* s = t.s.data();
    for (std::size_t p = 0; p < n; ++p) {
      const std::uint32_t k = K[p], l = L[p];
      const double uk = u[k], ul = u[l];
      const double g = g_(s[p], uk, ul);
      const double flow = w[k] * w[l] * coef[p] * g;
      mass_rate[k] += flow;
      mass_rate[l] -= flow;
      // The same Riemann problem seen from l: g(−s, u_l, u_k) = −g (conservation).
      c_max[k] = std::max(c_max[k], incremental_coefficient(g_, s[p], uk, ul, g));
      c_max[l] = std::max(c_max[l], incremental_coefficient(g_, -s[p], ul, uk, -g));
    }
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

  double physical(double s, double u) const override { return s * g_.flux.f(u); }
  double max_abs_df(double lo, double hi) const override {
    return sphconv::max_abs_df(g_.flux, lo, hi);
  }
  void set_global_viscosity(double alpha) override {
    if constexpr (requires { g_.viscosity; }) g_.viscosity = alpha;
    (void)alpha;
  }

 private:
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

std::unique_ptr<FluxKernel> make_flux_kernel(const FluxChoice& c) {
  switch (c.flux) {
    case FluxKind::linear:
      return with_numerical_flux(c.numerical_flux, LinearFlux{});
    case FluxKind::burgers:
      return with_numerical_flux(c.numerical_flux, BurgersFlux{});
    case FluxKind::cubic:
      return with_numerical_flux(c.numerical_flux, CubicFlux{});
    case FluxKind::buckley_leverett:
      return with_numerical_flux(c.numerical_flux, BuckleyLeverettFlux{c.buckley_leverett_a});
  }
  return nullptr;
}

}  // namespace sphconv
