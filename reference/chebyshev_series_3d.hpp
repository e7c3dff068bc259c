// Trivariate Chebyshev series on [−1, 1]³, P = Σ a_klq T_k(x) T_l(y) T_q(z)
// stored a[(k m + l) m + q] with m = degree + 1: the algebra the 3D fixed rule
// of chebyshev_cell.hpp needs, done on the coefficients so that no field is
// evaluated again once a cell is sampled.
//
// ∫|P| is the hard part (the integrand of ∫|c − u| has a kink on the level
// surface P = 0).  abs_integral_3d splits the cube into octants (P re-expanded
// on each, exact up to round-off) until every piece is one of:
//   – P of one sign (bounded by its coefficients): ∫|P| = |∫P|, closed form;
//   – P strictly monotone along an axis a, and on each face x_a = ±1 the face
//     polynomial of one sign or strictly monotone along a second axis e.  Then
//     every line along a holds at most one root of P, and
//       F(x_b, x_e) = ∫ |P| dx_a  (closed form from the antiderivative)
//     is analytic except on the curves where that root leaves through a face,
//     {P(x_b, ±1, x_e) = 0}: graphs x_e = φ(x_b) by the face's monotonicity,
//     which each line x_b = const meets once (the inner splits) and which
//     leave the square where P = 0 on an edge x_a = ±1, x_e = ±1 (the outer
//     splits, roots of four univariate series).  Both remaining integrals are
//     Gauss–Kronrod over analytic pieces.
// A piece that is none of these after `depth` halvings returns nullopt: the
// caller falls back to the adaptive path (a level surface through a point
// where ∇P vanishes, within round-off of the level).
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
