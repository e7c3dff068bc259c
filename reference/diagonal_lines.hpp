// The decoupling of F = (f(u), f(u)) for any initial data (issue 12), by
// Lax–Oleinik on each line x − y = c.
//
// With s = (x + y)/2 and c = x − y, f(u)_x + f(u)_y = f(u)_s, so on each line
// x − y = c the problem is the 1D law u_t + f(u)_s = 0 in s with the data
// s ↦ u0(s + c/2, s − c/2), and the 2D entropy solution is the family of the
// 1D entropy solutions, line by line (Kružkov's entropy inequalities are the
// 1D ones on each line, the change of variables being linear with constant
// Jacobian).  For f strictly convex on the data's range each line is solved
// by LaxOleinikProfile (lax_oleinik.hpp), for any piecewise-smooth data and
// past the formation and interaction of shocks.
//
// Periodic box [lo, lo + L]²: u0 is read wrapped into the box, so the line
// x − y = c carries data of period L in s ((x, y) → (x + L, y + L) moves s by
// L and keeps c); the seams, where the wrapped data may jump, are breaks.
//
// Cells: the shocks are curves in the plane that no closed form describes, so
// box cells are integrated in (s, c) (own_cells.hpp), where the cell is a
// diamond with Jacobian 1.  Inner integral (fixed c): over the diamond's
// s-interval, split at the line's shocks — found on every line, by bisection
// on its foot map (a smooth line costs two feet), led by the root of the
// gap between a shock's two branches once both are seen, to 4e-16 — and
// the images of the data's breaks, and for ∫|k − u|^p at the roots of
// u = k (searched on the data over the piece's feet).  Each line of a cell
// is solved once, for the outer splits, the outer rules and every p.  Outer
// integral I(c) = ∫ g(u(s, c)) ds: split at the diamond's corners and at
// the changes of the number of inner splitting points seen on 8 lines per
// half diamond, then adaptive Gauss–Kronrod whose every rule compares its
// nodes' counts and splits where they change (a shock or a level crossing
// entering or leaving through an edge, a shock born, two merging: the kinks
// of I(c)), so a change between the first samples (a shock clipping a
// corner) is split at too; a cell needing more than a budget of lines
// (or of values of u in its inner integrals) throws, and so does one
// whose error estimate exceeds 1e3 × 1e-12 of |cell| max|g| (as
// quadrature.cpp).  Measured: within 2e-14 of |cell|
// max|u| on every cell tested (the target is 1e-12; a shock the line test
// misses is not certified against, see reference/README.md); 0.65–11 ms a
// cell for ∫u and 4–57 ms for ∫|k − u|^p, p = 1 and 2 together (medians of
// smooth and shocked cells, Burgers sine-product data, t = 0.25, h = 0.04):
// tests/reference/diagonal_lines_test.cpp, reference/README.md.  Galilean
// lines (below): 0.15 ms a cell for the norms of the diagonal studies.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "reference/field.hpp"
#include "reference/flux.hpp"
#include "reference/lax_oleinik.hpp"
#include "reference/own_cells.hpp"

