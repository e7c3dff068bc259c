#include "reference/lax_oleinik.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reference/gauss_kronrod_unit.hpp"
#include "reference/period_budget.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

// One-sided points of a break y of u0: y ∓ δ.  Not the neighbouring doubles:
// periodic data shift y by k·period, which rounds away an ulp-sized offset
// and would evaluate u0 on the wrong side of its jump.  δ = 1e-12 (1 + |y|)
// costs at most δ·|u0'| in a one-sided limit, and a foot within δ of a jump
// is a fan edge, which the fan candidates cover.
double delta(double y) { return 1e-12 * (1 + std::abs(y)); }
double below(double y) { return y - delta(y); }
double above(double y) { return y + delta(y); }

// Whether the characteristic map rises from (ya, Xa) to (yb, Xb), ya < yb,
// with a secant slope of at least 1e-2 (φ' averages 1 over a period).  Next
// to a shock just formed φ' dips below zero on a fold narrower than the
// samples, and the secants over it are small (about φ'' h²/12 for samples h
// apart: 1e-5 for sin 2πx at t = 1/(2π)), not negative: found by an
// adversarial check where the table took the wrong root within 1e-8 of
// shocks 1e-7 to 3e-5 of their age old.  Such samples leave the foot to the
// search.
bool steep_enough(double ya, double Xa, double yb, double Xb) { return Xb - Xa > 1e-2 * (yb - ya); }

// The root of phi, increasing and smooth on [a, b], given phi(a) <= 0 <=
// phi(b): the secant method from the two ends, each step kept inside the
// bracket of the values seen (regula falsi where a secant step leaves it),
// until a step is within 2 ulps; TOMS 748 (bracketed_root) on the bracket
// left where it has not converged after 8 values.  Written out because the library's bracketing
// solvers finish by narrowing the bracket to adjacent doubles from both
// sides, two or three values of phi after the secant has converged: on the
// foot table's brackets (a small fraction of a grid cell, where phi is
// nearly linear) this takes 2–3 values of u0 a root against about 5.
template <class Phi>
double secant_root(const Phi& phi, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  // The iterates: p (the older) and q, the end of smaller |phi| last.
  double p = a, fp = fa, q = b, fq = fb;
  if (std::abs(fa) < std::abs(fb)) std::swap(p, q), std::swap(fp, fq);
  for (int k = 0; k < 8; ++k) {
    double y = q - fq * (q - p) / (fq - fp);
    // Converged: the step is within 2 ulps, so the last iterate (the last
    // point phi was asked at) is the root to within about that.
    if (k > 0 && std::abs(y - q) <= 2 * std::numeric_limits<double>::epsilon() * std::abs(q)) return q;
    if (!(y > a && y < b)) y = a - fa * (b - a) / (fb - fa);
    if (!(y > a && y < b)) break;
    const double fy = phi(y);
    if (fy == 0.0) return y;
    if (fy < 0.0)
      a = y, fa = fy;
    else
      b = y, fb = fy;
    p = q, fp = fq, q = y, fq = fy;
  }
  return bracketed_root(phi, a, b, fa, fb);
}

}  // namespace

LaxOleinikProfile::LaxOleinikProfile(std::shared_ptr<const Profile> u0,
                                     ScalarFlux f, double umin, double umax,
                                     double period, double p0)
    : u0_(std::move(u0)), f_(std::move(f)), umin_(umin), umax_(umax),
      L_(period), p0_(p0) {
  static std::atomic<std::uint64_t> profiles{0};
  id_ = ++profiles;
  // Exact where the flux knows the range of f'' (polynomial, sine, cosine);
  // otherwise f'' sampled at 65 points.
  bool convex = true;
  if (f_.d2f_range)
    convex = f_.d2f_range(umin_, umax_).first > 0;
  else
    for (int i = 0; i <= 64; ++i) convex = convex && f_.d2f(umin_ + (umax_ - umin_) * i / 64) > 0;
  if (!convex)
    throw std::invalid_argument("lax-oleinik: the flux must be strictly convex on the data's range");
}

