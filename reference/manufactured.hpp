// A manufactured solution for (1) with a space-dependent flux and a source:
//
//   u_ex(x, t) = base + amplitude sin(2π(x_0 − c t)) Π_{i≥1} cos(π x_i),
//   F(u, x, t) = V(x) f(u), V the scene's flux velocity: [model] velocity
//     (constant), or velocity_field "sine" (V = A sin(2π(x_0 − lo_0)/L_0) e_0,
//     lo/L from the domain's first axis, default 0/1) or "rotation"
//     (V = ω(−(y − c_y), x − c_x), ω default 1, c default 0) — the same
//     formulas as the scene's fields, re-implemented here,
//   a = 0,
//   S(u, x, t) = R(x, t) + λ (u_ex(x, t) − u),
//   R = ∂_t u_ex + (div V) f(u_ex) + f'(u_ex) V·∇u_ex          (the residual),
//
// so that u_ex solves (1) exactly, with BLN datum b = u_ex on ∂Ω (attained,
// the solution being smooth).  λ >= 0 makes S depend on u (Lipschitz, as (1)
// allows) without changing the solution.  Everything is in closed form; the
// tests check R against a finite-difference residual of u_ex.
#pragma once

#include <array>
#include <functional>
#include <memory>

#include "reference/catalogue.hpp"
#include "reference/flux.hpp"

namespace sphconv::reference {

struct ManufacturedParams {
  double base = 0.5, amplitude = 0.25, speed = 1.0, lambda = 0.0;
};

// V(x) of F = V(x) f(u) and its divergence.
template <int dim>
struct VelocityModel {
  std::function<std::array<double, dim>(const Point<dim>&)> V;
  std::function<double(const Point<dim>&)> div;
};

template <int dim>
class Manufactured {
 public:
  Manufactured(ManufacturedParams p, ScalarFlux f, VelocityModel<dim> v);
  double u(const Point<dim>& x, double t) const;
  std::array<double, dim> grad_u(const Point<dim>& x, double t) const;
  double du_dt(const Point<dim>& x, double t) const;
  // V(x) of F = V f(u), and div V.
  std::array<double, dim> velocity(const Point<dim>& x) const;
  double div_velocity(const Point<dim>& x) const;
  // F(u, x, t) = V(x) f(u) and its u-derivative.
  std::array<double, dim> flux(double u, const Point<dim>& x) const;
  std::array<double, dim> dflux_du(double u, const Point<dim>& x) const;
  // R(x, t) and S(u, x, t) = R + λ (u_ex − u).
  double residual(const Point<dim>& x, double t) const;
  double source(double u, const Point<dim>& x, double t) const;
  double lambda() const { return p_.lambda; }  // −∂S/∂u
  // The BLN datum b = u_ex.
  double boundary_datum(const Point<dim>& x, double t) const { return u(x, t); }

 private:
  ManufacturedParams p_;
  ScalarFlux f_;
  VelocityModel<dim> v_;
};

// The manufactured problem named by an [exact] kind = "manufactured" table
// and the scene's problem: flux from problem.flux, V from
// problem.velocity_field or problem.velocity (above); exact params base,
// amplitude, speed, lambda.  Throws ParameterError on bad keys.
template <int dim>
std::shared_ptr<const Manufactured<dim>> make_manufactured(const Spec& exact,
                                                           const Problem& problem);

// The residual R(x, t) as a Field (what lib/ adds as S_0; S = R + λ(u_ex − u)).
template <int dim>
std::unique_ptr<Field<dim>> make_manufactured_source(const Spec& exact,
                                                     const Problem& problem);

}  // namespace sphconv::reference