namespace sphconv::reference {

// Data whose lines are one profile raised by a constant, for Burgers'
// flux: u0 on the line x − y = c is a(c) + g(s).  Burgers is Galilean
// invariant (f'(a + v) = a + f'(v)), so the line's solution is
// a(c) + U(s − a(c) t, t), U the solution of the data g: one periodic
// Lax–Oleinik profile serves every line, its shocks found once per t, not
// on each line (u0 = offset + A sin 2πk(x − x0)/P sin 2πk(y − y0)/P, the
// sine-product data with one wavenumber, is offset + (A/2) cos 2πk(c − x0
// + y0)/P − (A/2) cos 2πk(2s − x0 − y0)/P).
//
// Between two shocks the line's foot map s ↦ y is smooth and increasing,
// so with the substitution s = y + t (a + g(y)), ds = (1 + t g'(y)) dy,
// ∫ h(u) ds over a piece is ∫ h(a + g(y)) (1 + t g'(y)) dy over its feet:
// in closed form for h(u) = u, (k − u)² and, between the feet of a level,
// |k − u|, given G = ∫ g, Q = ∫ g² and the feet of the level g = v.
struct GalileanLines {
  std::function<double(double)> lift;     // a(c)
  std::shared_ptr<const Profile> common;  // g(y), of the box's period
  double gmin, gmax;                      // bounds of g
  std::function<double(double)> integral, square_integral;  // G(y), Q(y): antiderivatives of g, g²
  // The y in (a, b) where g(y) = v, sorted (a tangency need not be listed:
  // it is no kink).
  std::function<std::vector<double>(double v, double a, double b)> level_feet;
};

class DiagonalLines final : public Field<2>, public OwnCells<2> {
 public:
  // u0: the data (read at t = 0).  [umin, umax] bounds u0, f'' > 0 on it
  // (std::invalid_argument otherwise).  period > 0: the periodic box
  // lo + [0, period]² (u0 read wrapped into it); period == 0: the plane.
  // periodic_data: u0 itself has that period in x and y, so the seams of
  // the box are no breaks (listing them would make every line carry the
  // images of its seams as kinks: splits that cost and hold nothing).
  //
  // galilean: the lines of u0 as a(c) + g(s), on a periodic box with
  // periodic data and f Burgers' (std::invalid_argument otherwise).  Each
  // line's shocks are then those of g's solution, moved by a(c) t, with
  // their feet, and each piece's integral is in closed form over its feet
  // (GalileanLines), instead of bisecting every line's foot map and
  // solving a foot at every node of an inner rule.  The shocks are
  // checked once per t: where the landings of g's feet, sampled 4,096
  // times a period, do not rise between them (a shock the search did not
  // list), and for ∫|k − u|^p with p other than 1 and 2, the cells are
  // integrated as without it.
  DiagonalLines(std::shared_ptr<const Field<2>> u0, ScalarFlux f, double umin, double umax,
                const Point<2>& lo = {}, double period = 0.0, bool periodic_data = false,
                std::optional<GalileanLines> galilean = std::nullopt);

  double operator()(const Point<2>& x, double t) const override;
  // Prepares the common profile of Galilean lines for t.
  void prepare(double t) const override;
  // Whether the lines are Galilean (the constructor's `galilean`).
  bool galilean() const { return common_ != nullptr; }
  std::vector<double> breaks(const Point<2>& x0, int axis, double a, double b,
                             double t) const override;
  // Along the diagonal (d ∥ (1, 1)): the line's own breaks (its shocks by
  // bisection on the foot map, as the cells split at them).  Any other
  // direction: where the shock curves cross the segment, found as the c at
  // which the count of a line's breaks in a strip beside the segment
  // changes (bisection to 1e-14 of the segment), kept where a break sits on
  // the segment.
  std::vector<double> line_breaks(const Point<2>& p, const Point<2>& d, double a,
                                  double b, double t) const override;
  // Polar and disc cells are not supported (box cells only): these throw.
  std::vector<double> arc_breaks(const Point<2>& c, double r, double a, double b,
                                 double t) const override;
  std::vector<double> radial_breaks(const Point<2>& c, double r0, double r1,
                                    double t) const override;

  double own_cell_integral(const Box<2>& cell, double t) const override;
  std::vector<double> own_cell_deviations(const Box<2>& cell, double t, double k,
                                          const std::vector<double>& ps) const override;

  // The 1D solution on the line x − y = c, as a function of s (a new
  // profile per call: it holds no more than the line's data).
  std::unique_ptr<LaxOleinikProfile> line(double c) const;
  // The c in (c0, c1) at which the outer integrand of the cell is split
  // (corners and count changes), sorted; level: split at u = *level too.
  // Exposed for tests.
  std::vector<double> outer_splits(const Box<2>& cell, double t, const double* level) const;