double LaxOleinikProfile::integral(double a, double b) const {
  if (a == b) return 0.0;
  const double sg = a < b ? 1.0 : -1.0;
  if (a > b) std::swap(a, b);
  auto s = u0_->breaks(a, b, 0.0);
  s.insert(s.begin(), a);
  s.push_back(b);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    sum += gauss_kronrod_unit([&](double y) { return u0_->value(y, 0.0); }, s[i],
                              s[i + 1], 10, 1e-14);
  return sg * sum;
}

double LaxOleinikProfile::inverse_speed(double v, double lo, double hi) const {
  if (lo > hi) std::swap(lo, hi);
  return bracketed_root([&](double w) { return f_.df(w) - v; }, lo, hi);
}

std::vector<LaxOleinikProfile::Candidate> LaxOleinikProfile::candidates(
    double x, double t, double ylo, double yhi, double span) const {
  std::vector<Candidate> out;
  auto u0 = [&](double y) { return u0_->value(y, 0.0); };
  auto phi = [&](double y) { return y + t * f_.df(u0(y)) - x; };
  auto s = u0_->breaks(ylo, yhi, 0.0);
  s.insert(s.begin(), ylo);
  s.push_back(yhi);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    // Feet of characteristics inside the smooth piece (open at its ends,
    // where u0 takes its one-sided limits).
    const double p = i == 0 ? s[i] : above(s[i]);
    const double q = i + 2 == s.size() ? s[i + 1] : below(s[i + 1]);
    if (!(q > p)) continue;  // a piece shorter than 2δ: no interior feet
    const int n = std::max(8, static_cast<int>(96 * (q - p) / span));
    const double phi_p = phi(p), phi_q = phi(q);
    for (double y : sampled_roots(phi, p, q, n)) out.push_back({y, u0(y), 0.0});
    if (phi_p == 0.0) out.push_back({p, u0(p), 0.0});
    // The gaps (s_i, p) and (q, s_{i+1}) of width δ next to a break are in
    // the piece but not searched.  A foot there belongs to an x within
    // ~δ (1 + t |f''| |u0'|) of the image of the break, just outside the fan
    // of an increasing jump (or by the shock of a decreasing one): neither
    // the piece's roots nor the fan test v ∈ [f'(wl), f'(wr)] cover it, and
    // without this no candidate was left at all ("no foot found" next to
    // the edges of the Burgers fan −1 | 1).  phi at the break itself is
    // y + t f'(w) − x with w the one-sided value, u0(p) or u0(q); a sign
    // change across the gap puts the foot in it, and p (or q) stands for it,
    // off by at most δ: the accuracy of the one-sided limits themselves.
    const auto across = [](double a, double b) { return a == 0.0 || (a > 0.0) != (b > 0.0); };
    if (i > 0 && phi_p != 0.0 && across(s[i] + t * f_.df(u0(p)) - x, phi_p)) out.push_back({p, u0(p), 0.0});
    if (i + 2 < s.size() && (phi_q == 0.0 || across(s[i + 1] + t * f_.df(u0(q)) - x, phi_q)))
      out.push_back({q, u0(q), 0.0});
  }
  // Increasing jumps whose fan covers x: G is stationary there.
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double y = s[i], wl = u0(below(y)), wr = u0(above(y));
    const double v = (x - y) / t;
    if (wl < wr && f_.df(wl) <= v && v <= f_.df(wr))
      out.push_back({y, inverse_speed(v, wl, wr), 0.0});
  }
  std::sort(out.begin(), out.end(),
            [](const Candidate& a, const Candidate& b) { return a.y < b.y; });
  // G_x(y_k) − G_x(y_0) = ∫_{y_0}^{y_k} u0 + t (L(v_k) − L(v_0)),
  // L(v) = v w − f(w) with f'(w) = v.
  auto L = [&](const Candidate& c) {
    const double v = (x - c.y) / t;
    return v * c.w - f_.f(c.w);
  };
  double acc = 0.0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (k > 0) acc += integral(out[k - 1].y, out[k].y);
    out[k].G = acc + t * (L(out[k]) - L(out[0]));
  }
  return out;
}

