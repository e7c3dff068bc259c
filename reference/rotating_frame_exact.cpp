// Exact kinds "rotating-translation" and "rotating-plane-wave": the two
// solutions of the rotating frame F = Σ_j V_j(t) f_j(u), V_j(t) = R(ω_j t) V_j⁰
// (velocity_field "rotating"; a constant velocity is ω_j = 0), that hold for
// any data resp. any plane wave.  (u = v(R(−ωt)x, t) for the non-rotating
// solution v does not: docs/scheme.md, "The rotating frame".)
//
// rotating-translation, every f_j = u: u_t + V(t)·∇u = 0 with V = Σ_j V_j(t)
// independent of x, so u(x, t) = u0(x − X(t)), X(t) = Σ_j ∫_0^t R(ω_j s) V_j⁰ ds,
// ∫_0^t R(ωs) ds = [[S, −C], [C, S]], S = sin(ωt)/ω, C = (1 − cos ωt)/ω
// (the z part of V⁰ in 3D moves as t V⁰_z).
//
// rotating-plane-wave, every f_j one f and u0 = P(w·x − shift): u = W(w·x, t)
// solves W_t + c(t) f(W)_ξ = 0, c(t) = w·Σ_j V_j(t), so W(ξ, t) = W₁(ξ, τ(t))
// with τ = ∫_0^t c = w·X(t) and W₁ the one-term solution of W_τ + f(W)_ξ = 0
// (Riemann, Lax–Oleinik).  For an entropy solution this needs c of one sign
// σ on [0, t]: then W₁ is the solution with flux σ f at time |τ|.  Where c
// changes sign, a shock formed while τ grew is not undone as τ shrinks, so
// the time reparametrisation fails (except for linear f, where it holds for
// any τ).  With one ω for all rotating terms, c = a + p cos ωt + q sin ωt
// and its sign changes are found in closed form; a scene whose t_end lies
// past the first one is refused, and evaluating past it throws.
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial.hpp"
#include "reference/rotating_frame.hpp"
#include "reference/translated.hpp"

namespace sphconv::reference {
namespace {

template <int dim>
struct TermMotion {
  Spec flux;
  Point<dim> v0{};
  double omega = 0.0;
};

// The problem's terms (one term: its flux, velocity, velocity_field), each
// with a constant or rotating velocity.
template <int dim>
std::vector<TermMotion<dim>> term_motions(const Problem& problem, const std::string& kind) {
  std::vector<Problem::Term> terms = problem.terms;
  if (terms.empty()) terms.push_back({problem.flux, problem.velocity, problem.velocity_field});
  std::vector<TermMotion<dim>> out;
  for (const auto& t : terms) {
    TermMotion<dim> m;
    m.flux = t.flux;
    if (t.velocity_field.kind == "rotating") {
      ParamReader q(t.velocity_field.params);
      m.omega = q.number("omega");
      Point<dim> ones;
      ones.fill(1.0);
      m.v0 = q.point<dim>("velocity", ones);
      q.finish();
    } else if (t.velocity_field.kind.empty() || t.velocity_field.kind == "none") {
      Problem one;
      one.velocity = t.velocity;
      m.v0 = flux_velocity<dim>(one);
    } else {
      throw ParameterError("velocity_field", "\"rotating\" or a constant velocity in every term for exact kind " + kind);
    }
    out.push_back(m);
  }
  return out;
}

// ∫_0^t R(ωs) v ds (rotation in the (x0, x1) plane).
template <int dim>
Point<dim> rotated_integral(double omega, const Point<dim>& v, double t) {
  Point<dim> x;
  for (int i = 0; i < dim; ++i) x[i] = v[i] * t;
  if (dim >= 2 && omega != 0.0) {
    const double S = std::sin(omega * t) / omega;
    const double h = std::sin(0.5 * omega * t);
    const double C = 2 * h * h / omega;  // (1 − cos ωt)/ω without cancellation
    x[0] = S * v[0] - C * v[1];
    x[1] = C * v[0] + S * v[1];
  }
  return x;
}

template <int dim>
Point<dim> displacement(const std::vector<TermMotion<dim>>& terms, double t) {
  Point<dim> X{};
  for (const auto& m : terms) {
    const auto d = rotated_integral<dim>(m.omega, m.v0, t);
    for (int i = 0; i < dim; ++i) X[i] += d[i];
  }
  return X;
}

// u0(x − X(t)): Translated with velocity X(t) read at time 1.
template <int dim>
class RotatingTranslation final : public Field<dim> {
 public:
  RotatingTranslation(std::shared_ptr<const Field<dim>> u0, std::vector<TermMotion<dim>> terms, std::optional<Box<dim>> box)
      : u0_(std::move(u0)), terms_(std::move(terms)), box_(box) {}
  double operator()(const Point<dim>& x, double t) const override { return at(t)(x, 1.0); }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b, double t) const override {
    return at(t).breaks(x0, axis, a, b, 1.0);
  }
  std::vector<double> section_breaks(const Point<dim>& x0, int axis, const Box<dim>& cell, double t) const override {
    return at(t).section_breaks(x0, axis, cell, 1.0);
  }
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d, double a, double b, double t) const override {
    return at(t).line_breaks(p, d, a, b, 1.0);
  }
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a, double b, double t) const override {
    return at(t).arc_breaks(c, r, a, b, 1.0);
  }
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1, double t) const override {
    return at(t).radial_breaks(c, r0, r1, 1.0);
  }

 private:
  Translated<dim> at(double t) const { return Translated<dim>(u0_, displacement<dim>(terms_, t), box_); }
  std::shared_ptr<const Field<dim>> u0_;
  std::vector<TermMotion<dim>> terms_;
  std::optional<Box<dim>> box_;
};

