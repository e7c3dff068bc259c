#include "reference/diagonal_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "reference/level_tangency.hpp"
#include "reference/piece_integral.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

// As quadrature.cpp: each 1D integral one decade below the cell tolerance,
// the same bisection depth and sliver rule.
constexpr double kRelTol = 0.1 * kCellTolerance;
constexpr PieceRule kRule{kRelTol, 8, 1e-14};
// Samples of c per half diamond (or per segment) between which count changes
// are bisected, and the bisection's resolution relative to the c-range.
// 1e-14 for the outer splits too: at 1e-8 (where a kink of I(c) misplaced
// by δ would cost only ~δ²) the outer Gauss–Kronrod of a cell crossed by a
// shock did not converge (error estimate 3e-10 on a cell of 0.01, Burgers
// sine data at t = 0.3), when values next to a piece's end were still the
// engine's, ambiguous next to a shock (PieceValues now extrapolates there;
// a coarser resolution, cheaper, was not tried again).
constexpr int kSamples = 8;
constexpr double kOuterResolution = 1e-14, kCrossingResolution = 1e-14;
// Feet sampled between two feet of a line by its shock test: the engine
// takes 8; 16 halves the width of absorbed feet a shock can hide in, for 8
// more values of u0 a test, a small part of one foot (the engine's search
// evaluates u0 ~100 times).
constexpr int kSmoothSamples = 16;
// Feet sampled per piece to bracket its root solves (PieceValues).
constexpr int kFootSamples = 32;
// Outer Gauss–Kronrod bisections (a count split takes one too), and lines
// per cell before the cell is reported.
constexpr unsigned kOuterDepth = 30;
constexpr long kLineBudget = 20'000;
// Values of u the inner rules of one cell may ask for (each p counted on its
// own), before the cell is reported: the line budget bounds the lines, not
// one line's inner integral, which meets a shock its line test missed (one
// just born, its absorbed feet between the 16 samples) as a jump inside a
// piece and bisects and then tanh–sinhs it, thousands of values a line.
// The cells of the tests ask for at most 70,000; one cell of sine-product
// data 0.09 % of t* after the shocks form asked for more than five minutes'
// worth before this budget.
constexpr long kValueBudget = 2'000'000;
// Below this fraction of the c-range the split counts of an outer piece's
// nodes are not compared (rounding flickers them).
constexpr double kFlicker = 1e-12;

// The c in (lo, hi) where count(c) changes, given count at both ends:
// bisection until the bracket is below tol (a change of two at one c, a
// tangency, is one point).
template <class N>
void count_changes(const N& count, double lo, std::size_t nlo, double hi, std::size_t nhi,
                   double tol, std::vector<double>& out) {
  if (nlo == nhi) return;
  const double m = 0.5 * (lo + hi);
  if (hi - lo <= tol || !(m > lo && m < hi)) {
    out.push_back(m);
    return;
  }
  const std::size_t nm = count(m);
  count_changes(count, lo, nlo, m, nm, tol, out);
  count_changes(count, m, nm, hi, nhi, tol, out);
}

template <class N>
std::vector<double> sampled_changes(const N& count, double lo, double hi, int samples, double resolution) {
  std::vector<double> out;
  const double tol = resolution * (hi - lo);
  double c0 = lo;
  std::size_t n0 = count(lo);
  for (int i = 1; i <= samples; ++i) {
    const double c1 = i == samples ? hi : lo + (hi - lo) * i / samples;
    const std::size_t n1 = count(c1);
    count_changes(count, c0, n0, c1, n1, tol, out);
    c0 = c1, n0 = n1;
  }
  return out;
}

}  // namespace

// The data on the line x − y = c as a function of s.
class DiagonalLines::LineData final : public Profile {
 public:
  LineData(const DiagonalLines& owner, double c) : o_(owner), c_(c) {}
  double value(double s, double) const override { return o_.data(s + 0.5 * c_, s - 0.5 * c_); }
  std::vector<double> breaks(double a, double b, double) const override {
    return o_.data_breaks(c_, a, b);
  }

 private:
  const DiagonalLines& o_;
  double c_;
};

DiagonalLines::DiagonalLines(std::shared_ptr<const Field<2>> u0, ScalarFlux f, double umin,
                             double umax, const Point<2>& lo, double period, bool periodic_data,
                             std::optional<GalileanLines> galilean)
    : u0_(std::move(u0)), f_(std::move(f)), umin_(umin), umax_(umax), lo_(lo), L_(period),
      periodic_data_(periodic_data), galilean_(std::move(galilean)) {
  line(0.0);  // checks f'' > 0 on [umin, umax] (throws std::invalid_argument)
  if (galilean_) {
    const auto& g = *galilean_;
    if (f_.name != "burgers" || !(L_ > 0) || !periodic_data_ || !g.lift || !g.common || !g.integral ||
        !g.square_integral || !g.level_feet || !(g.gmax > g.gmin))
      throw std::invalid_argument(
          "DiagonalLines: Galilean lines need Burgers' flux, a periodic box, periodic data, g not constant and "
          "its integrals and level feet");
    common_ = std::make_shared<LaxOleinikProfile>(g.common, f_, g.gmin, g.gmax, L_, 0.0);
  }
}

void DiagonalLines::prepare(double t) const {
  if (common_ && t > 0.0) common_->prepare(t);
}

double DiagonalLines::data(double x, double y) const {
  if (L_ > 0 && !periodic_data_) {
    const auto wrap = [&](double v, double o) {
      double r = std::fmod(v - o, L_);
      if (r < 0) r += L_;
      return o + r;
    };
    x = wrap(x, lo_[0]), y = wrap(y, lo_[1]);
  }
  return (*u0_)({x, y}, 0.0);
}