LaxOleinikProfile::Candidate LaxOleinikProfile::best(double x, double t, double ylo, double yhi,
                                                     double span) const {
  const auto c = candidates(x, t, ylo, yhi, span);
  if (c.empty())
    throw std::runtime_error("lax-oleinik: no foot found (data out of bounds?)");
  return *std::min_element(c.begin(), c.end(),
                           [](const Candidate& a, const Candidate& b) { return a.G < b.G; });
}

LaxOleinikProfile::Candidate LaxOleinikProfile::best(double x, double t) const {
  // f' increasing: every foot lies in [x − t f'(umax), x − t f'(umin)].
  const double pad = 1e-12 * (1 + std::abs(x));
  const double ylo = x - t * f_.df(umax_) - pad, yhi = x - t * f_.df(umin_) + pad;
  return best(x, t, ylo, yhi, yhi - ylo);
}

double LaxOleinikProfile::value(double x, double t) const {
  if (t <= 0.0) return u0_->value(x, 0.0);
  if (umin_ == umax_) return umin_;
  return best_anywhere(x, t).w;
}

double LaxOleinikProfile::foot(double x, double t) const { return best_anywhere(x, t).y; }

LaxOleinikProfile::Candidate LaxOleinikProfile::best_anywhere(double x, double t) const {
  return best_anywhere(x, t, foot_grid(t));
}

LaxOleinikProfile::Candidate LaxOleinikProfile::best_anywhere(double x, double t, const FootGrid* grid) const {
  Candidate c;
  if (solve_on_table(x, t, grid, &c) || solve_on_branch(x, t, grid, &c)) return c;
  double ylo = 0.0, yhi = 0.0;
  if (grid_bracket(x, grid, &ylo, &yhi)) return best_between(x, t, ylo, yhi, nullptr);
  return best(x, t);
}

LaxOleinikProfile::FootPath LaxOleinikProfile::foot_path(double x, double t) const {
  const FootGrid* grid = foot_grid(t);
  Candidate c;
  if (solve_on_table(x, t, grid, &c)) return FootPath::table;
  if (solve_on_branch(x, t, grid, &c)) return FootPath::branch;
  return FootPath::search;
}

double LaxOleinikProfile::landing(double y, double t) const { return y + t * f_.df(u0_->value(y, 0.0)); }

