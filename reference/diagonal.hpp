// The decoupling of F = (f(u), f(u)) along the diagonals (issue 12).
//
// With s = (x + y)/2 and c = x − y, f(u)_x + f(u)_y = f(u)_s, so on each line
// x − y = c the problem is the 1D conservation law u_t + f(u)_s = 0 in s, and
// the 2D entropy solution is the family of 1D entropy solutions, line by line.
//
// For four-quadrant data (quadrants.hpp) every line carries two jumps: with
// sm = (cx + cy)/2, z = s − sm, g = c − (cx − cy) and γ = |g|, the data on the
// line are sw | m | ne with jumps at z = ∓γ/2, m = se for g > 0 and nw for
// g < 0.  The line problem is invariant under (z, γ, t) -> λ (z, γ, t), so its
// breaks are z = α(t) + β γ + κ(t) √γ with coefficients that change only at
// γ = γ1 t (the two Riemann problems' waves meet) and γ = γ2 t (a Burgers shock
// eats the last of a fan):
//
//   γ ≥ γ1 t, any flux: the two Riemann solutions (riemann.hpp) side by side;
//   γ < γ1 t, Burgers: the closed forms of the interaction: two shocks merge;
//     a shock runs into a fan and its position follows
//     dX/dt = (u_fan(X) + u_other)/2, i.e. X − x_fan − u_other t ∝ √t;
//   γ < γ1 t, any other flux: not solved (evaluating there throws).
//
// The breaks of the 2D field along any line are then the roots of
// z(r) = α + β γ(r) + κ √γ(r) on each piece of the line where the side and the
// regime are fixed, a linear or (in √γ) quadratic equation: exact, no search.
#pragma once

#include <vector>

#include "reference/flux.hpp"
#include "reference/quadrants.hpp"
#include "reference/riemann.hpp"

namespace sphconv::reference {

class DiagonalQuadrants final : public Field<2> {
 public:
  // burgers: the flux is f = u²/2 (the closed forms past interactions apply).
  DiagonalQuadrants(const QuadrantStates& q, const ScalarFlux& f, bool burgers);

  double operator()(const Point<2>& x, double t) const override;
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override;
  // Adds the junctions of break curves (on the diagonal, at γ = γ1 t, γ2 t)
  // and the points where a curved (√γ) shock is tangent to the inner lines.
  std::vector<double> section_breaks(const Point<2>& x0, int axis,
                                     const Box<2>& cell, double t) const override;
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a,
                                  double b, double t) const override;
  // Polar cells are not supported: these throw rather than answer "none".
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a, double b,
                                 double t) const override;
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override;

  // The line problem of one side (g > 0: middle state se; g < 0: nw), in z
  // and γ = |g|.  Public for the tests.
  struct Curve {
    double alpha, beta, kappa;  // z = alpha + beta γ + kappa √γ
  };
  struct Side {
    double a, m, b;             // sw, middle, ne
    RiemannSolution left, right;  // a | m at z = −γ/2, m | b at z = +γ/2
    bool interact = false;      // the waves meet: γ1 > 0
    double gamma1 = 0.0;        // waves meet at t* = γ / gamma1
    double gamma2 = 0.0;        // Burgers: a shock absorbs a whole fan at γ / gamma2 (0: never)
    enum class Kind { none, shocks, fan_shock, shock_fan } kind = Kind::none;
  };
  double line_value(const Side& s, double z, double gamma, double t) const;
  std::vector<Curve> curves(const Side& s, double gamma, double t) const;
  const Side& side(bool positive) const { return positive ? pos_ : neg_; }

 private:
  Side make_side(double a, double m, double b) const;
  // Regime boundaries γ of side s at t (sorted, > 0).
  std::vector<double> regime_edges(const Side& s, double t) const;

  QuadrantStates q_;
  ScalarFlux f_;
  bool burgers_;
  double c0_, sm_;
  Side pos_, neg_;
};

}  // namespace sphconv::reference