std::vector<double> DiagonalLines::data_breaks(double c, double a, double b) const {
  // The point (s + c/2, s − c/2) is (c/2, −c/2) + r d with d = (1, 1)/√2,
  // r = √2 s.
  const double r2 = std::sqrt(2.0), d = 1.0 / r2;
  std::vector<double> out;
  const auto along = [&](double px, double py, double sa, double sb) {
    for (double r : u0_->line_breaks({px, py}, {d, d}, r2 * sa, r2 * sb, 0.0)) out.push_back(r / r2);
  };
  if (!(L_ > 0) || periodic_data_) {
    along(0.5 * c, -0.5 * c, a, b);
    return clip_sorted(out, a, b);
  }
  // Seams x = lo_x + kL (s = lo_x + kL − c/2) and y = lo_y + kL
  // (s = lo_y + kL + c/2).
  std::vector<double> seams;
  for (double off : {lo_[0] - 0.5 * c, lo_[1] + 0.5 * c}) {
    const double k0 = std::floor((a - off) / L_), k1 = std::floor((b - off) / L_);
    check_period_budget(k0, k1, "the periodic data of a diagonal line (period " + std::to_string(L_) + ")");
    for (double k = k0; k <= k1 + 1; k += 1.0) seams.push_back(k * L_ + off);
  }
  seams = clip_sorted(seams, a, b);
  out = seams;
  seams.insert(seams.begin(), a);
  seams.push_back(b);
  for (std::size_t i = 0; i + 1 < seams.size(); ++i) {
    const double sm = 0.5 * (seams[i] + seams[i + 1]);
    const double kx = std::floor((sm + 0.5 * c - lo_[0]) / L_), ky = std::floor((sm - 0.5 * c - lo_[1]) / L_);
    along(0.5 * c - kx * L_, -0.5 * c - ky * L_, seams[i], seams[i + 1]);
  }
  return clip_sorted(out, a, b);
}

std::unique_ptr<LaxOleinikProfile> DiagonalLines::line(double c) const {
  // Period 0 even on the periodic box: the engine then locates the shocks of
  // each window it is asked about (32 samples of it), not of a whole period,
  // and keeps no per-line cache; its feet are searched on the (periodic)
  // data wherever they lie.
  return std::make_unique<LaxOleinikProfile>(std::make_shared<LineData>(*this, c), f_, umin_,
                                             umax_, 0.0, 0.0);
}

double DiagonalLines::operator()(const Point<2>& x, double t) const {
  if (t <= 0.0) return data(x[0], x[1]);
  const double c = x[0] - x[1], s = 0.5 * (x[0] + x[1]);
  if (common_) {
    const double a = galilean_->lift(c);
    return a + common_->value(s - a * t, t);
  }
  return line(c)->value(s, t);
}

std::vector<double> DiagonalLines::line_breaks(const Point<2>& p, const Point<2>& d, double a,
                                               double b, double t) const {
  // Along the segment: c(r) = c0 + rho r, s(r) = s0 + delta r.
  const double c0 = p[0] - p[1], rho = d[0] - d[1];
  const double s0 = 0.5 * (p[0] + p[1]), delta = 0.5 * (d[0] + d[1]);
  if (!(b > a)) return {};
  std::vector<double> out;
  if (rho == 0.0) {
    if (delta == 0.0) return {};
    const auto L = line(c0);
    const double sa = s0 + delta * a, sb = s0 + delta * b;
    for (double s : line_breaks_s(*L, std::min(sa, sb), std::max(sa, sb), t)) out.push_back((s - s0) / delta);
    return clip_sorted(out, a, b);
  }
  // Across the lines: s_seg(c) = s0 + beta (c − c0).  A shock curve crosses
  // the segment where the count of the line's breaks in the strip
  // (s_seg − w, s_seg] changes; changes at the strip's far edge or inside it
  // (a shock born, two merging) are dropped by checking that a break sits on
  // the segment.
  const double beta = delta / rho;
  const double ca = c0 + rho * a, cb = c0 + rho * b;
  const double lo = std::min(ca, cb), hi = std::max(ca, cb), w = 0.5 * (hi - lo);
  const auto seg = [&](double c) { return s0 + beta * (c - c0); };
  const auto count = [&](double c) {
    const double s = seg(c);
    return line_breaks_s(*line(c), s - w, s, t).size();  // open: a break at s counts as outside
  };
  const double tol_s = 1e-9 * w;
  for (double c : sampled_changes(count, lo, hi, 2 * kSamples, kCrossingResolution)) {
    const double s = seg(c);
    if (!line_breaks_s(*line(c), s - tol_s, s + tol_s, t).empty()) out.push_back((c - c0) / rho);
  }
  return clip_sorted(out, a, b);
}

std::vector<double> DiagonalLines::breaks(const Point<2>& x0, int axis, double a, double b,
                                          double t) const {
  return axis_breaks_from_lines<2>(*this, x0, axis, a, b, t);
}

std::vector<double> DiagonalLines::arc_breaks(const Point<2>&, double, double, double,
                                              double) const {
  throw std::logic_error("exact kind diagonal-lax-oleinik: polar and disc cells are not supported (box cells only)");
}

std::vector<double> DiagonalLines::radial_breaks(const Point<2>&, double, double, double) const {
  throw std::logic_error("exact kind diagonal-lax-oleinik: polar and disc cells are not supported (box cells only)");
}