// base(x, T(t)) for t <= until; T(t) = scale τ(t), τ = w·X(t).
template <int dim>
class Reparametrised final : public Field<dim> {
 public:
  Reparametrised(std::unique_ptr<Field<dim>> base, std::vector<TermMotion<dim>> terms, Point<dim> w, double scale,
                 double until)
      : base_(std::move(base)), terms_(std::move(terms)), w_(w), scale_(scale), until_(until) {}
  double operator()(const Point<dim>& x, double t) const override { return (*base_)(x, T(t)); }
  std::vector<double> breaks(const Point<dim>& x0, int axis, double a, double b, double t) const override {
    return base_->breaks(x0, axis, a, b, T(t));
  }
  std::vector<double> section_breaks(const Point<dim>& x0, int axis, const Box<dim>& cell, double t) const override {
    return base_->section_breaks(x0, axis, cell, T(t));
  }
  std::vector<double> line_breaks(const Point<dim>& p, const Point<dim>& d, double a, double b, double t) const override {
    return base_->line_breaks(p, d, a, b, T(t));
  }
  std::vector<double> arc_breaks(const Point<dim>& c, double r, double a, double b, double t) const override {
    return base_->arc_breaks(c, r, a, b, T(t));
  }
  std::vector<double> radial_breaks(const Point<dim>& c, double r0, double r1, double t) const override {
    return base_->radial_breaks(c, r0, r1, T(t));
  }

 private:
  double T(double t) const {
    if (t > until_)
      throw std::domain_error("rotating-plane-wave: c(t) = w·ΣV_j(t) changes sign at t = " + std::to_string(until_) +
                              " (the entropy solution is no longer a time change of the one-term one)");
    const auto X = displacement<dim>(terms_, t);
    double tau = 0.0;
    for (int i = 0; i < dim; ++i) tau += w_[i] * X[i];
    return scale_ * tau;
  }
  std::unique_ptr<Field<dim>> base_;
  std::vector<TermMotion<dim>> terms_;
  Point<dim> w_;
  double scale_, until_;
};

}  // namespace

std::pair<double, double> first_sign_change(double a, double p, double q, double omega) {
  const double inf = std::numeric_limits<double>::infinity();
  double sigma;
  if (a + p != 0.0) sigma = a + p > 0 ? 1 : -1;
  else if (q * omega != 0.0) sigma = q * omega > 0 ? 1 : -1;
  else if (p != 0.0) sigma = -p > 0 ? 1 : -1;  // c''(0) = −p ω²
  else sigma = a >= 0 ? 1 : -1;
  const double rho = std::hypot(p, q);
  if (omega == 0.0 || !(std::abs(a) < rho)) return {inf, sigma};  // no simple root
  const double psi = std::atan2(q, p), alpha = std::acos(-a / rho), P = 2 * std::numbers::pi / std::abs(omega);
  double first = inf;
  for (double theta : {psi + alpha, psi - alpha}) {
    double t = std::fmod(theta / omega, P);  // roots theta/ω + k P
    if (t < 0) t += P;
    if (t <= 1e-12 * P) t += P;  // the root at t = 0, where c(0) = 0
    first = std::min(first, t);
  }
  return {first, sigma};
}