void LaxOleinikProfile::prepare(double t) const {
  if (!(L_ > 0.0) || t <= 0.0 || umin_ == umax_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (grids_.count(t)) return;
  }
  std::shared_ptr<const FootGrid> grid;
  try {
    // Eight points by the whole-range search, then each level's midpoints
    // in the bracket of their two neighbours' feet (y* nondecreasing):
    // 8 whole-range searches and 248 short ones, not 256 whole-range ones.
    constexpr int coarse = kFootGrid / 8;
    auto g = std::make_shared<FootGrid>();
    std::vector<double>& Y = g->Y;
    Y.resize(kFootGrid + 1);
    for (int i = 0; i < kFootGrid; i += coarse) Y[i] = best(p0_ + L_ * i / kFootGrid, t).y;
    Y[kFootGrid] = Y[0] + L_;
    for (int step = coarse; step > 1; step /= 2)
      for (int i = step / 2; i < kFootGrid; i += step)
        Y[i] = best_between(p0_ + L_ * i / kFootGrid, t, Y[i - step / 2], Y[i + step / 2], nullptr).y;
    // The table (foot_grid in lax_oleinik.hpp): grid cells −1 .. kFootGrid,
    // their ends the grid's feet (extended by the period).
    constexpr int cells = kFootGrid + 2;
    const auto end_of = [&](int j) {  // the foot of grid point j, −1 <= j <= kFootGrid + 1
      return j < 0 ? Y[kFootGrid - 1] - L_ : j > kFootGrid ? Y[1] + L_ : Y[j];
    };
    // Samples per cell: kTableSamples, and at least the whole-range search's
    // density (96 per width of the range, candidates()).  Next to a shock
    // just formed the feet of one grid cell span a wide range of y (the
    // foot map is steep there) around a fold only a few samples of that
    // density wide, which eight samples of the cell missed.
    // A cell that would need more than 4096 (t so small that the range is
    // a tiny part of a grid cell) is left to the search.
    const double span = t * (f_.df(umax_) - f_.df(umin_));
    g->start.resize(cells + 1);
    g->start[0] = 0;
    std::vector<unsigned char> too_dense(cells, 0);
    for (int c = 0; c < cells; ++c) {
      const double dense = std::ceil(96.0 * (end_of(c) - end_of(c - 1)) / span);
      too_dense[c] = !(dense <= 4096.0);
      const double n = too_dense[c] ? kTableSamples : std::max(dense, double{kTableSamples});
      g->start[c + 1] = g->start[c] + static_cast<std::uint32_t>(n);
    }
    g->y.resize(g->start[cells] + 1);
    for (int c = 0; c < cells; ++c) {
      const double a = end_of(c - 1), b = end_of(c);
      const std::uint32_t q0 = g->start[c], n = g->start[c + 1] - q0;
      for (std::uint32_t q = 0; q < n; ++q) g->y[q0 + q] = q == 0 ? a : a + (b - a) * q / n;
    }
    g->y.back() = end_of(kFootGrid + 1);
    g->X.resize(g->y.size());
    for (std::size_t q = 0; q < g->y.size(); ++q) g->X[q] = landing(g->y[q], t);
    // Equal ends: a fan's jump is the foot of them all.  A break of u0 (and
    // its one-sided points, δ off it) marks the cells it is in or next to.
    const auto first = [&](int c) { return g->y[g->start[c]]; };
    const auto last = [&](int c) { return g->y[g->start[c + 1]]; };
    g->smooth.assign(cells, 1);
    for (int c = 0; c < cells; ++c) g->smooth[c] = last(c) > first(c) && !too_dense[c];
    for (double b : u0_->breaks(below(g->y.front()), above(g->y.back()), 0.0))
      for (int c = 0; c < cells; ++c)
        if (below(b) <= last(c) && above(b) >= first(c)) g->smooth[c] = 0;
    g->increasing = g->smooth;
    for (int c = 0; c < cells; ++c)
      for (std::uint32_t q = g->start[c]; q < g->start[c + 1] && g->increasing[c]; ++q)
        g->increasing[c] = steep_enough(g->y[q], g->X[q], g->y[q + 1], g->X[q + 1]);
    grid = std::move(g);
  } catch (const std::runtime_error&) {
    grid = nullptr;  // a grid point without a foot: each search takes the whole range, and reports it
  }
  if (grid) {
    // The shocks, as breaks() finds them (through the grid and its table,
    // which do not need them), with their feet.
    auto g = std::make_shared<FootGrid>(*grid);
    try {
      const auto x = shocks(p0_, p0_ + L_, t, g.get(), &g->shocks);
      g->shocks_known = true;
      std::lock_guard<std::mutex> lock(mutex_);
      if (cache_.size() > 64) cache_.clear();
      cache_.try_emplace(t, x);
    } catch (const std::runtime_error&) {
      g->shocks.clear();  // breaks() will report it; feet next to shocks are searched for
    }
    grid = std::move(g);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (grids_.size() > 64) grids_.clear();
  grids_[t] = grid;
}

bool LaxOleinikProfile::period_shocks(double t, std::vector<Shock>* out) const {
  if (!(L_ > 0.0) || t <= 0.0 || umin_ == umax_) return false;
  prepare(t);
  std::shared_ptr<const FootGrid> grid;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = grids_.find(t);
    if (it == grids_.end()) return false;
    grid = it->second;
  }
  if (!grid || !grid->shocks_known) return false;
  *out = grid->shocks;
  return true;
}

const LaxOleinikProfile::FootGrid* LaxOleinikProfile::foot_grid(double t) const {
  if (!(L_ > 0.0) || t <= 0.0 || umin_ == umax_) return nullptr;  // prepare() builds none
  thread_local struct {
    std::uint64_t id = 0;
    double t = 0.0;
    std::shared_ptr<const FootGrid> grid;
  } last;
  if (last.id == id_ && last.t == t) return last.grid.get();
  std::shared_ptr<const FootGrid> grid;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = grids_.find(t);
    if (it == grids_.end()) return nullptr;  // not prepared: not remembered either, so a later prepare(t) is seen
    grid = it->second;
  }
  last.id = id_, last.t = t, last.grid = std::move(grid);
  return last.grid.get();
}