// u on a piece (a, b) of a line that no shock and no image of a break of the
// data crosses: the characteristics from the feet between y(a) and y(b) do
// not cross before t, so φ(y) = y + t f'(u0(y)) − s increases there and its
// one root in [y(a), y(b)] is the foot of s — a bracketed root (TOMS 748,
// a few evaluations of u0) instead of the engine's global search over all
// candidate feet.  The ends' feet are the engine's (searched between the
// line's end feet), taken e = 1e-9 (b − a)
// + 1e-12 inside the piece: its ends may be shocks, where the foot jumps, and
// the engine's minimiser switches sides where two G values agree to their
// rounding (~1e-14), not exactly at the shock it lists (at 4e-14 inside, on
// a shock of Burgers sine-product data, the foot of the other side came
// back, the bracket held three roots and a cell did not converge).  Within
// e of an end u is extrapolated linearly from a + e, a + 2e (b − e, b − 2e):
// off by ~u'' e² there, where the engine, asked instead, returned the other
// side's state on a sliver next to a shock, a jump that sent the inner
// Gauss–Kronrod to tanh–sinh, whose nodes crowd the ends: 9 s for one cell
// of ∫|k − u| (846,663 of 906,342 values by the engine's search), 0.1 s now.
// A fan (y(a) = y(b)) and a piece shorter than 4e take the engine's value.
//
// The landing points X(y) = y + t f'(u0(y)) of kFootSamples + 1 feet evenly
// spaced in [y(a + e), y(b − e)] are computed once per piece (one value of
// u0 each): X increases there, so the foot of s lies between the two samples
// whose landings bracket s, and the root is solved on that bracket, its ends'
// φ known (a root costs ~3 values of u0 instead of ~6 on the whole bracket,
// whose ends it evaluated again on every call).  Should the sampled
// landings not increase (the piece is not what it should be), each root is
// solved on the whole bracket as before.
double inset(double a, double b) { return 1e-9 * (b - a) + 1e-12 * (1 + std::abs(a) + std::abs(b)); }

class DiagonalLines::PieceValues {
 public:
  // [ylo, yhi]: feet of points at or beyond a and b (the line's ends).
  PieceValues(const LaxOleinikProfile& L, const Profile& data, const ScalarFlux& f, double a, double b,
              double t, double ylo, double yhi)
      : L_(L), data_(data), f_(f), t_(t) {
    e_ = inset(a, b);
    if (!(b - a > 4 * e_)) return;
    sa_ = a + e_, sb_ = b - e_;
    ya_ = L.foot(sa_, t, ylo, yhi), yb_ = L.foot(sb_, t, ylo, yhi);
    if (!(yb_ > ya_)) return;
    bracket_ = true;
    ua_ = data_.value(ya_, 0.0), ub_ = data_.value(yb_, 0.0);
    y_.resize(kFootSamples + 1), X_.resize(kFootSamples + 1);
    for (int j = 0; j <= kFootSamples; ++j) {
      y_[j] = j == 0 ? ya_ : j == kFootSamples ? yb_ : ya_ + (yb_ - ya_) * j / kFootSamples;
      X_[j] = y_[j] + t_ * f_.df(data_.value(y_[j], 0.0));
      if (j > 0 && !(X_[j] > X_[j - 1])) monotone_ = false;
    }
    ua2_ = solve(sa_ + e_), ub2_ = solve(sb_ - e_);
  }
  // The roots of u = k on [a + e, b − e], through the feet: y(s) increases
  // there, so u(s) = u0(y(s)) = k where u0(y) = k, at s = X(y).  The search
  // of extremum_roots (its samples, extrema and root pairs) on u0 over
  // [y(a + e), y(b − e)] finds them at a value of u0 per step instead of a
  // root solve (~4 values) per value of u: the level search cost 3/4 of the
  // values of u0 otherwise.  false (roots untouched) where the piece has no
  // such bracket (a fan, a short piece, landings out of order): search u.
  bool level_roots(double k, double noise, std::vector<double>& roots) const {
    if (!bracket_ || !monotone_) return false;
    const auto h = [&](double y) { return data_.value(y, 0.0) - k; };
    for (double y : extremum_roots(h, ya_, yb_, kLevelSamples, noise))
      roots.push_back(y + t_ * f_.df(data_.value(y, 0.0)));
    std::sort(roots.begin(), roots.end());
    return true;
  }

  double operator()(double s) const {
    if (!bracket_) return L_.value(s, t_);
    if (s < sa_) return ua_ + (ua2_ - ua_) * (s - sa_) / e_;
    if (s > sb_) return ub_ + (ub_ - ub2_) * (s - sb_) / e_;
    // Remembered: the integrals of every p visit the same nodes.
    const auto [it, fresh] = memo_.try_emplace(s, 0.0);
    if (fresh) it->second = solve(s);
    return it->second;
  }

 private:
  double solve(double s) const {
    const auto phi = [&](double y) { return y + t_ * f_.df(data_.value(y, 0.0)) - s; };
    // φ at the ends is X − s there (the same rounding as phi itself).
    const double pa = X_.front() - s, pb = X_.back() - s;
    if (!(pa < 0.0)) return ua_;  // s at sa_ up to rounding
    if (!(pb > 0.0)) return ub_;
    if (!monotone_) return data_.value(bracketed_root(phi, ya_, yb_, pa, pb), 0.0);
    // X_[j] <= s < X_[j + 1], 0 <= j < kFootSamples.
    const std::size_t j = std::upper_bound(X_.begin(), X_.end(), s) - X_.begin() - 1;
    return data_.value(bracketed_root(phi, y_[j], y_[j + 1], X_[j] - s, X_[j + 1] - s), 0.0);
  }

  const LaxOleinikProfile& L_;
  const Profile& data_;
  const ScalarFlux& f_;
  double t_, e_ = 0.0, sa_ = 0.0, sb_ = 0.0, ya_ = 0.0, yb_ = 0.0;
  double ua_ = 0.0, ub_ = 0.0, ua2_ = 0.0, ub2_ = 0.0;
  bool bracket_ = false;
  std::vector<double> y_, X_;  // sampled feet and their landings
  bool monotone_ = true;
  mutable std::unordered_map<double, double> memo_;  // s -> u(s) solved
};