 private:
  class LineData;
  double data(double x, double y) const;  // u0, wrapped into the box if periodic
  std::vector<double> data_breaks(double c, double a, double b) const;
  class PieceValues;
  // The shocks of the line L in (a, b) (the foot map bisected), and with
  // the images of the data's breaks: the line's breaks in s.  ya, yb: the
  // feet of a and b (t > 0), which bracket every foot in between.
  std::vector<double> line_shocks(const LaxOleinikProfile& L, double a, double ya, double b, double yb,
                                  double t) const;
  std::vector<double> line_breaks_s(const LaxOleinikProfile& L, double a, double ya, double b, double yb,
                                    double t) const;
  std::vector<double> line_breaks_s(const LaxOleinikProfile& L, double a, double b, double t) const;
  // The pieces of the inner integral on a line over (a, b): between its
  // breaks (shocks, images of the data's breaks) and, for a level, the roots
  // of u = *level; each with the solver of u on its break-free piece.
  struct Piece {
    double lo, hi;
    std::shared_ptr<const PieceValues> u;  // null: a Galilean piece
    double ylo = 0.0, yhi = 0.0;           // a Galilean piece's feet at lo and hi
    // A Galilean piece's g, G (and Q) at its feet and g at their midpoint,
    // kept by galilean_piece_integral on first use: the line serves every p.
    struct Ends {
      double g0, g1, G0, G1, g_mid;
      bool has_Q = false;
      double Q0 = 0.0, Q1 = 0.0;
    };
    mutable std::optional<Ends> ends{};
  };
  std::vector<Piece> pieces(const LaxOleinikProfile& line, const Profile& data, double a, double b,
                            double t, const double* level) const;
  // The same for a Galilean line c: its shocks those of the common profile
  // (`period`: one period's, with feet) moved by a(c) t, each piece with
  // its feet (u null: integrated in closed form).
  std::vector<Piece> galilean_pieces(const std::vector<LaxOleinikProfile::Shock>& period, double c, double a,
                                     double b, double t, const double* level) const;
  // ∫ h(u) ds over a Galilean piece in closed form: h = u (level null),
  // |k − u| (p = 1: the piece lies between the feet of the level) or
  // (k − u)² (p = 2).
  double galilean_piece_integral(const Piece& q, double lift, double t, const double* level, double p) const;
  // The common profile's shocks at t, checked (GalileanLines); null where
  // they are not known or fail the check.  Cached per t.
  std::shared_ptr<const std::vector<LaxOleinikProfile::Shock>> checked_shocks(double t) const;
  // The lines of one cell (at one t and level), each solved once: the
  // outer splits, the outer integral's nodes and its count bisections, and
  // the integrals of every p ask for the same c many times over.
  class CellLines;
  // f(lines) with the cell's Galilean lines where galilean and they serve
  // it, else with lines of their own.
  template <class F>
  auto by_lines(const Box<2>& cell, double t, const double* level, bool galilean, const F& f) const;
  std::vector<double> outer_splits(CellLines& lines) const;
  // ∫ g(u) over the cell in (s, c), the outer integral split at c.
  double integrate(CellLines& lines, double p, std::vector<double> c) const;
  bool data_cell(const Box<2>& cell, double t) const;

  std::shared_ptr<const Field<2>> u0_;
  ScalarFlux f_;
  double umin_, umax_;
  Point<2> lo_;
  double L_;
  bool periodic_data_;
  std::optional<GalileanLines> galilean_;
  std::shared_ptr<const LaxOleinikProfile> common_;  // U: the solution of g
  mutable std::mutex checked_mutex_;
  mutable std::map<double, std::shared_ptr<const std::vector<LaxOleinikProfile::Shock>>> checked_;
};

}  // namespace sphconv::reference
