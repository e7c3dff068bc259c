// Cell integrals over a box clipped by a ball (3D), B ∩ D: the cell averages
// (36 i) and the error norms of (23) for lattice cells clipped to a ball.
//
// Why not the disc's way (clipped.hpp: the clip boundary as one more break of
// the adaptive engine of quadrature.cpp): in 3D every section of a cut cell
// is cut by a circle, so every level of the nested Gauss–Kronrod would
// bisect towards square-root ends; that took seconds per cell.  Here the
// geometry is resolved in closed form instead, and the integrand is assumed
// smooth in the cell (no Field::breaks; a field that lists one is refused
// with std::domain_error, since its breaks would need a 3D decomposition
// this file does not make):
//   z (about the centre) over the pieces between the critical heights, where
//     the section circle of radius s(z) = √(R² − z²) passes the cell's side
//     lines x = x0, x1, y = y0, y1 or its vertical edges, and the poles;
//   x over the pieces of the section rectangle ∩ disc, split where the
//     circle crosses y = y0, y1 and at x = ±s;
//   y between the limits max(y0, −√(s² − x²)) and min(y1, √(s² − x²)),
//     closed form.
// Each z and x piece takes Gauss–Legendre after the substitution
// v = a + (b − a)(3τ² − 2τ³), whose dv/dτ vanishes at both ends and turns
// the square-root behaviour at a critical height or a tangency into a smooth
// integrand in τ; y takes plain Gauss–Legendre (u is smooth on the line).
//
// ∫|c − u|^p (p not an even integer) where u − c changes sign on the cell's
// nodes: the level surface u = c is a kink of the integrand, and the rule
// is split along it: each y line at the roots of u = c (extremum_roots, as
// the box path), each section's x pieces where the level curve meets the
// section's boundary (the lines y = y0, y1 and the circle) or is tangent to
// the y lines (level_tangencies), each z piece where the level surface
// passes a corner of the section (a vertical edge of the cell, or the
// sphere's arc on a side plane x = x0, x1, y = y0, y1).  Not searched: the
// heights where the level surface is tangent to a plane z = const or its
// section tangent to the section's boundary (as the 3D box path leaves the
// tangencies of the level surface to the planes of axis 0).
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
// order n against 2n on the cut cells of the unit ball at h = 0.2 and 0.05,
// for a Gaussian of width 0.3 (∫u, ∫(c − u)², and ∫|c − u| through level
// crossings), agree to below 1e-12 |B ∩ D| max|u|.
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