// The shocks of a line in (a, b), by bisection on its foot map y*(s) (non-
// decreasing; a shock is a jump of it): an interval whose ends' feet pass
// LaxOleinikProfile::smooth_between with kSmoothSamples feet between them
// holds none, any other is halved and both halves are searched, down to
// 4e-16 of s.  Unlike the engine's own search (one shock per 1/32 of the
// window: two shocks about to merge were one break, and a jump sat unlisted
// inside a piece), every shock whose absorbed feet hold one of the samples
// is found, however close to the next; and a smooth line costs two feet,
// not 33, so no line needs to skip the search.
//
// The foot of a split point is searched between its interval's end feet
// only (the foot map is nondecreasing): the engine's search over the feet
// of the line's cell width or of the shock's absorbed feet, not over the
// whole range t (f'(umax) − f'(umin)).  And where both ends of an interval
// lie on the fold of one shock (LaxOleinikProfile::foot's gap known at
// both, of opposite signs) the interval is not halved but split at the
// ends of the last interval the bisection would reach, found from the root
// of the gap (TOMS 748: the gap is smooth, nearly linear), which then holds
// the shock and leaves smooth sides: ~9 feet a shock instead of ~45.  The
// splits are only a choice of where to look: each part is tested and
// searched as before, so a shock the root misses is still found.
std::vector<double> DiagonalLines::line_shocks(const LaxOleinikProfile& L, double a, double ya0, double b,
                                               double yb0, double t) const {
  std::vector<double> out;
  if (!(t > 0.0) || !(b > a)) return out;
  struct Foot {
    double x, y;
    double gap;  // NaN: not on a fold (or not asked)
    bool asked;  // whether gap is known: not for the line's ends until needed
  };
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  const auto search = [&](auto&& self, Foot p, Foot q) -> void {
    if (L.smooth_between(p.x, p.y, q.x, q.y, t, kSmoothSamples)) return;
    const double xm = 0.5 * (p.x + q.x);
    if (q.x - p.x <= 4e-16 * (1 + std::abs(p.x)) || !(xm > p.x && xm < q.x)) {
      out.push_back(xm);
      return;
    }
    const auto at = [&](double x) {
      Foot f{x, 0.0, unknown, true};
      f.y = L.foot(x, t, p.y, q.y, &f.gap);
      return f;
    };
    // The gap at a line's end (its foot the global search's, kept): asked
    // once its interval holds a shock, else a shock next to that end (a
    // count bisection's lines, where a shock leaves through the cell's
    // edge) were bisected all the way from the other end.
    for (Foot* f : {&p, &q})
      if (!f->asked) L.foot(f->x, t, p.y, q.y, &f->gap), f->asked = true;
    if (p.gap > 0.0 && q.gap < 0.0) {
      bool fold = true;  // every gap on the way known
      const auto gap = [&](double x) {
        double g = unknown;
        L.foot(x, t, p.y, q.y, &g);
        if (std::isnan(g)) fold = false, g = 0.0;  // 0 ends the solve
        return g;
      };
      const double r = bracketed_root(gap, p.x, q.x, p.gap, q.gap);
      if (fold) {
        // The interval the bisection would end in, taking at each midpoint
        // the side r is on: the shock is then listed where the bisection
        // would list it (at that interval's midpoint), wherever r falls in
        // it.
        double lo = p.x, hi = q.x;
        for (;;) {
          const double mid = 0.5 * (lo + hi);
          if (hi - lo <= 4e-16 * (1 + std::abs(lo)) || !(mid > lo && mid < hi)) break;
          (r < mid ? hi : lo) = mid;
        }
        std::vector<Foot> ends{p};
        if (lo > p.x) ends.push_back(at(lo));
        if (hi < q.x) ends.push_back(at(hi));
        ends.push_back(q);
        for (std::size_t i = 0; i + 1 < ends.size(); ++i) self(self, ends[i], ends[i + 1]);
        return;
      }
    }
    const Foot m = at(xm);
    self(self, p, m);
    self(self, m, q);
  };
  search(search, Foot{a, ya0, unknown, false}, Foot{b, yb0, unknown, false});
  return out;
}

std::vector<double> DiagonalLines::line_breaks_s(const LaxOleinikProfile& L, double a, double b,
                                                 double t) const {
  if (!(t > 0.0)) return L.breaks(a, b, t);  // the data's
  return line_breaks_s(L, a, L.foot(a, t), b, L.foot(b, t), t);
}

std::vector<double> DiagonalLines::line_breaks_s(const LaxOleinikProfile& L, double a, double ya, double b,
                                                 double yb, double t) const {
  if (!(t > 0.0)) return L.breaks(a, b, t);  // the data's
  auto out = line_shocks(L, a, ya, b, yb, t);
  const auto im = L.images(a, b, t);
  out.insert(out.end(), im.begin(), im.end());
  return clip_sorted(out, a, b);
}