bool LaxOleinikProfile::grid_place(double x, const FootGrid* grid, GridPlace* place) const {
  if (!grid) return false;
  const double s = (x - p0_) / L_, k = std::floor(s);
  if (!std::isfinite(s) || std::abs(k) > 1e12) return false;
  place->k = k;
  place->xr = k == 0.0 ? x : x - k * L_;
  place->i = std::clamp(static_cast<long>(std::floor((s - k) * kFootGrid)), 0L, long{kFootGrid} - 1);
  return true;
}

bool LaxOleinikProfile::grid_bracket(double x, const FootGrid* grid, double* ylo, double* yhi) const {
  GridPlace at;
  if (!grid_place(x, grid, &at)) return false;
  const long M = kFootGrid, i = at.i;
  const double k = at.k;
  // The grid's periodic extension: y*(X_j) for any j.
  const auto Y = [&](long j) {
    const long q = j < 0 ? -1 : j > M ? 1 : 0;
    return grid->Y[j - q * M] + static_cast<double>(q) * L_;
  };
  *ylo = Y(i - 1) + k * L_;
  *yhi = Y(i + 2) + k * L_;
  return true;
}

bool LaxOleinikProfile::solve_on_table(double x, double t, const FootGrid* grid, Candidate* c) const {
  GridPlace at;
  if (!grid_place(x, grid, &at)) return false;
  const long i = at.i;
  const double k = at.k, xr = at.xr;  // xr in the period's own frame (u0 has period L): the table's
  // x's bracket, grid cells i − 1 .. i + 1: table cells i .. i + 2.
  for (long cell = i; cell <= i + 2; ++cell)
    if (!grid->increasing[static_cast<std::size_t>(cell)]) return false;
  const double* X = grid->X.data();
  const long lo = grid->start[i], hi = grid->start[i + 3];
  if (!(X[lo] <= xr && xr <= X[hi])) return false;  // the rounding of s put x past its bracket
  const long j = std::min(hi - 1, static_cast<long>(std::upper_bound(X + lo, X + hi + 1, xr) - X) - 1);
  const double* y = grid->y.data();
  // φ − x as landing() computes φ (so that its signs agree with the
  // table's), keeping the last u0 it read: the secant returns that point.
  double last_y = NAN, last_u0 = NAN;
  const auto phi = [&](double v) {
    last_y = v, last_u0 = u0_->value(v, 0.0);
    return v + t * f_.df(last_u0) - xr;
  };
  const double foot = secant_root(phi, y[j], y[j + 1], X[j] - xr, X[j + 1] - xr);
  c->y = k == 0.0 ? foot : foot + k * L_;
  c->w = foot == last_y ? last_u0 : u0_->value(foot, 0.0);
  c->G = 0.0;
  return true;
}

