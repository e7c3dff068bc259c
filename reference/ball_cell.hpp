// Cell integrals over a box clipped by a ball (3D), B ∩ D: the cell averages
// (36 i) and the error norms of (23) for lattice cells clipped to a ball.
//
// Why not the disc's way (clipped.hpp: the clip boundary as one more break of
// the adaptive engine of quadrature.cpp): in 3D every section of a cut cell
// is cut by a circle, so every level of the nested Gauss–Kronrod would
// bisect towards square-root ends; that took over a second per cell.  Here the
// geometry is resolved in closed form instead, and the integrand is assumed
// smooth in the cell (no Field::breaks; a field that lists one is refused
// with std::domain_error, since its breaks would need a 3D decomposition
// this file does not make):
//   z (about the centre) over the pieces between the critical heights, where
//     the section circle of radius s(z) = √(R² − z²) passes the cell's side
//     lines x = x0, x1, y = y0, y1 or its vertical edges, and the poles, in
//     z = R cos φ (s = R sin φ is analytic: √(R² − z²) has a branch point
//     just beyond a piece near a pole);
//   x over the pieces of the section rectangle ∩ disc, split where the
//     circle crosses y = y0, y1 and at x = ±s, in x = s cos θ where a y
//     limit is the circle (√(s² − x²) = s sin θ: in x its branch point at
//     ±s lies just beyond the piece at heights near a critical one);
//   y between the limits max(y0, −√(s² − x²)) and min(y1, √(s² − x²)),
//     closed form.
// Every piece takes Gauss–Legendre, the φ pieces after the substitution
// v = a + (b − a)(3τ² − 2τ³), whose dv/dτ vanishes at both ends and turns
// the power behaviour (s − d)^(3/2) of the section's area at a critical
// height into a smooth integrand in τ.
//
// ∫|c − u|^p (p not 2 or 4) where u − c changes sign on the cell's nodes:
// the level surface u = c is a kink of the integrand, and the rule is split
// along it: each y line at the roots of u = c (sampled on the line's own
// nodes), each section's x pieces where the level curve meets the section's
// boundary (the lines y = y0, y1 and the circle) or is tangent to the y
// lines (level_tangencies), each z piece where the level surface passes a
// corner of the section (a vertical edge of the cell, or the sphere's arc
// on a side plane) and where it is tangent to a plane z = const, along a
// side face, along the sphere or inside (the last by a nested Brent search
// for the critical value of u on the plane).  The tangency searches run
// only where the derivative they need to vanish (∂u/∂x, ∂u/∂y, ∂u/∂θ)
// changes sign on a grid of the cell; sampling can miss root pairs closer
// than its step, as everywhere in reference/.
#pragma once

#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

struct BallShape {
  Point<3> center{};
  double radius = 0.0;
};

// The Gauss–Legendre order per piece and axis.  Chosen by the convergence
// check of tests/reference/ball_cell_test.cpp (BallCell.OrderConverged):
// order 16 against 32 on the cut cells of a unit ball at h = 0.2 and 0.05,
// for a Gaussian of width 0.3 (∫u, ∫(c − u)², and ∫|c − u| through level
// crossings), agree to 2e-14 |B ∩ D| max|u| (order 12: 2e-12 for the
// volumes, 8 against 60: 1e-8).
inline constexpr int kBallOrder = 16;

enum class BallCut { inside, cut, outside };

// Whether the closed box lies in the open ball, meets it, or misses it.
BallCut classify(const Box<3>& cell, const BallShape& ball);

// |B ∩ D|.
double ball_cell_volume(const Box<3>& cell, const BallShape& ball, int order = kBallOrder);

// ∫_{B ∩ D} u(x, t) dx (B cut by the ball's sphere; see classify).
double ball_cell_integral(const Field<3>& u, const Box<3>& cell, const BallShape& ball, double t,
                          int order = kBallOrder);

// ∫_{B ∩ D} |c − u|^p for each p of ps, from one sampling of the cell where
// no p needs the level-split rule.
std::vector<double> ball_cell_deviations(const Field<3>& u, const Box<3>& cell, const BallShape& ball,
                                         double t, double c, const std::vector<double>& ps,
                                         int order = kBallOrder);

// The number of field evaluations of the last ball_cell_* call of this
// thread (what the cost test measures).
long ball_cell_evaluations();
// The number of z pieces of this thread so far searched for an interior
// tangency of the level surface to the planes z = const (the costly search,
// where ∂u/∂x and ∂u/∂y both change sign in the cell).
long ball_cell_interior_searches();

}  // namespace sphconv::reference