std::vector<DiagonalLines::Piece> DiagonalLines::pieces(const LaxOleinikProfile& L, const Profile& data,
                                                        double a, double b, double t,
                                                        const double* level) const {
  // The feet of the line's ends, which bracket every other foot of the
  // line: a's by the engine's search over the whole range, b's over the
  // part of it right of a's foot (about half of it).
  const double inf = std::numeric_limits<double>::infinity();
  const double ya = t > 0.0 ? L.foot(a, t) : a, yb = t > 0.0 ? L.foot(b, t, ya, inf) : b;
  std::vector<double> s = line_breaks_s(L, a, ya, b, yb, t);
  // Breaks within the inset e of PieceValues of an end are dropped: a shock
  // there is on either side of the end as the engine's rounding goes (a
  // shock along an edge of the cell lies on the ends of all lines), and the
  // split count, which the outer integral bisects on, flickered between c
  // and c + 1e-12 where a shock enters through an edge.  The sliver it
  // leaves in a piece takes the piece's extrapolated values: off by the
  // jump on a width below e, on lines within ~e in c of the crossing
  // (~e² in all); only a shock parallel to an edge within e of it, for all
  // the cell's lines, would cost its jump × e per line.
  const double end = inset(a, b);
  s = clip_sorted(s, a + end, b - end);
  s.insert(s.begin(), a);
  s.push_back(b);
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (!(s[i + 1] > s[i])) continue;
    auto u = std::make_shared<PieceValues>(L, data, f_, s[i], s[i + 1], t, ya, yb);
    // No level search on a piece shorter than 4 insets (between shocks
    // about to merge, or next to one within a few e of an end): its values
    // are the engine's, which near a shock return either side's state, and
    // the "roots" they made flickered the split count from line to line.
    if (!level || !(s[i + 1] - s[i] > 4 * inset(a, b))) {
      out.push_back({s[i], s[i + 1], u});
      continue;
    }
    // Roots of u = k: kinks of |k − u|^p (as quadrature.cpp).
    const double k = *level;
    const double noise = kLevelNoise * std::abs(k);
    std::vector<double> roots;
    if (!u->level_roots(k, noise, roots)) {
      const auto h = [&](double v) { return (*u)(v) - k; };
      roots = extremum_roots(h, s[i], s[i + 1], kLevelSamples, noise);
    }
    // Roots within the inset of a piece's end are dropped, as breaks are
    // (a level curve crossing the cell's edge put a root within ulps of the
    // line's end for a range of c, where it flickered the count): the kink
    // of |k − u|^p left inside the piece costs ~|u'| e².
    auto r = clip_sorted(roots, s[i] + end, s[i + 1] - end);
    r.insert(r.begin(), s[i]);
    r.push_back(s[i + 1]);
    for (std::size_t j = 0; j + 1 < r.size(); ++j)
      if (r[j + 1] > r[j]) out.push_back({r[j], r[j + 1], u});
  }
  return out;
}

namespace {
// Galilean lines that cannot serve a cell: the common profile's shocks are
// not known or fail their check.
struct NoGalileanLines {};
}  // namespace

std::shared_ptr<const std::vector<LaxOleinikProfile::Shock>> DiagonalLines::checked_shocks(double t) const {
  {
    std::lock_guard<std::mutex> lock(checked_mutex_);
    const auto it = checked_.find(t);
    if (it != checked_.end()) return it->second;
  }
  // Computed outside the lock (two threads may both do it; the results are
  // identical).
  std::shared_ptr<const std::vector<LaxOleinikProfile::Shock>> out;
  std::vector<LaxOleinikProfile::Shock> shocks;
  if (common_ && t > 0.0 && common_->period_shocks(t, &shocks)) {
    // Between two consecutive shocks the feet from the right foot of the
    // one to the left foot of the next land in order between them: the
    // landings φ(y) = y + t f'(g(y)) of 4,096 feet a period rise there (a
    // fold the shock search stepped over shows as a fall, unless it is
    // narrower than the samples: a shock so young that its jump and the
    // width it has absorbed are below what the cells resolve).
    const auto landing = [&](double y) { return y + t * f_.df(galilean_->common->value(y, 0.0)); };
    const auto rises = [&](double ya, double yb, double xa, double xb) {
      if (!(yb > ya)) return false;
      const int m = std::max(8, static_cast<int>(std::ceil(4096.0 * (yb - ya) / L_)));
      const double tol = 1e-12 * (1 + std::abs(xa) + std::abs(xb));
      double last = xa - tol;
      for (int i = 0; i <= m; ++i) {
        const double X = landing(i == m ? yb : ya + (yb - ya) * i / m);
        if (!(i == 0 ? X >= last : X > last) || X > xb + tol) return false;
        last = X;
      }
      return true;
    };
    const double inf = std::numeric_limits<double>::infinity();
    bool ok = shocks.empty() ? rises(0.0, L_, -inf, inf) : true;
    for (std::size_t j = 0; ok && j < shocks.size(); ++j) {
      const bool last = j + 1 == shocks.size();
      const auto& next = last ? shocks.front() : shocks[j + 1];
      const double wrap = last ? L_ : 0.0;
      ok = shocks[j].y_right > shocks[j].y_left &&
           rises(shocks[j].y_right, next.y_left + wrap, shocks[j].x, next.x + wrap);
    }
    if (ok) out = std::make_shared<const std::vector<LaxOleinikProfile::Shock>>(std::move(shocks));
  }
  std::lock_guard<std::mutex> lock(checked_mutex_);
  if (checked_.size() > 64) checked_.clear();
  checked_[t] = out;
  return out;
}

