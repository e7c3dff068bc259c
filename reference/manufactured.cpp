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
Manufactured<dim>::Manufactured(ManufacturedParams p, ScalarFlux f, VelocityModel<dim> v)
    : p_(std::move(p)), f_(std::move(f)), v_(std::move(v)) {}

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
  return v_.V(x);
}

template <int dim>
double Manufactured<dim>::div_velocity(const Point<dim>& x) const {
  return v_.div(x);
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

// The scene's flux velocity V(x) (see manufactured.hpp for the formulas).
template <int dim>
VelocityModel<dim> velocity_model(const Problem& problem) {
  const Spec& vf = problem.velocity_field;
  ParamReader q(vf.params);
  VelocityModel<dim> m;
  if (vf.kind.empty() || vf.kind == "none") {
    const auto V = flux_velocity<dim>(problem);
    m.V = [V](const Point<dim>&) { return V; };
    m.div = [](const Point<dim>&) { return 0.0; };
  } else if (vf.kind == "sine") {
    const double A = q.number("amplitude");
    double lo = 0.0, L = 1.0;
    auto it = problem.domain.params.find("lo");
    auto jt = problem.domain.params.find("hi");
    if (it != problem.domain.params.end() && jt != problem.domain.params.end()) {
      const auto* l = std::get_if<std::vector<double>>(&it->second);
      const auto* h = std::get_if<std::vector<double>>(&jt->second);
      if (l && h && !l->empty() && !h->empty()) lo = (*l)[0], L = (*h)[0] - lo;
    }
    const double k = 2 * pi / L;
    m.V = [A, lo, k](const Point<dim>& x) {
      std::array<double, dim> V{};
      V[0] = A * std::sin(k * (x[0] - lo));
      return V;
    };
    m.div = [A, lo, k](const Point<dim>& x) { return A * k * std::cos(k * (x[0] - lo)); };
  } else if (vf.kind == "rotation" && dim == 2) {
    const double w = q.number("omega", 1.0);
    const auto c = q.point<dim>("center", Point<dim>{});
    m.V = [w, c](const Point<dim>& x) {
      std::array<double, dim> V{};
      V[0] = -w * (x[1] - c[1]);
      V[1] = w * (x[0] - c[0]);
      return V;
    };
    m.div = [](const Point<dim>&) { return 0.0; };
  } else {
    throw ParameterError("velocity_field", "none, sine or rotation (2D) for exact kind manufactured");
  }
  q.finish();
  return m;
}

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
  return std::make_shared<Manufactured<dim>>(p, make_flux(problem.flux),
                                             velocity_model<dim>(problem));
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
