// Box-cell integrals of a plane wave u(x, t) = P(w·x − c, t) (profile.hpp) in
// 2D and 3D as 1D integrals, exactly: for a box B,
//     ∫_B g(P(w·x − c)) dx = ∫ g(P(ξ)) L_B(ξ) dξ,
// L_B(ξ) the (d − 1)-measure of the slice {x ∈ B : w·x − c = ξ} over |w|: the
// density of ξ for x uniform on B times |B|, i.e. the convolution of the boxes
// [0, |w_i| h_i] / |w_i| (one per axis with w_i ≠ 0, times h_i for the
// others), a piecewise polynomial of degree m − 1 (m axes with w_i ≠ 0) with
// kinks at the ξ of the cell's corners.  The ξ-range is split there and at the
// profile's breaks; on each piece P is analytic and its Chebyshev
// interpolant, accepted by the tail test of the fixed cell rule
// (chebyshev::converged: below kChebyshevTail × max|P|), stands for it.  Then
//   ∫ P L and ∫ (c − P)² L are polynomials of degree ≤ 2n + 2 on the piece,
//     integrated exactly by Gauss–Legendre with n + 2 points;
//   ∫ |c − P| L is split at the roots of the interpolant = c (L ≥ 0), each
//     part a polynomial integrated exactly by Gauss–Legendre.
// So this is the fixed rule of chebyshev_cell.hpp, in the one variable the
// field depends on.  A piece whose interpolant does not converge at degree
// 64 is sampled again 16 ulps inside its ends (a jump of value() an ulp off
// its listed break), then bisected (a few levels); if that fails, or p is
// neither 1 nor 2, the caller takes the general path (quadrature.hpp).
//
// Lattice cells share ξ-ranges (all cells along a diagonal for w = (1, 1)),
// so a piece's interpolant and its values at the Gauss nodes are cached by
// the piece's ends: the profile is sampled once per distinct piece, not per
// cell.  The cache belongs to one PlaneWaveCells object (one profile, one t).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "reference/field.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {

template <int dim>
class PlaneWaveCells {
 public:
  // The plane wave u is, or null.
  static const PlaneWave<dim>* of(const Field<dim>& u) { return dynamic_cast<const PlaneWave<dim>*>(&u); }

  PlaneWaveCells(const PlaneWave<dim>& u, double t);

  // Whether this object serves u at t (the same profile, w, shift, and t).
  bool serves(const PlaneWave<dim>& u, double t) const;

  // ∫_B u, or nullopt where this path does not apply.
  std::optional<double> integral(const Box<dim>& cell);
  // ∫_B |c − u|^p for each p of ps (each 1 or 2), or nullopt.
  std::optional<std::vector<double>> deviations(const Box<dim>& cell, double c, const std::vector<double>& ps);

 private:
  struct Piece {
    double a = 0.0, b = 0.0;   // the piece [a, b] in ξ
    double ia = 0.0, ib = 0.0; // where it was interpolated: [a, b], or 16 ulps inside
    std::vector<double> coef;  // Chebyshev coefficients of P on [ia, ib] mapped to [−1, 1]
    double to_unit(double xi) const { return (xi - 0.5 * (ia + ib)) / (0.5 * (ib - ia)); }
    double value(double xi) const;
    std::vector<double> at_gauss;  // P at the Gauss nodes of gauss(n + 2)
    double lo = 0.0, hi = 0.0;     // bounds of P on the piece: a0 ∓ Σ|a_k|
  };
  // The weight L_B of a cell, from its corners.
  struct Weight {
    double lo = 0.0;                // ξ at the lowest corner
    std::vector<double> widths;     // |w_i| h_i for w_i ≠ 0
    double factor = 1.0;            // Π_{w_i = 0} h_i / Π_{w_i ≠ 0} |w_i|
    double operator()(double xi) const;
    std::vector<double> kinks() const;  // lo + Σ_{S} widths, sorted
  };
  std::optional<Weight> weight(const Box<dim>& cell) const;
  // The converged pieces covering [a, b] (appended), false if one is not.
  bool pieces(double a, double b, int depth, std::vector<const Piece*>& out);
  const Piece* piece(double a, double b);  // cached; null if not converged
  // The pieces of the cell's ξ-range, or false.
  bool cell_pieces(const Weight& L, std::vector<const Piece*>& out);

  std::shared_ptr<const Profile> profile_;
  Point<dim> w_;
  double shift_ = 0.0, t_ = 0.0;
  std::map<std::pair<double, double>, std::optional<Piece>> cache_;
};

}  // namespace sphconv::reference