std::vector<DiagonalLines::Piece> DiagonalLines::galilean_pieces(const std::vector<LaxOleinikProfile::Shock>& period,
                                                                 double c, double a, double b, double t,
                                                                 const double* level) const {
  // The line's solution is a + U(s − a t, t): its shocks are U's moved by
  // a t, with the same feet (y + t (a + g(y)) = s is y + t g(y) = s − a t).
  const double lift = galilean_->lift(c), shift = lift * t;
  const Profile& g = *galilean_->common;
  std::vector<LaxOleinikProfile::Shock> shocks;  // the line's, sorted, from before a to past b
  if (!period.empty()) {
    const double k0 = std::floor((a - shift) / L_) - 1, k1 = std::floor((b - shift) / L_) + 1;
    check_period_budget(k0, k1, [&] { return "a diagonal line's shocks (period " + std::to_string(L_) + ")"; });
    for (double k = k0; k <= k1; k += 1.0)
      for (const auto& q : period) shocks.push_back({q.x + k * L_ + shift, q.y_left + k * L_, q.y_right + k * L_});
  }
  // As pieces(): shocks within the inset of an end are dropped as breaks
  // (they still end their branch: the sliver between one and the end takes
  // the other side's state, an error of the jump on a width below the
  // inset, as the lines of their own take it).
  const double end = inset(a, b);
  std::vector<double> s{a};
  for (const auto& q : shocks)
    if (q.x > a + end && q.x < b - end && q.x > s.back()) s.push_back(q.x);
  s.push_back(b);
  const auto landing = [&](double y) { return y + t * f_.df(lift + g.value(y, 0.0)); };
  // Without shocks every foot of (a, b) lies in the whole range of a's and
  // b's, where φ increases.
  const double pad = 1e-12 * (1 + std::abs(a) + std::abs(b));
  const double ymin = a - t * f_.df(umax_) - pad, ymax = b - t * f_.df(umin_) + pad;
  struct Branch {
    double ylo, yhi;
  };
  // The foot of x on the branch: the common profile's (its table), where
  // it lies on the branch, else the root of φ = x there.
  const auto foot_on = [&](double x, const Branch& br) {
    const double y = common_->foot(x - shift, t);
    if (y >= br.ylo && y <= br.yhi) return y;
    const auto phi = [&](double v) { return landing(v) - x; };
    const double pa = phi(br.ylo), pb = phi(br.yhi);
    if (!(pa < 0.0)) return br.ylo;
    if (!(pb > 0.0)) return br.yhi;
    return bracketed_root(phi, br.ylo, br.yhi, pa, pb);
  };
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double lo = s[i], hi = s[i + 1];
    if (!(hi > lo)) continue;
    // The branch of the piece's midpoint: from the right foot of the last
    // shock left of it to the left foot of the first right of it.
    const double m = 0.5 * (lo + hi);
    Branch br{ymin, ymax};
    for (const auto& q : shocks) {
      if (q.x < m) br.ylo = q.y_right;
      if (q.x > m) {
        br.yhi = q.y_left;
        break;
      }
    }
    const double ylo = i == 0 ? foot_on(lo, br) : br.ylo;
    const double yhi = i + 2 == s.size() ? foot_on(hi, br) : br.yhi;
    // The feet of u = k (g = k − a), their landings the roots, dropped
    // within the inset of the piece's ends and on pieces shorter than four
    // insets (as pieces()).
    std::vector<std::pair<double, double>> r{{lo, ylo}};
    if (level && hi - lo > 4 * end)
      for (double y : galilean_->level_feet(*level - lift, ylo, yhi)) {
        const double x = landing(y);
        if (x > lo + end && x < hi - end && x > r.back().first) r.emplace_back(x, y);
      }
    r.emplace_back(hi, yhi);
    for (std::size_t j = 0; j + 1 < r.size(); ++j)
      if (r[j + 1].first > r[j].first) out.push_back({r[j].first, r[j + 1].first, nullptr, r[j].second, r[j + 1].second});
  }
  return out;
}

double DiagonalLines::galilean_piece_integral(const Piece& q, double lift, double t, const double* level,
                                              double p) const {
  const auto& G = *galilean_;
  const double y0 = q.ylo, y1 = q.yhi, dy = y1 - y0;
  if (!q.ends)
    q.ends = Piece::Ends{G.common->value(y0, 0.0), G.common->value(y1, 0.0), G.integral(y0), G.integral(y1),
                         G.common->value(0.5 * (y0 + y1), 0.0)};
  Piece::Ends& e = *q.ends;
  const double g0 = e.g0, g1 = e.g1;
  const double dG = e.G1 - e.G0;
  // ds = (1 + t g'(y)) dy: ∫ h(a + g) dy + t ∫ h(a + g) dg.
  if (!level) return lift * dy + dG + t * (lift * (g1 - g0) + 0.5 * (g1 * g1 - g0 * g0));
  const double K = *level - lift;  // k − u = K − g
  if (p == 2.0) {
    if (!e.has_Q) e.Q0 = G.square_integral(y0), e.Q1 = G.square_integral(y1), e.has_Q = true;
    const double dQ = e.Q1 - e.Q0;
    const double c0 = K - g0, c1 = K - g1;
    return K * K * dy - 2.0 * K * dG + dQ + t * (c0 * c0 * c0 - c1 * c1 * c1) / 3.0;
  }
  // p = 1: K − g is of one sign between the level's feet.
  const double sign = K - e.g_mid < 0.0 ? -1.0 : 1.0;
  return sign * (K * dy - dG + t * (K * (g1 - g0) - 0.5 * (g1 * g1 - g0 * g0)));
}

class DiagonalLines::CellLines {
 public:
  struct Line {
    LineData data;
    std::unique_ptr<LaxOleinikProfile> L;  // null on Galilean lines
    std::vector<Piece> pieces;  // they refer to data and *L
    double lift = 0.0;          // a(c) of a Galilean line
  };
  // galilean: the lines of the common profile (NoGalileanLines where its
  // shocks are not known or fail their check).
  CellLines(const DiagonalLines& owner, const Box<2>& cell, double t, const double* level, bool galilean)
      : o_(owner), cell(cell), t(t), has_level(level != nullptr), k(level ? *level : 0.0) {
    if (galilean) {
      shocks_ = o_.checked_shocks(t);
      if (!shocks_) throw NoGalileanLines{};
    }
  }
  // Line c over the diamond's s-range x ∈ [max(x0, y0 + c), min(x1, y1 + c)],
  // s = x − c/2; nullptr where it misses the cell.
  const Line* at(double c) {
    auto [it, fresh] = lines_.try_emplace(c, nullptr);
    if (fresh) {
      const double a = std::max(cell.lo[0], cell.lo[1] + c) - 0.5 * c;
      const double b = std::min(cell.hi[0], cell.hi[1] + c) - 0.5 * c;
      if (!(b > a)) return nullptr;
      // Kept in a deque (its elements stay where they are): one allocation
      // per line fewer than a unique_ptr in the map, which a cell asks for
      // a few hundred times.
      if (shocks_) {
        Line& l = store_.emplace_back(Line{LineData(o_, c), nullptr, {}, o_.galilean_->lift(c)});
        l.pieces = o_.galilean_pieces(*shocks_, c, a, b, t, level());
      } else {
        Line& l = store_.emplace_back(Line{LineData(o_, c), o_.line(c), {}});
        l.pieces = o_.pieces(*l.L, l.data, a, b, t, level());
      }
      it->second = &store_.back();
    }
    return it->second;
  }
  // The number of splitting points of the inner integral on line c.
  std::size_t count(double c) {
    const Line* l = at(c);
    return l ? l->pieces.size() - 1 : 0;
  }
  const double* level() const { return has_level ? &k : nullptr; }

