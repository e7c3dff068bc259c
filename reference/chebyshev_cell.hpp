// The fixed-rule path of the cell quadrature: a cell on which the field has
// no break is sampled once on a tensor grid of Chebyshev points, and every
// integral the caller asks of it (∫u, ∫|c − u|, ∫(c − u)²) is taken in
// closed form from the interpolant's Chebyshev series, with no further
// evaluation of the field.
//
// Why it is exact enough: on a cell where u is analytic, the Chebyshev
// coefficients decay geometrically, and the last ones, times their decay,
// estimate the interpolation error; the rule is accepted only when that is
// below kChebyshevTail × max|u| (else the caller takes the adaptive path of
// quadrature.cpp).  ∫|c − u| is split at the roots of P = c: in 1D all of
// them (sampling of P and P', refined to round-off); in 2D only where P is
// strictly monotone along one axis (one root per line, found on the
// polynomial; the outer integrand is then smooth between the points where
// the level curve leaves through the cell's sides, which are split at) or
// where P − c has one sign, with up to three levels of quadrants where
// neither holds; in 3D on octants of one sign or monotone along an axis
// (chebyshev_series_3d.hpp).  Cells these do not resolve (a level set
// through a critical point of u, within round-off of the level) and other p
// return nullopt.
//
// Polar cells (polar.hpp) are boxes in (r, θ) with the measure r dr dθ
// (Measure::radial, axis 0 = r): u(r, θ) is as analytic there as in x, and
// the weight r, linear in r, is taken exactly — ∫ P r, ∫ (P − c)² r from the
// series, ∫ |P − c| r = ∫ |(P − c) r| (r ≥ 0 has no roots inside) from the
// series of the product, one degree higher in r.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

// The interpolation error (relative to max|u| on the grid) below which the
// interpolant stands for u.
inline constexpr double kChebyshevTail = 1e-15;

// What a cell's integrals are taken against: dx, or (2D, polar cells in
// (r, θ) coordinates) r dr dθ with r the coordinate of axis 0.
enum class Measure { plain, radial };

template <int dim>
class ChebyshevCell {
 public:
  // Samples u on `cell` at time t unless the field lists a break there (on
  // the cell's corner lines, grid lines, or the outer axis's section
  // breaks: the questions the adaptive path asks).
  ChebyshevCell(const Field<dim>& u, const Box<dim>& cell, double t,
                Measure measure = Measure::plain);

  // Whether the interpolant stands for u on the cell (no break, and its
  // coefficients converged).
  bool ok() const { return ok_; }
  int degree() const { return n_; }  // of the interpolant per axis (0 before sampling)

  // ∫_B u (requires ok()).
  double integral() const;

  // ∫_B |c − u|^p for p = 1 or 2, or nullopt where this path cannot take it.
  std::optional<double> deviation(double c, double p) const;

 private:
  bool sample(const Field<dim>& u, double t, int n);
  std::optional<double> abs_deviation(double c) const;

  // ∫_{−1}^{1} T_k w along axis 0, w the measure's weight (1 or r(s)).
  double axis0_integral(int k) const;
  // ∫_{−1}^{1} T_k T_l w along axis 0.
  double axis0_product(int k, int l) const;

  Box<dim> cell_;
  Measure measure_ = Measure::plain;
  double rm_ = 1.0, hr_ = 0.0;  // r(s) = rm + hr s on axis 0 (radial), else w = 1
  bool ok_ = false;
  int n_ = 0;                 // polynomial degree per axis
  std::vector<double> f_;     // u on the grid, f[(i0 (n + 1) + i1) (n + 1) + i2] (3D), f[i0 (n + 1) + i1] (2D), f[i] (1D)
  std::vector<double> a_;     // coefficients, in the same layout
  double scale_ = 0.0;        // max |u| on the grid
};

// Chebyshev series on [−1, 1] (coefficients a_k of T_k, a_0 not halved).
namespace chebyshev {
const std::vector<double>& cos_table(int n);  // cos(π i / n), i < 2n
// The coefficients of the interpolant through f_j = f(cos(π j / n)), j = 0..n.
std::vector<double> coefficients(const std::vector<double>& f);
double value(const std::vector<double>& a, double x);
// Coefficients of an antiderivative (degree + 1), returned or written into A
// (its capacity reused; A must not be a).
std::vector<double> antiderivative(const std::vector<double>& a);
void antiderivative(const std::vector<double>& a, std::vector<double>& A);
std::vector<double> derivative(const std::vector<double>& a);
double integral(const std::vector<double>& a);  // ∫_{-1}^{1}
double t_integral(std::size_t m);                 // ∫_{-1}^{1} T_m
double t_product(std::size_t k, std::size_t l);   // ∫_{-1}^{1} T_k T_l
double square_integral(const std::vector<double>& a);  // ∫_{-1}^{1} P²
// The roots of P in the open interval (lo, hi) ⊂ [−1, 1], sorted, with the
// pairs around an extremum that sampling steps over.
std::vector<double> roots(const std::vector<double>& a, double lo, double hi);
// ∫_{lo}^{hi} |P|, split at those roots.
double abs_integral(const std::vector<double>& a, double lo, double hi);
// |a_0| − Σ_{i>0} |a_i| for the coefficients of a series in any number of
// variables: positive when P has one sign on the cube (|T_k| ≤ 1).
double sign_margin(const std::vector<double>& a);
// sign_margin of ∂P/∂x_axis for a bivariate series (a[k m + l]): positive
// when P is strictly monotone along that axis on the square.
double monotone_margin_2d(const std::vector<double>& a, int m, int axis);
// ∫_{-1}^{1} |P| for P with at most one root in (−1, 1) (P monotone): from
// the antiderivative, split at the root of a sign change between the ends.
double monotone_abs_integral(const std::vector<double>& a);
// (P(−1), P(1)) = (Σ (−1)^k a_k, Σ a_k).
std::pair<double, double> end_values(const std::vector<double>& a);
// P(x) and P′(x) by Clenshaw's recurrence and its derivative (b_k = a_k +
// 2x b_{k+1} − b_{k+2}, d_k = 2 b_{k+1} + 2x d_{k+1} − d_{k+2}): no
// derivative series to build.
std::pair<double, double> value_and_slope(const std::vector<double>& a, double x);
// The root in (−1, 1) of a monotone P with P(−1) = lo and P(1) = hi of
// opposite signs: Newton's method from the secant point, each step kept
// inside the bracket the signs maintain (bisection where it would leave),
// until Newton's step is a few ulps.  Written out (not toms748_solve, as
// elsewhere) because it runs once for every line of every 3D level-split
// cell, and with P′ from the same recurrence it takes 3–4 evaluations
// where the bracketing solver took ~10.  evaluations: how many it took.
double monotone_root(const std::vector<double>& a, double lo, double hi, int* evaluations = nullptr);
// Whether the coefficients a of a degree-n interpolant (dim = 1: a[k]; dim =
// 2: a[k0 (n + 1) + k1]; dim = 3: a[(k0 (n + 1) + k1) (n + 1) + k2])
// converged to kChebyshevTail × scale.
bool converged(const std::vector<double>& a, int n, int dim, double scale);
// For coefficients of degree n that have not converged: the smallest even
// degree between n + 2 and `below` − 2 at which they would, were their last
// bands to go on decaying as they do (by tail/before every two degrees); 0 if
// none (no geometric decay yet, or too slow).  A guess: the interpolant of
// that degree is then tested by converged like any other.
int predicted_degree(const std::vector<double>& a, int n, int dim, double scale, int below);
}  // namespace chebyshev

}  // namespace sphconv::reference
