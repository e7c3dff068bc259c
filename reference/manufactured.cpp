#include "reference/manufactured.hpp"

#include <cmath>
#include <numbers>

#include "reference/exact_kinds.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {
namespace {
constexpr double pi = std::numbers::pi;
}

template <int dim>
Manufactured<dim>::Manufactured(ManufacturedParams p, ScalarFlux f)
    : p_(std::move(p)), f_(std::move(f)) {}

template <int dim>
double Manufactured<dim>::u(const Point<dim>& x, double t) const {
  double v = std::sin(2 * pi * (x[0] - p_.speed * t));
  for (int i = 1; i < dim; ++i) v *= std::cos(pi * x[i]);
  return p_.base + p_.amplitude * v;
}

template <int dim>
double Manufactured<dim>::du_dt(const Point<dim>& x, double t) const {
  double v = -2 * pi * p_.speed * std::cos(2 * pi * (x[0] - p_.speed * t));
  for (int i = 1; i < dim; ++i) v *= std::cos(pi * x[i]);
  return p_.amplitude * v;
}

template <int dim>
std::array<double, dim> Manufactured<dim>::grad_u(const Point<dim>& x, double t) const {
  std::array<double, dim> g;
  const double ph = 2 * pi * (x[0] - p_.speed * t);
  for (int j = 0; j < dim; ++j) {
    // ∂_j of the product: differentiate factor j only.
    double v = j == 0 ? 2 * pi * std::cos(ph) : std::sin(ph);
    for (int i = 1; i < dim; ++i)
      v *= i == j ? -pi * std::sin(pi * x[i]) : std::cos(pi * x[i]);
    g[j] = p_.amplitude * v;
  }
  return g;
}

template <int dim>
std::array<double, dim> Manufactured<dim>::velocity(const Point<dim>& x) const {
  std::array<double, dim> V;
  for (int i = 0; i < dim; ++i)
    V[i] = p_.v[i] * (1 + p_.beta * std::sin(pi * (x[i] + x[(i + 1) % dim])));
  return V;
}

template <int dim>
double Manufactured<dim>::div_velocity(const Point<dim>& x) const {
  double d = 0.0;
  for (int i = 0; i < dim; ++i) {
    // ∂_i sin(π(x_i + x_{i+1})) = π cos(...), twice that when i + 1 ≡ i (1D).
    const double m = (i + 1) % dim == i ? 2.0 : 1.0;
    d += p_.v[i] * p_.beta * m * pi * std::cos(pi * (x[i] + x[(i + 1) % dim]));
  }
  return d;
}

template <int dim>
std::array<double, dim> Manufactured<dim>::flux(double u, const Point<dim>& x) const {
  auto V = velocity(x);
  for (double& c : V) c *= f_.f(u);
  return V;
}

template <int dim>
std::array<double, dim> Manufactured<dim>::dflux_du(double u, const Point<dim>& x) const {
  auto V = velocity(x);
  for (double& c : V) c *= f_.df(u);
  return V;
}

template <int dim>
double Manufactured<dim>::residual(const Point<dim>& x, double t) const {
  // div_x[V(x) f(u(x, t))] = (div V) f(u) + f'(u) V·∇u.
  const double ue = u(x, t);
  const auto V = velocity(x);
  const auto g = grad_u(x, t);
  double adv = 0.0;
  for (int i = 0; i < dim; ++i) adv += V[i] * g[i];
  return du_dt(x, t) + div_velocity(x) * f_.f(ue) + f_.df(ue) * adv;
}

template <int dim>
double Manufactured<dim>::source(double uu, const Point<dim>& x, double t) const {
  return residual(x, t) + p_.lambda * (u(x, t) - uu);
}

namespace {

template <int dim>
class ManufacturedField final : public Field<dim> {
 public:
  ManufacturedField(std::shared_ptr<const Manufactured<dim>> m, bool source)
      : m_(std::move(m)), source_(source) {}
  double operator()(const Point<dim>& x, double t) const override {
    return source_ ? m_->residual(x, t) : m_->u(x, t);
  }

 private:
  std::shared_ptr<const Manufactured<dim>> m_;
  bool source_;
};

template <int dim>
std::shared_ptr<const Manufactured<dim>> build(const ParamReader& r, const Problem& problem) {
  if (!problem.advection.kind.empty() && problem.advection.kind != "none")
    throw ParameterError("advection", "\"none\" for exact kind manufactured");
  ManufacturedParams p;
  p.base = r.number("base", p.base);
  p.amplitude = r.number("amplitude", p.amplitude);
  p.speed = r.number("speed", p.speed);
  p.lambda = r.number("lambda", p.lambda);
  if (p.lambda < 0) throw ParameterError("lambda", "a number >= 0");
  if (problem.velocity_field.kind.empty()) {
    const auto V = flux_velocity<dim>(problem);
    p.v.assign(V.begin(), V.end());
    p.beta = 0.0;
  } else if (problem.velocity_field.kind == "sine-modulated") {
    ParamReader q(problem.velocity_field.params);
    p.v = q.vector("v", dim, std::vector<double>(dim, 1.0));
    p.beta = q.number("beta", 0.5);
    q.finish();
  } else {
    throw ParameterError("velocity_field", "\"sine-modulated\" or none for exact kind manufactured");
  }
  return std::make_shared<Manufactured<dim>>(p, make_flux(problem.flux));
}

}  // namespace

template <int dim>
std::shared_ptr<const Manufactured<dim>> make_manufactured(const Spec& exact,
                                                           const Problem& problem) {
  if (exact.kind != "manufactured") throw ParameterError("kind", "\"manufactured\"");
  ParamReader r(exact.params);
  auto m = build<dim>(r, problem);
  r.finish();
  return m;
}

template <int dim>
std::unique_ptr<Field<dim>> make_manufactured_source(const Spec& exact,
                                                     const Problem& problem) {
  return std::make_unique<ManufacturedField<dim>>(make_manufactured<dim>(exact, problem), true);
}

template <int dim>
std::unique_ptr<Field<dim>> make_manufactured_exact(const ParamReader& r,
                                                    const Problem& problem) {
  return std::make_unique<ManufacturedField<dim>>(build<dim>(r, problem), false);
}

SPHCONV_INSTANTIATE_MAKER(make_manufactured_exact)
template class Manufactured<1>;
template class Manufactured<2>;
template class Manufactured<3>;
#define SPHCONV_INSTANTIATE(d)                                                        \
  template std::shared_ptr<const Manufactured<d>> make_manufactured<d>(const Spec&,   \
                                                                       const Problem&); \
  template std::unique_ptr<Field<d>> make_manufactured_source<d>(const Spec&, const Problem&);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv::reference