 private:
  const DiagonalLines& o_;

 public:
  const Box<2> cell;
  const double t;
  const bool has_level;
  const double k;

 private:
  std::shared_ptr<const std::vector<LaxOleinikProfile::Shock>> shocks_;  // Galilean: the common profile's
  std::unordered_map<double, const Line*> lines_;  // null: the line misses the cell
  std::deque<Line> store_;
};

template <class F>
auto DiagonalLines::by_lines(const Box<2>& cell, double t, const double* level, bool galilean, const F& f) const {
  if (galilean && common_ && t > 0.0) try {
      CellLines lines(*this, cell, t, level, true);
      return f(lines);
    } catch (const NoGalileanLines&) {
    }
  CellLines lines(*this, cell, t, level, false);
  return f(lines);
}

std::vector<double> DiagonalLines::outer_splits(const Box<2>& cell, double t,
                                                const double* level) const {
  return by_lines(cell, t, level, true, [&](CellLines& lines) { return outer_splits(lines); });
}

std::vector<double> DiagonalLines::outer_splits(CellLines& lines) const {
  const Box<2>& cell = lines.cell;
  const double x0 = cell.lo[0], x1 = cell.hi[0], y0 = cell.lo[1], y1 = cell.hi[1];
  const double cL = x0 - y1, cR = x1 - y0;
  // The diamond's s-range on line c: x ∈ [max(x0, y0 + c), min(x1, y1 + c)],
  // s = x − c/2.  Its ends are kinked in c at the corners c = x0 − y0,
  // x1 − y1.
  const auto count = [&](double c) { return lines.count(c); };
  std::vector<double> out = clip_sorted({x0 - y0, x1 - y1}, cL, cR);
  std::vector<double> edges = out;
  edges.insert(edges.begin(), cL);
  edges.push_back(cR);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const auto ch = sampled_changes(count, edges[i], edges[i + 1], kSamples, kOuterResolution);
    out.insert(out.end(), ch.begin(), ch.end());
  }
  return clip_sorted(out, cL, cR);
}