bool LaxOleinikProfile::solve_on_branch(double x, double t, const FootGrid* grid, Candidate* c) const {
  GridPlace at;
  if (!grid || !grid->shocks_known || !grid_place(x, grid, &at)) return false;
  const long i = at.i;
  const double k = at.k, xr = at.xr;
  for (long cell = i; cell <= i + 2; ++cell)
    if (!grid->smooth[static_cast<std::size_t>(cell)]) return false;  // a fan or a break of u0
  // x's foot is at least the right foot of every shock left of x and at
  // most the left foot of every shock right of it (y* nondecreasing): the
  // nearest ones, the period's shocks a period either way included.
  const double* y = grid->y.data();
  const double* X = grid->X.data();
  long lo = grid->start[i], hi = grid->start[i + 3];  // the bracket's samples
  double ya = y[lo], yb = y[hi];
  bool shock_a = false, shock_b = false;  // an end that is a shock's foot, not a sample
  for (double q : {-L_, 0.0, L_})
    for (const Shock& sh : grid->shocks) {
      const double xs = sh.x + q;
      if (xs == xr) return false;  // at the shock: either foot, the search decides
      if (xs < xr && sh.y_right + q > ya) ya = sh.y_right + q, shock_a = true;
      if (xs > xr && sh.y_left + q < yb) yb = sh.y_left + q, shock_b = true;
    }
  if (!(yb > ya)) return false;
  // The samples strictly inside (ya, yb), on x's branch: their landings
  // increase (else a shock the list has not is there).  The bracket is
  // narrowed to the last at or left of x and the first right of it.
  if (shock_a)
    while (lo <= hi && !(y[lo] > ya)) ++lo;
  if (shock_b)
    while (hi >= lo && !(y[hi] < yb)) --hi;
  for (long m = lo + 1; m <= hi; ++m)
    if (!steep_enough(y[m - 1], X[m - 1], y[m], X[m])) return false;
  long m = lo;
  while (m <= hi && X[m] <= xr) ++m;
  long ia = -1, ib = -1;  // the ends' samples, or −1 (a shock's foot)
  if (m > lo) ya = y[m - 1], ia = m - 1;
  if (m <= hi) yb = y[m], ib = m;
  if (ia < 0 && !shock_a) return false;  // x left of its bracket's first landing (rounding of s)
  if (ib < 0 && !shock_b) return false;
  double last_y = NAN, last_u0 = NAN;
  const auto phi = [&](double v) {
    last_y = v, last_u0 = u0_->value(v, 0.0);
    return v + t * f_.df(last_u0) - xr;
  };
  const double fa = ia >= 0 ? X[ia] - xr : phi(ya), fb = ib >= 0 ? X[ib] - xr : phi(yb);
  if (!(fa <= 0.0 && fb >= 0.0)) return false;  // x not on this branch (within rounding of a shock)
  const double foot = secant_root(phi, ya, yb, fa, fb);
  c->y = k == 0.0 ? foot : foot + k * L_;
  c->w = foot == last_y ? last_u0 : u0_->value(foot, 0.0);
  c->G = 0.0;
  return true;
}

LaxOleinikProfile::Candidate LaxOleinikProfile::best_between(double x, double t, double ylo, double yhi,
                                                             double* gap) const {
  if (gap) *gap = std::numeric_limits<double>::quiet_NaN();
  // As best(x, t): the whole range (its width sets the sampling density) and
  // its pad; the bracket is padded alike (a foot at ylo itself, found
  // within rounding of it, stays inside) and kept inside the range.
  const double pad = 1e-12 * (1 + std::abs(x));
  const double lo = x - t * f_.df(umax_) - pad, hi = x - t * f_.df(umin_) + pad;
  ylo = std::max(lo, ylo), yhi = std::min(hi, yhi);  // ylo = −∞, yhi = ∞: no bound that side
  const double pad_y = 1e-12 * (1 + std::abs(ylo) + std::abs(yhi));
  const double a = std::max(lo, ylo - pad_y), b = std::min(hi, yhi + pad_y);
  if (!(b > a)) return best(x, t);  // not a bracket of x's foot after all
  const auto c = candidates(x, t, a, b, hi - lo);
  if (c.empty())
    throw std::runtime_error("lax-oleinik: no foot found (data out of bounds?)");
  // G is measured from the first candidate (c[0].G = 0), the comparison
  // best() makes.
  if (gap && c.size() == 3 && c[1].G > std::max(c[0].G, c[2].G)) *gap = c[2].G - c[0].G;
  return *std::min_element(c.begin(), c.end(), [](const Candidate& p, const Candidate& q) { return p.G < q.G; });
}

double LaxOleinikProfile::foot(double x, double t, double ylo, double yhi, double* gap) const {
  if (t <= 0.0 || umin_ == umax_) {
    if (gap) *gap = std::numeric_limits<double>::quiet_NaN();
    return foot(x, t);
  }
  return best_between(x, t, ylo, yhi, gap).y;
}

