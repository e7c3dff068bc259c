// Trivariate Chebyshev series on [−1, 1]³, P = Σ a_klq T_k(x) T_l(y) T_q(z)
// stored a[(k m + l) m + q] with m = degree + 1: the algebra the 3D fixed rule
// of chebyshev_cell.hpp needs, done on the coefficients so that no field is
// evaluated again once a cell is sampled.
//
// ∫|P| is the hard part (the integrand of ∫|c − u| has a kink on the level
// surface P = 0).  abs_integral_3d splits the cube into octants (P re-expanded
// on each, exact up to round-off) until every piece is one of:
//   – P of one sign (bounded by its coefficients): ∫|P| = |∫P|, closed form;
//   – P strictly monotone along an axis a (its derivative bounded away from
//     0 by its coefficients).  Then every line along a holds at most one
//     root of P, and
//       F(x_b, x_e) = ∫ |P| dx_a  (closed form from the antiderivative)
//     is analytic except on the curves where that root leaves through a face,
//     {P(x_b, ±1, x_e) = 0}.  The inner integral in x_e is split at every
//     root of the face series on its line; the outer one in x_b where a
//     face curve leaves the square (the roots of P on the four edges
//     x_a = ±1, x_e = ±1) and where it is tangent to the lines x_b = const
//     (level_tangencies on the face series; skipped where a face is of one
//     sign or monotone along x_e, which has none).  Both are Gauss–Kronrod
//     21 over analytic pieces; e is chosen so that the faces need no
//     tangency search where possible.
// A piece that is none of these after `depth` halvings, or whose
// Gauss–Kronrod estimate misses its tolerance, returns nullopt: the caller
// falls back to the adaptive path (a level set through a point where ∇P
// vanishes, within round-off of the level: tests/reference/
// chebyshev_cell_3d_test.cpp, LevelThroughTheCriticalPoint…).
#pragma once

#include <optional>
#include <vector>

namespace sphconv::reference::chebyshev {

// ∫_{[−1,1]³} P.
double integral_3d(const std::vector<double>& a, int m);
// ∫_{[−1,1]³} P².
double square_integral_3d(const std::vector<double>& a, int m);
// ∫_{[−1,1]³} |P|, or nullopt (see above).  scale: a bound on |P| on the
// cube, the unit of the absolute tolerances.
std::optional<double> abs_integral_3d(const std::vector<double>& a, int m, double scale, int depth);

// The coefficients of the interpolant through f on the tensor grid of
// Chebyshev points cos(π i / n), f[(i0 m + i1) m + i2].
std::vector<double> coefficients_3d(const std::vector<double>& f, int m);

}  // namespace sphconv::reference::chebyshev