double DiagonalLines::integrate(CellLines& lines, double p, std::vector<double> c) const {
  const Box<2>& cell = lines.cell;
  const double t = lines.t;
  const double* level = lines.level();
  const double x0 = cell.lo[0], x1 = cell.hi[0], y0 = cell.lo[1], y1 = cell.hi[1];
  const double cL = x0 - y1, cR = x1 - y0;
  const double k = level ? *level : 0.0;
  const auto g = [&](double u) {
    if (!level) return u;
    const double e = std::abs(k - u);
    return p == 1.0 ? e : p == 2.0 ? e * e : std::pow(e, p);
  };
  // The scale of |g|: what absolute tolerances are relative to.
  const double scale = std::max(1e-300, level ? std::max(std::abs(k - umin_), std::abs(k - umax_))
                                              : std::max(std::abs(umin_), std::abs(umax_)));
  const double gscale = level ? std::pow(scale, p) : scale;
  const double width_s = std::min(x1 - x0, y1 - y0);
  // What is integrated, for the messages: u, or |k − u|^p.
  std::string what;
  if (level) {
    char w[80];
    std::snprintf(w, sizeof w, " (|k - u|^p, k = %.17g, p = %g)", k, p);
    what = w;
  }
  // The cell reported when a budget is spent: more than `budget` of `spent`.
  const auto report = [&](long budget, const char* spent) {
    char msg[400];
    std::snprintf(msg, sizeof msg, "diagonal-lax-oleinik: cell [%.17g, %.17g] x [%.17g, %.17g] at t = %g%s: more than %ld %s",
                  x0, x1, y0, y1, t, what.c_str(), budget, spent);
    throw std::runtime_error(msg);
  };
  // Lines asked for by this p (solved now or before): the budget bounds the
  // outer integral's work for each p as it did when each solved its own.
  long asked = 0, values = 0;
  const auto charge = [&] {
    if (++asked > kLineBudget) report(kLineBudget, "lines (the outer integral in c does not converge)");
  };
  const auto value_charge = [&] {
    if (++values > kValueBudget)
      report(kValueBudget, "values of u in its lines' inner integrals (a shock just formed that the lines' shock test misses?)");
  };
  double inner_error = 0.0;  // the largest error estimate of one line's integral
  // The nodes the last outer rule visited, with their lines' split counts.
  std::vector<std::pair<double, std::size_t>> visited;
  const auto inner = [&](double c) {
    charge();
    const double a = std::max(x0, y0 + c) - 0.5 * c, b = std::min(x1, y1 + c) - 0.5 * c;
    const auto* line = lines.at(c);
    if (!line) return visited.emplace_back(c, 0), 0.0;
    double sum = 0.0, line_error = 0.0;
    const auto& ps = line->pieces;
    for (const auto& q : ps) {
      if (!q.u) {  // Galilean: in closed form
        sum += galilean_piece_integral(q, line->lift, t, level, p);
        continue;
      }
      double err = 0.0;
      sum += piece_integral(
          [&](double v) {
            value_charge();
            return g((*q.u)(v));
          },
          q.lo, q.hi, b - a, kRule, &err, kRelTol * (q.hi - q.lo) * gscale);
      line_error += err;
    }
    inner_error = std::max(inner_error, line_error);
    visited.emplace_back(c, ps.size() - 1);
    return sum;
  };
  const auto count = [&](double c) {
    charge();
    return lines.count(c);
  };
  // The outer integral over (lo, hi), whose lines' split counts at the ends
  // are nlo and nhi: Gauss–Kronrod 21, its nodes' counts compared with the
  // ends'.  Where two neighbours differ, the change is bisected (to 1e-14 of
  // the c-range) and the piece split there: the kinks of I(c) (a shock or a
  // level crossing entering or leaving through an edge, a shock born, two
  // merging) are all count changes, and the splits of outer_splits() miss
  // those that cancel between their samples (a shock clipping a corner of
  // the diamond).  A piece whose counts agree and whose error estimate
  // exceeds kRelTol of its share (|I| or width_s gscale per unit of c) is
  // halved, to kOuterDepth levels.
  using GK = boost::math::quadrature::gauss_kronrod<double, 21>;
  double sum = 0.0, error = 0.0;
  const auto outer = [&](auto&& self, double lo, std::size_t nlo, double hi, std::size_t nhi,
                         unsigned depth) -> void {
    if (!(hi - lo > 16 * std::numeric_limits<double>::epsilon() * (1 + std::abs(lo)))) return;
    visited.clear();
    double err = 0.0, l1 = 0.0;
    // On [−1, 1], rescaled after (as gauss_kronrod_unit.hpp: Boost floors
    // the error estimate at 2ε|K| unscaled, which a piece shorter than ~1e-4
    // then never meets).
    const double m = 0.5 * (lo + hi), r = 0.5 * (hi - lo);
    const double v = r * GK::integrate([&](double z) { return inner(m + r * z); }, -1.0, 1.0, 0, 0.0, &err, &l1);
    err *= r, l1 *= r;
    auto nodes = visited;
    nodes.emplace_back(lo, nlo);
    nodes.emplace_back(hi, nhi);
    std::sort(nodes.begin(), nodes.end());
    std::vector<std::pair<double, std::size_t>> ends = {nodes.front()};
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      // Counts of nodes closer than kFlicker of the c-range are not
      // compared: there the count can flicker with rounding (a break or a
      // root at an inset of an end, found on either side of it as c moves
      // by ulps), and splitting at each flip split again without end.
      if (nodes[i + 1].first - nodes[i].first < kFlicker * (cR - cL)) continue;
      std::vector<double> ch;
      count_changes(count, nodes[i].first, nodes[i].second, nodes[i + 1].first, nodes[i + 1].second,
                    kOuterResolution * (cR - cL), ch);
      for (double x : ch) ends.emplace_back(x, count(x));
    }
    ends.push_back(nodes.back());
    if (ends.size() > 2 && depth > 0) {
      for (std::size_t i = 0; i + 1 < ends.size(); ++i)
        self(self, ends[i].first, ends[i].second, ends[i + 1].first, ends[i + 1].second, depth - 1);
      return;
    }
    if (depth == 0 || err <= std::max(kRelTol * l1, kRelTol * (hi - lo) * width_s * gscale)) {
      sum += v, error += err;
      return;
    }
    const double mid = 0.5 * (lo + hi);
    const std::size_t nmid = count(mid);
    self(self, lo, nlo, mid, nmid, depth - 1);
    self(self, mid, nmid, hi, nhi, depth - 1);
  };
  c.insert(c.begin(), cL);
  c.push_back(cR);
  std::vector<std::size_t> n;
  for (double x : c) n.push_back(count(x));
  for (std::size_t i = 0; i + 1 < c.size(); ++i) outer(outer, c[i], n[i], c[i + 1], n[i + 1], kOuterDepth);
  // Each line's own error, at most inner_error, enters with the outer
  // weights (they sum to the c-range).
  error += inner_error * (cR - cL);
  // As quadrature.cpp: an error estimate a thousand times the requested
  // accuracy is reported, not returned.
  const double volume = (x1 - x0) * (y1 - y0);
  const double bound = 1e3 * kCellTolerance * std::max(std::abs(sum), volume * gscale);
  if (!(error <= bound)) {
    char msg[500];
    std::snprintf(msg, sizeof msg,
                  "diagonal-lax-oleinik: cell [%.17g, %.17g] x [%.17g, %.17g] at t = %g%s: quadrature in (s, c) "
                  "did not converge (error estimate %g > bound %g)",
                  x0, x1, y0, y1, t, what.c_str(), error, bound);
    throw std::runtime_error(msg);
  }
  return sum;
}

// At t = 0 the data themselves, by the engine of quadrature.hpp (their
// breaks are lines and circles it knows), on cells inside the periodic box
// (there the data need no wrapping).
bool DiagonalLines::data_cell(const Box<2>& cell, double t) const {
  if (t > 0.0) return false;
  if (!(L_ > 0)) return true;
  for (int i = 0; i < 2; ++i)
    if (cell.lo[i] < lo_[i] || cell.hi[i] > lo_[i] + L_) return false;
  return true;
}

double DiagonalLines::own_cell_integral(const Box<2>& cell, double t) const {
  if (data_cell(cell, t)) return cell_integral(*u0_, cell, 0.0);
  return by_lines(cell, t, nullptr, true, [&](CellLines& lines) { return integrate(lines, 0.0, outer_splits(lines)); });
}

std::vector<double> DiagonalLines::own_cell_deviations(const Box<2>& cell, double t, double k,
                                                       const std::vector<double>& ps) const {
  for (double p : ps)
    if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation: p >= 1");
  if (data_cell(cell, t)) return cell_deviations(*u0_, cell, 0.0, k, ps);
  // One set of outer splits (breaks and level crossings) and of lines for
  // every p: the p after the first find their lines solved (and, where
  // their inner rules agree, their nodes' values too).
  // Galilean pieces have closed forms for p = 1 and 2 only.
  const bool closed = std::all_of(ps.begin(), ps.end(), [](double p) { return p == 1.0 || p == 2.0; });
  return by_lines(cell, t, &k, closed, [&](CellLines& lines) {
    const auto splits = outer_splits(lines);
    std::vector<double> out;
    for (double p : ps) out.push_back(integrate(lines, p, splits));
    return out;
  });
}

}  // namespace sphconv::reference