// Without a shock in (xa, xb), the feet in (ya, yb) are carried monotonically
// into [xa, xb]; feet absorbed by a shock land elsewhere, and a decreasing
// jump of u0 among them is a shock itself.
bool LaxOleinikProfile::smooth_between(double xa, double ya, double xb,
                                       double yb, double t, int samples) const {
  if (yb < ya) return false;
  const double tol = 1e-12 * (1 + std::abs(xa) + std::abs(xb));
  auto u0 = [&](double y) { return u0_->value(y, 0.0); };
  std::vector<std::pair<double, double>> land;  // (foot, landing)
  const int K = samples;
  // ya == yb: both ends on one fan (an increasing jump of u0), no feet between.
  for (int k = 1; k < K && yb > ya; ++k) {
    const double y = ya + (yb - ya) * k / K;
    land.push_back({y, y + t * f_.df(u0(y))});
  }
  for (double y : u0_->breaks(ya, yb, 0.0)) {
    const double wl = u0(below(y)), wr = u0(above(y));
    if (wl > wr) return false;
    land.push_back({y, y + t * f_.df(wl)});
    land.push_back({y, y + t * f_.df(wr)});
  }
  std::sort(land.begin(), land.end());
  double last = xa - tol;
  for (const auto& [y, X] : land) {
    if (X < last - tol || X > xb + tol) return false;
    last = std::max(last, X);
  }
  return true;
}

std::vector<double> LaxOleinikProfile::shocks(double a, double b, double t, const FootGrid* grid,
                                              std::vector<Shock>* with_feet) const {
  const int M = L_ > 0 ? 128 : 32;
  std::vector<double> x(M + 1), y(M + 1), out;
  const auto foot = [&](double v, double) { return best_anywhere(v, t, grid).y; };
  for (int i = 0; i <= M; ++i) {
    x[i] = i == M ? b : a + (b - a) * i / M;
    y[i] = foot(x[i], t);
  }
  for (int i = 0; i < M; ++i) {
    if (smooth_between(x[i], y[i], x[i + 1], y[i + 1], t)) continue;
    // Bisection on "the minimiser jumps in (xl, xm)": hand-written because
    // the predicate is a set property, not a function's sign.
    double xl = x[i], yl = y[i], xh = x[i + 1];
    while (xh - xl > 4e-16 * (1 + std::abs(xl))) {
      const double xm = 0.5 * (xl + xh), ym = foot(xm, t);
      if (!smooth_between(xl, yl, xm, ym, t))
        xh = xm;
      else
        xl = xm, yl = ym;
    }
    out.push_back(0.5 * (xl + xh));
    if (with_feet) with_feet->push_back({out.back(), yl, foot(xh, t)});
  }
  return out;
}

std::vector<double> LaxOleinikProfile::breaks(double a, double b,
                                              double t) const {
  if (t <= 0.0) return u0_->breaks(a, b, 0.0);
  std::vector<double> out;
  if (L_ > 0) {
    std::vector<double> per;
    bool found = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = cache_.find(t);
      if (it != cache_.end()) per = it->second, found = true;
    }
    if (!found) {
      // Computed outside the lock (two threads may both compute it; the
      // results are identical).
      per = shocks(p0_, p0_ + L_, t, foot_grid(t));
      std::lock_guard<std::mutex> lock(mutex_);
      if (cache_.size() > 64) cache_.clear();
      cache_[t] = per;
    }
    const double k0 = std::floor((a - p0_) / L_), k1 = std::floor((b - p0_) / L_);
    check_period_budget(k0, k1, "a periodic Lax–Oleinik solution (period " + std::to_string(L_) + ")");
    for (double k = k0; k <= k1; k += 1.0)
      for (double s : per) out.push_back(s + k * L_);
  } else {
    out = shocks(a, b, t, nullptr);
  }
  const auto im = images(a, b, t);
  out.insert(out.end(), im.begin(), im.end());
  return clip_sorted(out, a, b);
}

std::vector<double> LaxOleinikProfile::images(double a, double b, double t) const {
  if (t <= 0.0) return {};
  std::vector<double> out;
  // Images of u0's breaks along the characteristics from their two sides.
  const double ylo = a - t * f_.df(umax_), yhi = b - t * f_.df(umin_);
  // Only live ones are listed: an image absorbed by a shock has its foot
  // elsewhere.
  for (double y : u0_->breaks(ylo, yhi, 0.0))
    for (double w : {u0_->value(below(y), 0.0), u0_->value(above(y), 0.0)}) {
      const double x = y + t * f_.df(w);
      if (x > a && x < b && std::abs(foot(x, t) - y) <= 1e-12 * (1 + std::abs(y)))
        out.push_back(x);
    }
  return clip_sorted(out, a, b);
}

}  // namespace sphconv::reference
