// Exact kind "sine-advection": u_t + div(a u) + div(V u) = 0 with the field
// a = A sin(2π (x_0 − lo)/L) e_0 of [model] advection = "sine" (the particles
// move with it) and F = V u (flux linear, constant V = V_0 e_0, V_0 = 0
// allowed), on a domain periodic in x_0.  The total speed
// c(x) = V_0 + A sin θ, θ = k (x_0 − lo), k = 2π/L, is steady, so u c is
// carried along X' = c:  u(x, t) = u0(X_0) c(X_0)/c(x).
//
// The foot X_0, by the closed form of ∫ dX/c (the antiderivatives below).
// V_0 = 0: tan(θ/2) = tan(θ_0/2) e^{kAt}, i.e. with q = e^{−kAt}
//   θ_0/2 = atan2(q sin(θ/2), cos(θ/2)),   ∂θ_0/∂θ = q/(cos²(θ/2) + q² sin²(θ/2))
// (c(X_0)/c(x) = ∂X_0/∂x then), e^{kAt} at the point of compression θ = π.
// |A| < |V_0| (no stagnation point): with α = A/V_0, s = √(1 − α²),
//   Φ(X) = ∫ dX/c = 2 ψ(θ/2)/(k V_0 s),  ψ(φ) = atan((tan φ + α)/s) + nπ
// on the branch n = floor((φ + π/2)/π) that makes ψ continuous and
// increasing; X_0 = Φ⁻¹(Φ(x) − t).
//
// Particles moved by a change their weights by ∂X/∂X(0) of a alone: at the
// point of compression by e^{−kAt} (10× at kAt = ln 10), the test of a
// variable smoothing length under compression (Remark 3.1).  Smooth data
// only (sine, sine-product, gaussian, constant): the field lists no breaks.
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

template <int dim>
class SineAdvected final : public Field<dim> {
 public:
  SineAdvected(std::shared_ptr<const Field<dim>> u0, double amplitude, double speed, double lo, double period)
      : u0_(std::move(u0)), A_(amplitude), V_(speed), lo_(lo), L_(period), k_(2.0 * pi / period) {}

  double operator()(const Point<dim>& x, double t) const override {
    Point<dim> foot = x;
    double factor = 1.0;  // c(X_0)/c(x)
    if (V_ == 0.0) {
      const double q = std::exp(-k_ * A_ * t);
      double half = 0.5 * k_ * (x[0] - lo_);
      half -= pi * std::floor(half / pi);  // θ/2 in [0, π)
      const double s = std::sin(half), c = std::cos(half);
      foot[0] = lo_ + 2.0 * std::atan2(q * s, c) / k_;
      factor = q / (c * c + q * q * s * s);
    } else {
      const double alpha = A_ / V_, s = std::sqrt(1.0 - alpha * alpha);
      const double phi = 0.5 * k_ * (x[0] - lo_);
      // ψ(φ) − k V_0 s t / 2 = ψ(φ_0).
      const double psi0 = psi(phi, alpha, s) - 0.5 * k_ * V_ * s * t;
      const double phi0 = psi_inverse(psi0, alpha, s);
      // The foot wrapped into the period: u0 is the data of one period
      // (a Gaussian is not periodic by itself).
      const double y = 2.0 * phi0 / k_;
      foot[0] = lo_ + (y - L_ * std::floor(y / L_));
      factor = (V_ + A_ * std::sin(2.0 * phi0)) / (V_ + A_ * std::sin(2.0 * phi));
    }
    return (*u0_)(foot, 0.0) * factor;
  }

 private:
  static double psi(double phi, double alpha, double s) {
    const double n = std::floor((phi + 0.5 * pi) / pi);
    return std::atan((std::tan(phi - n * pi) + alpha) / s) + n * pi;
  }
  static double psi_inverse(double psi, double alpha, double s) {
    const double n = std::floor((psi + 0.5 * pi) / pi);
    return std::atan(s * std::tan(psi - n * pi) - alpha) + n * pi;
  }

  std::shared_ptr<const Field<dim>> u0_;
  double A_, V_, lo_, L_, k_;
};

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_sine_advection_exact(const ParamReader&, const Problem& problem) {
  if (problem.advection.kind != "sine")
    throw ParameterError("advection", "\"sine\" for exact kind sine-advection");
  if (problem.flux.kind != "linear")
    throw ParameterError("flux", "\"linear\" for exact kind sine-advection");
  const auto V = flux_velocity<dim>(problem);  // refuses a velocity_field or terms
  for (int i = 1; i < dim; ++i)
    if (V[i] != 0.0) throw ParameterError("velocity", "V_0 e_0 (zero off axis 0) for exact kind sine-advection");
  const double V0 = V[0];
  if (!problem.periodic) throw ParameterError("periodic", "true for exact kind sine-advection");
  const std::string& kind = problem.initial.kind;
  if (kind != "sine" && kind != "sine-product" && kind != "gaussian" && kind != "constant")
    throw ParameterError("kind", "[initial] sine, sine-product, gaussian or constant for exact kind "
                                 "sine-advection (smooth data: the solution lists no breaks), not '" +
                                     kind + "'");
  ParamReader q(problem.advection.params);
  const double A = q.number("amplitude");
  q.finish();
  if (V0 != 0.0 && !(std::abs(A) < std::abs(V0)))
    throw ParameterError("amplitude", "|amplitude| < |velocity[0]| (no stagnation point of a + V) or "
                                      "velocity zero, for exact kind sine-advection");
  const auto d = read_domain(problem.domain, dim);
  const Box<dim> box = domain_box<dim>(d);
  return std::make_unique<SineAdvected<dim>>(make_initial<dim>(problem.initial), A, V0, box.lo[0],
                                             box.hi[0] - box.lo[0]);
}

SPHCONV_INSTANTIATE_MAKER(make_sine_advection_exact)

}  // namespace sphconv::reference