template <int dim>
std::unique_ptr<Field<dim>> make_rotating_translation_exact(const ParamReader&, const Problem& problem) {
  auto terms = term_motions<dim>(problem, "rotating-translation");
  for (const auto& m : terms)
    if (m.flux.kind != "linear")
      throw ParameterError("flux", "\"linear\" in every term for exact kind rotating-translation (G = V⁰ u)");
  std::optional<Box<dim>> box;
  if (problem.periodic) {
    const auto d = read_domain(problem.domain, dim);
    if (d.shape != "interval" && d.shape != "box") throw ParameterError("periodic", "an interval or a box");
    box = domain_box<dim>(d);
  }
  return std::make_unique<RotatingTranslation<dim>>(make_initial<dim>(problem.initial), std::move(terms), box);
}

template <int dim>
std::unique_ptr<Field<dim>> make_rotating_plane_wave_exact(const ParamReader&, const Problem& problem) {
  auto terms = term_motions<dim>(problem, "rotating-plane-wave");
  for (const auto& m : terms)
    if (m.flux.kind != terms[0].flux.kind || m.flux.params != terms[0].flux.params)
      throw ParameterError("flux", "one flux f in every term for exact kind rotating-plane-wave (F = ΣV_j(t) f(u))");
  const auto plane = make_plane_initial<dim>(problem.initial);
  if (!plane) throw ParameterError("kind", "plane-wave [initial] data (sine, square, riemann, piecewise-constant, constant) "
                                           "for rotating-plane-wave");
  const auto w = plane->w();
  double ww = 0.0;
  for (double v : w) ww += v * v;
  // c(t) = a + p cos ωt + q sin ωt: a from the constant terms, (p, q) from
  // R(ωt) G⁰ = cos ωt G⁰ + sin ωt J G⁰ (J: rotation by π/2 in (x0, x1)).
  double a = 0.0, p = 0.0, q = 0.0;
  std::optional<double> omega;
  for (const auto& m : terms) {
    double wv = 0.0;
    for (int i = 0; i < dim; ++i) wv += w[i] * m.v0[i];
    if (m.omega == 0.0 || dim < 2) {
      a += wv;
      continue;
    }
    if (omega && *omega != m.omega)
      throw ParameterError("omega", "one ω for every rotating term for exact kind rotating-plane-wave (" +
                                        std::to_string(*omega) + " and " + std::to_string(m.omega) + ")");
    omega = m.omega;
    double wz = 0.0;
    for (int i = 2; i < dim; ++i) wz += w[i] * m.v0[i];
    a += wz;  // the z part does not turn
    p += w[0] * m.v0[0] + (dim >= 2 ? w[1] * m.v0[1] : 0.0);
    if constexpr (dim >= 2) q += -w[0] * m.v0[1] + w[1] * m.v0[0];
  }
  const bool linear = terms[0].flux.kind == "linear";
  auto [until, sigma] = first_sign_change(a, p, q, omega.value_or(0.0));
  if (linear) until = std::numeric_limits<double>::infinity(), sigma = 1.0;  // τ of either sign
  if (problem.t_end > until)
    throw ParameterError("kind", "c(t) = w·ΣV_j(t) of one sign on [0, t_end] for rotating-plane-wave with a nonlinear "
                                 "flux: it changes sign at t = " + std::to_string(until) + " < t_end = " +
                                 std::to_string(problem.t_end));
  // The one-term problem with w·V = σ, solved at time σ τ(t) >= 0.
  Problem one;
  one.flux = terms[0].flux;
  one.initial = problem.initial;
  one.domain = problem.domain;
  one.boundary = problem.boundary;
  one.periodic = problem.periodic;  // the one-term kind decides (lax-oleinik: periodic data)
  for (int i = 0; i < dim; ++i) one.velocity.push_back(sigma * w[i] / ww);
  const Params none;
  const char* base = linear ? "linear-advection" : problem.initial.kind == "riemann" ? "riemann" : "lax-oleinik";
  std::unique_ptr<Field<dim>> field;
  try {
    field = make_exact<dim>(Spec{base, none}, one);
  } catch (const ParameterError& e) {
    throw ParameterError(e.key(), e.expected() + " (rotating-plane-wave solves the one-term problem by " + base + ")");
  }
  return std::make_unique<Reparametrised<dim>>(std::move(field), std::move(terms), w, sigma, until);
}

SPHCONV_INSTANTIATE_MAKER(make_rotating_translation_exact)
SPHCONV_INSTANTIATE_MAKER(make_rotating_plane_wave_exact)

}  // namespace sphconv::reference
