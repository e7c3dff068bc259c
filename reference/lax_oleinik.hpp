// Lax–Oleinik for u_t + f(u)_x = 0 with f strictly convex on the data's
// range and arbitrary piecewise-smooth data u0, periodic or on the line:
//
//   u(x, t) = (f')^{-1}((x − y*)/t),  y* = argmin_y G_x(y),
//   G_x(y) = U0(y) + t L((x − y)/t),  U0' = u0,  L = f* (Legendre),
//
// valid after shocks form and interact.  The minimiser is one of the
// stationary points of G_x: feet of characteristics, y + t f'(u0(y)) = x,
// found per smooth piece of u0 by TOMS 748, or an increasing jump of u0 whose
// fan covers x.  Candidates are compared through G differences, which need
// only ∫ u0 between them (Gauss–Kronrod on u0's pieces).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "reference/flux.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {

class LaxOleinikProfile final : public Profile {
 public:
  // u0 is read at t = 0.  period > 0: u0 has that period (with origin p0);
  // period == 0: the line.  [umin, umax] bounds u0; f'' > 0 on it.
  LaxOleinikProfile(std::shared_ptr<const Profile> u0, ScalarFlux f,
                    double umin, double umax, double period, double p0);

  double value(double x, double t) const override;
  // Periodic data: builds the foot grid of t (foot_grid below), which
  // every later evaluation at t then uses.
  void prepare(double t) const override;
  // Shocks (located to full precision by bisection on where the minimiser
  // jumps) and the images of u0's breaks along characteristics (kinks, fan
  // edges).
  std::vector<double> breaks(double a, double b, double t) const override;

  // The foot y* of x at time t.
  double foot(double x, double t) const;
  // The same foot, given feet ylo <= yhi of two points on either side of x
  // (ylo of a point at or left of x, yhi at or right of it): y* is
  // nondecreasing in x, so only [ylo, yhi] is searched, at the sampling
  // density of foot(x, t) over its whole range [x − t f'(umax),
  // x − t f'(umin)] (so at least as fine), and candidates compared as there.
  // ylo = −∞ or yhi = ∞: no bound on that side.
  // Cheaper by about the ratio of the two ranges (a line's feet across one
  // cell: a few percent of the range).
  //
  // gap: where G_x has exactly three stationary points in [ylo, yhi], a
  // maximum between two minima (x between the two feet of one shock, on
  // the fold of its characteristics), *gap = G_x(right minimum) − G_x(left
  // minimum): the foot is the left one where gap > 0 (and at gap = 0), the
  // right one where gap < 0; gap(x) is smooth and decreasing, at the rate
  // of the jump u_left − u_right, and vanishes at the shock.  Elsewhere NaN.
  double foot(double x, double t, double ylo, double yhi, double* gap = nullptr) const;
  // The live images in (a, b) of u0's breaks along the characteristics from
  // their two sides (kinks, fan edges): breaks() without the shock search.
  std::vector<double> images(double a, double b, double t) const;
  // How value(x, t) and foot(x, t) find x's foot (foot_grid below):
  //   table:  the root of φ = x between two samples of the table, where x's
  //           bracket lies where φ is sampled increasing and u0 has no break;
  //   branch: the root of φ = x on x's branch of the foot map, bounded by
  //           the feet of the shocks on either side of x, where x's bracket
  //           holds no break of u0 (next to a shock, on its fold);
  //   search: the search of the grid's bracket or of the whole range (no
  //           prepare(t), fans, breaks of u0, x at a shock).
  // For tests and diagnostics.
  enum class FootPath { table, branch, search };
  FootPath foot_path(double x, double t) const;
  // Whether (xa, xb), whose ends have the feet ya and yb, holds no shock:
  // the feet in [ya, yb] (`samples` − 1 of them, evenly spaced, and u0's
  // breaks there) land in order inside [xa, xb], and no decreasing jump of
  // u0 lies among them (that is a shock).  A shock whose absorbed feet fall
  // between two samples passes for smooth; more samples narrow that gap.
  bool smooth_between(double xa, double ya, double xb, double yb, double t,
                      int samples = 8) const;
  // A shock at x with the feet just left and right of it (y_left < y_right:
  // the feet it has absorbed lie between).
  struct Shock {
    double x, y_left, y_right;
  };
  // Periodic data: the shocks of one period [p0, p0 + L) at t > 0, sorted,
  // with their feet, as breaks() lists them (prepare(t) first, if it was
  // not); false where they are not known (no period, constant data, a grid
  // point or a shock without a foot).  Between two consecutive shocks the
  // foot map is continuous and increasing, so x's foot is the one root of
  // y + t f'(u0(y)) = x between the right foot of the shock before x and
  // the left foot of the one after it.
  bool period_shocks(double t, std::vector<Shock>* out) const;

 private:
  struct Candidate {
    double y;  // foot
    double w;  // state carried: u0(y) or the fan value
    double G;  // G_x(y) − G_x(first candidate)
  };
  // The stationary points of G_x in [ylo, yhi]; each smooth piece of u0 is
  // sampled at 96 points per `span` of y (8 at least).
  std::vector<Candidate> candidates(double x, double t, double ylo,
                                    double yhi, double span) const;
  Candidate best(double x, double t, double ylo, double yhi, double span) const;
  // The whole-range search: x's foot in [x − t f'(umax), x − t f'(umin)].
  Candidate best(double x, double t) const;
  // The search in the bracket [ylo, yhi] of x's foot (padded, and clipped
  // to the whole range), sampled at the whole range's density; *gap as in
  // foot(x, t, ylo, yhi, gap) unless null.
  Candidate best_between(double x, double t, double ylo, double yhi, double* gap) const;
  // value() and foot(): the search in the grid's bracket (grid_bracket)
  // where there is one, else the whole range.
  Candidate best_anywhere(double x, double t) const;
  // Periodic data, after prepare(t): the feet Y of kFootGrid + 1 evenly
  // spaced points of one period at time t (eight by the whole-range search,
  // the others between their neighbours' feet); null before prepare(t), or
  // where a grid point had no foot.  y* is nondecreasing in x and
  // y*(x + L) = y*(x) + L, so the feet of the grid points one grid step
  // beyond either end of x's grid cell bracket x's foot (the step of margin
  // absorbs the rounding of s = (x − p0)/L), and each later evaluation
  // searches that bracket only: a few hundredths of the whole range away
  // from shocks, at least the whole range's sampling density everywhere.
  //
  // And the table: the characteristic map φ(y) = y + t f'(u0(y))
  // (`landing`) at evenly spaced feet of each grid cell, kTableSamples of
  // them and at least the whole-range search's density (96 per range
  // width), over the period's grid cells and one beyond either end (table
  // cell c is grid cell c − 1), and per cell whether u0 has no break on it
  // and φ rises at its samples with secant slopes of 1e-2 at least (φ'
  // averages 1; the secants over a fold narrower than the samples, next to
  // a shock just formed, are small).  Where the three cells of x's bracket
  // do, φ is taken to be increasing on the bracket, so the bracket
  // holds one stationary point of G_x, the foot: the
  // root of φ = x between the two samples whose landings enclose x, which
  // the secant method finds in a few values of u0 (the search of the bracket samples
  // it at 8 points at least and compares candidates).
  //
  // And the shocks of the period at t (shocks(), as breaks() lists them),
  // each with the feet just left and right of it: between two shocks y* is
  // continuous and increasing, so φ increases on the feet between the right
  // foot of the one and the left foot of the other, and a foot next to a
  // shock is the one root of φ = x there (on a bracket narrowed by the
  // table's samples) instead of the least G_x of the fold's three
  // stationary points, each compared through ∫u0.
  //
  // Built only on request: an exact trace at the boundary asks a few
  // points at each of many times, where a grid per time would cost more
  // than it saves.  The pointer is this thread's and stays valid until its
  // next call.
  struct FootGrid {
    std::vector<double> Y;          // kFootGrid + 1 feet
    std::vector<double> y, X;       // the table: feet and their landings φ(y)
    std::vector<std::uint32_t> start;  // table cell c's samples: start[c] .. start[c + 1] (shared ends)
    std::vector<unsigned char> smooth;      // per table cell: no break of u0, ends apart
    std::vector<unsigned char> increasing;  // per table cell: smooth and φ increasing at its samples
    bool shocks_known = false;
    std::vector<Shock> shocks;      // sorted by x, in [p0, p0 + L)
  };
  // t's grid: null for data that are not periodic or constant, at t <= 0,
  // and before prepare(t); so a grid implies all of these.
  const FootGrid* foot_grid(double t) const;
  Candidate best_anywhere(double x, double t, const FootGrid* grid) const;
  // x's place on a grid: x = xr + k L with xr in the period the table
  // covers, and x's grid cell i; false without a grid, or for far periods
  // (k L would round the grid away).
  struct GridPlace {
    double k, xr;
    long i;
  };
  bool grid_place(double x, const FootGrid* grid, GridPlace* place) const;
  bool grid_bracket(double x, const FootGrid* grid, double* ylo, double* yhi) const;
  // x's foot from the table, or from its branch (true), or false where
  // these do not answer (then c is untouched).
  bool solve_on_table(double x, double t, const FootGrid* grid, Candidate* c) const;
  bool solve_on_branch(double x, double t, const FootGrid* grid, Candidate* c) const;
  double landing(double y, double t) const;
  static constexpr int kFootGrid = 256;
  static constexpr int kTableSamples = 8;
  double integral(double a, double b) const;  // ∫_a^b u0
  double inverse_speed(double v, double lo, double hi) const;
  // The shocks in (a, b) at t, by bisection on the foot map (feet through
  // grid, which may be null); with their feet on either side if asked.
  std::vector<double> shocks(double a, double b, double t, const FootGrid* grid,
                             std::vector<Shock>* with_feet = nullptr) const;

  std::shared_ptr<const Profile> u0_;
  ScalarFlux f_;
  double umin_, umax_, L_, p0_;
  // Shocks over one period per time, computed once: breaks() is called per
  // cell.  Guarded by a mutex, so the profile stays usable from threads.
  mutable std::mutex mutex_;
  mutable std::map<double, std::vector<double>> cache_;
  // foot_grid()'s tables per time, under the same mutex, and the number
  // that tells this profile's tables from another's in a thread's memo.
  mutable std::map<double, std::shared_ptr<const FootGrid>> grids_;
  std::uint64_t id_;
};

// Reflection ξ -> −ξ: a profile with flux c f, c < 0, is the reflection of
// one with flux |c| f and reflected data.
class ReflectedProfile final : public Profile {
 public:
  explicit ReflectedProfile(std::shared_ptr<const Profile> p) : p_(std::move(p)) {}
  double value(double xi, double t) const override { return p_->value(-xi, t); }
  std::vector<double> breaks(double a, double b, double t) const override {
    auto r = p_->breaks(-b, -a, t);
    for (double& v : r) v = -v;
    return clip_sorted(r, a, b);
  }
  void prepare(double t) const override { p_->prepare(t); }

 private:
  std::shared_ptr<const Profile> p_;
};

}  // namespace sphconv::reference
