// The fixed-rule path of the cell quadrature (chebyshev_cell.hpp).
#include "reference/chebyshev_cell.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "reference/chebyshev_series_3d.hpp"
#include "reference/gauss_kronrod_unit.hpp"
#include "reference/level_tangency.hpp"
#include "reference/roots.hpp"
#include "reference/tensor_values.hpp"

namespace sphconv::reference {

namespace chebyshev {

namespace {
// Per degree 1 .. 64, each built on its first use (once, under call_once):
// building all 64 cosine matrices up front took 0.7 ms, the whole norms of
// a small 1D run, where the rules use three degrees.
// One set of tables per build function.
constexpr int kMaxTabulated = 64;
template <std::vector<double> (*build)(int)>
const std::vector<double>& tabulated(int n) {
  static std::array<std::once_flag, kMaxTabulated + 1> once;
  static std::array<std::vector<double>, kMaxTabulated + 1> tables;
  if (!(n >= 1 && n <= kMaxTabulated)) {
    thread_local std::vector<double> other;
    other = build(n);
    return other;
  }
  std::call_once(once[n], [n] { tables[n] = build(n); });
  return tables[n];
}
std::vector<double> make_cos_table(int n) {
  std::vector<double> t(2 * std::max(n, 0));
  for (int i = 0; i < 2 * n; ++i) t[i] = std::cos(std::numbers::pi * i / n);
  return t;
}
}  // namespace

// The degrees the rules use (8, the guesses between it and 16 — or, in 1D,
// between 16 and 32 — 16, 32, and one more along r for the radial weight)
// are tabulated.
const std::vector<double>& cos_table(int n) { return tabulated<make_cos_table>(n); }

namespace {
// cos(π j k / n) for j, k = 0..n, row k: the matrix of the transform below.
std::vector<double> make_cos_matrix(int n) {
  const std::vector<double>& cs = cos_table(n);
  std::vector<double> t((n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j) t[k * (n + 1) + j] = cs[(j * k) % (2 * n)];
  return t;
}
const std::vector<double>& cos_matrix(int n) { return tabulated<make_cos_matrix>(n); }
}  // namespace

std::vector<double> coefficients(const std::vector<double>& f) {
  const int n = static_cast<int>(f.size()) - 1;
  std::vector<double> a(n + 1, 0.0);
  if (n == 0) {
    a[0] = f[0];
    return a;
  }
  // cos(π j k / n) = cos(π i / n) with i = j k mod 2n: 2n values, exact
  // at the symmetric points.
  const std::vector<double>& C = cos_matrix(n);
  thread_local std::vector<double> g;
  g.resize(n + 1);
  for (int j = 0; j <= n; ++j) g[j] = (j == 0 || j == n ? 0.5 : 1.0) * f[j];
  for (int k = 0; k <= n; ++k) {
    const double* row = &C[k * (n + 1)];
    double s = 0.0;
    for (int j = 0; j <= n; ++j) s += g[j] * row[j];
    a[k] = (k == 0 || k == n ? 1.0 : 2.0) * s / n;
  }
  return a;
}

double value(const std::vector<double>& a, double x) {
  double b1 = 0.0, b2 = 0.0;
  for (std::size_t k = a.size(); k-- > 1;) {
    const double b0 = a[k] + 2.0 * x * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  return a.empty() ? 0.0 : a[0] + x * b1 - b2;
}

namespace {

// ∫T_k and 1/(2k) for k below kTabulated: the antiderivative and the
// integral run once for every line of every 3D level-split cell
// (monotone_abs_integral), where these divisions were most of the time.
constexpr std::size_t kTabulated = 128;
double t_integral_formula(std::size_t m) { return m % 2 ? 0.0 : 2.0 / (1.0 - static_cast<double>(m * m)); }
struct SeriesTables {
  std::array<double, kTabulated> t_integral{}, half_reciprocal{};
};
const SeriesTables& series_tables() {
  static const SeriesTables t = [] {
    SeriesTables s;
    for (std::size_t k = 0; k < kTabulated; ++k) {
      s.t_integral[k] = t_integral_formula(k);
      s.half_reciprocal[k] = k ? 1.0 / (2.0 * static_cast<double>(k)) : 0.0;
    }
    return s;
  }();
  return t;
}
double half_reciprocal(std::size_t k) {
  return k < kTabulated ? series_tables().half_reciprocal[k] : 1.0 / (2.0 * static_cast<double>(k));
}

}  // namespace

void antiderivative(const std::vector<double>& a, std::vector<double>& A) {
  const std::size_t n = a.size();
  if (&A == &a) throw std::invalid_argument("chebyshev::antiderivative: the output is the input");
  A.assign(n + 1, 0.0);
  auto at = [&](std::size_t k) { return k < n ? a[k] : 0.0; };
  for (std::size_t k = 1; k <= n; ++k) A[k] = ((k == 1 ? 2.0 : 1.0) * at(k - 1) - at(k + 1)) * half_reciprocal(k);
}

std::vector<double> antiderivative(const std::vector<double>& a) {
  std::vector<double> A;
  antiderivative(a, A);
  return A;
}

double t_integral(std::size_t m) { return m < kTabulated ? series_tables().t_integral[m] : t_integral_formula(m); }
double t_product(std::size_t k, std::size_t l) { return 0.5 * (t_integral(k + l) + t_integral(k > l ? k - l : l - k)); }

std::vector<double> derivative(const std::vector<double>& a) {
  const std::size_t n = a.size();
  if (n <= 1) return {0.0};
  std::vector<double> d(n + 1, 0.0);
  for (std::size_t k = n - 1; k-- > 0;) d[k] = d[k + 2] + 2.0 * static_cast<double>(k + 1) * a[k + 1];
  d[0] *= 0.5;
  d.resize(n - 1);
  return d;
}

double integral(const std::vector<double>& a) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); k += 2) s += a[k] * t_integral(k);
  return s;
}

double square_integral(const std::vector<double>& a) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t l = 0; l < a.size(); ++l) s += a[k] * a[l] * t_product(k, l);
  return s;
}

std::vector<double> roots(const std::vector<double>& a, double lo, double hi) {
  std::vector<double> out;
  if (!(hi > lo) || a.size() <= 1) return out;
  const auto d = derivative(a);
  const auto P = [&](double x) { return value(a, x); };
  const auto D = [&](double x) { return value(d, x); };
  // The common case of a small cell, first: P of one sign on [−1, 1] (no
  // root), or strictly monotone there (P' of one sign: one root at most,
  // bracketed by the ends).  The sampling below costs 16 (n + 1) series
  // evaluations; these two tests, two.
  // (The margins bound P on [−1, 1]; an interval reaching past it is sampled.)
  const bool inside = lo >= -1.0 && hi <= 1.0;
  if (inside && sign_margin(a) > 0.0) return out;
  if (inside && sign_margin(d) > 0.0) {
    const double p_lo = P(lo), p_hi = P(hi);
    if (p_lo != 0.0 && p_hi != 0.0 && (p_lo > 0) != (p_hi > 0)) out.push_back(bracketed_root(P, lo, hi, p_lo, p_hi));
    return out;
  }
  // Eight samples per degree: a polynomial of degree n has at most n roots
  // and n − 1 extrema, so a sign change of P or P' between two samples is
  // almost always one root or one extremum.
  const int m = 8 * static_cast<int>(a.size());
  double x0 = lo, p0 = P(lo), d0 = D(lo);
  for (int i = 1; i <= m; ++i) {
    const double x1 = i == m ? hi : lo + (hi - lo) * i / m;
    const double p1 = P(x1), d1 = D(x1);
    if (p1 == 0.0 && i < m) out.push_back(x1);
    if (p0 != 0.0 && p1 != 0.0 && (p0 > 0) != (p1 > 0)) {
      out.push_back(bracketed_root(P, x0, x1, p0, p1));
    } else if (p0 != 0.0 && p1 != 0.0 && d0 != 0.0 && d1 != 0.0 && (d0 > 0) != (d1 > 0)) {
      // An extremum between samples of one sign: two roots if it has the other.
      const double xe = bracketed_root(D, x0, x1, d0, d1), pe = P(xe);
      if (pe != 0.0 && (pe > 0) != (p0 > 0)) {
        out.push_back(bracketed_root(P, x0, xe, p0, pe));
        out.push_back(bracketed_root(P, xe, x1, pe, p1));
      }
    }
    x0 = x1, p0 = p1, d0 = d1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::remove_if(out.begin(), out.end(), [&](double x) { return !(x > lo && x < hi); }), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ∫_{lo}^{hi} |P| over the pieces between the roots of P, from the antiderivative.
double abs_integral(const std::vector<double>& a, double lo, double hi) {
  const auto Q = antiderivative(a);
  std::vector<double> s = roots(a, lo, hi);
  s.insert(s.begin(), lo);
  s.push_back(hi);
  double sum = 0.0, q0 = value(Q, lo);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double q1 = value(Q, s[i + 1]);
    sum += std::abs(q1 - q0);
    q0 = q1;
  }
  return sum;
}

double sign_margin(const std::vector<double>& a) {
  double rest = 0.0;
  for (std::size_t i = 1; i < a.size(); ++i) rest += std::abs(a[i]);
  return std::abs(a[0]) - rest;
}

double monotone_margin_2d(const std::vector<double>& a, int m, int axis) {
  std::vector<double> d(m * m, 0.0), line(m);
  for (int o = 0; o < m; ++o) {
    for (int i = 0; i < m; ++i) line[i] = axis == 0 ? a[i * m + o] : a[o * m + i];
    const auto dl = derivative(line);
    for (std::size_t i = 0; i < dl.size(); ++i) (axis == 0 ? d[i * m + o] : d[o * m + i]) = dl[i];
  }
  return sign_margin(d);
}

std::pair<double, double> value_and_slope(const std::vector<double>& a, double x) {
  double b1 = 0.0, b2 = 0.0, d1 = 0.0, d2 = 0.0;
  for (std::size_t k = a.size(); k-- > 1;) {
    const double b0 = a[k] + 2.0 * x * b1 - b2, d0 = 2.0 * b1 + 2.0 * x * d1 - d2;
    b2 = b1, b1 = b0, d2 = d1, d1 = d0;
  }
  return {a[0] + x * b1 - b2, b1 + x * d1 - d2};
}

double monotone_root(const std::vector<double>& a, double lo, double hi, int* evaluations) {
  double l = -1.0, h = 1.0;  // P(l) has lo's sign, P(h) hi's
  double x = -1.0 + 2.0 * lo / (lo - hi);
  if (!(x > l && x < h)) x = 0.0;
  int count = 0;
  for (; count < 100;) {
    const auto [p, dp] = value_and_slope(a, x);
    ++count;
    if (p == 0.0) break;
    ((p > 0.0) == (lo > 0.0) ? l : h) = x;
    const double newton = x - p / dp;
    // Converged when Newton's own step is a few ulps (tested before the
    // bracket: at the root the step lands on x, which is now an end).
    if (std::abs(newton - x) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) break;
    const double next = newton > l && newton < h ? newton : 0.5 * (l + h);
    if (!(next > l && next < h)) break;  // the bracket is down to adjacent doubles
    x = next;
  }
  if (evaluations) *evaluations = count;
  return x;
}

std::pair<double, double> end_values(const std::vector<double>& a) {
  double lo = 0.0, hi = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    hi += a[k];
    lo += k % 2 ? -a[k] : a[k];
  }
  return {lo, hi};
}

double monotone_abs_integral(const std::vector<double>& a) {
  const auto [lo, hi] = end_values(a);
  if (lo == 0.0 || hi == 0.0 || (lo > 0) == (hi > 0)) return std::abs(integral(a));
  const double r = monotone_root(a, lo, hi);
  // ∫ over either side of r from the antiderivative Q.  (A buffer kept per
  // thread: this runs for about 750 lines of every monotone piece.)
  thread_local std::vector<double> Q;
  antiderivative(a, Q);
  const auto [q_lo, q_hi] = end_values(Q);
  const double q_r = value(Q, r);
  return std::abs(q_r - q_lo) + std::abs(q_hi - q_r);
}

namespace {

// The largest |coefficient| with an index ≥ n − 1 along some axis (tail),
// and with an index n − 3 or n − 2 (before).
struct LastBands {
  double tail = 0.0, before = 0.0;
};

LastBands last_bands(const std::vector<double>& a, int n, int dim) {
  LastBands b;
  const int m = n + 1;
  const int rows = dim == 3 ? m * m : dim == 2 ? m : 1;
  for (int r = 0; r < rows; ++r)
    for (int l = 0; l < m; ++l) {
      const int top = std::max({dim >= 2 ? r % m : 0, dim == 3 ? r / m : 0, l});
      const double v = std::abs(a[r * m + l]);
      if (top >= n - 1) b.tail = std::max(b.tail, v);
      else if (top >= n - 3) b.before = std::max(b.before, v);
    }
  return b;
}

// The test of converged on bands `tail` decaying by `ratio` every two degrees.
bool bands_converged(double tail, double ratio, double scale) {
  return tail <= 1e-10 * scale && tail * std::min(1.0, ratio) <= kChebyshevTail * scale;
}

}  // namespace

// Whether the interpolant converged: tail × tail/before estimates the first
// coefficient left out (geometric decay, as for a field analytic on the
// cell).  A kink the field did not list decays like k⁻², tail/before ≈ 1,
// and is refused.
bool converged(const std::vector<double>& a, int n, int dim, double scale) {
  const LastBands b = last_bands(a, n, dim);
  if (b.tail == 0.0) return true;
  // The decay over the last two bands is the factor to the first
  // coefficient left out: the interpolation error's estimate.
  return bands_converged(b.tail, b.tail / b.before, scale);
}

int predicted_degree(const std::vector<double>& a, int n, int dim, double scale, int below) {
  const LastBands b = last_bands(a, n, dim);
  const double ratio = b.tail / b.before;
  if (!(ratio < 0.5)) return 0;  // no clear geometric decay: the caller's next grid
  double tail = b.tail;
  for (int next = n + 2; next < below; next += 2) {
    tail *= ratio;
    if (bands_converged(tail, ratio, scale)) return next;
  }
  return 0;
}

}  // namespace chebyshev

namespace {

constexpr int kDegrees[] = {8, 16, 32};
// Quadrant levels for ∫|P| where P is neither of one sign nor monotone
// along an axis (the level curve turns inside the cell, near an extremum).
constexpr int kQuadrantDepth = 3;
// The same for octants in 3D (chebyshev_series_3d.hpp).
constexpr int kOctantDepth = 3;

template <int dim>
double half_width(const Box<dim>& b, int i) {
  return 0.5 * (b.hi[i] - b.lo[i]);
}

}  // namespace

template <int dim>
ChebyshevCell<dim>::ChebyshevCell(const Field<dim>& u, const Box<dim>& cell, double t, Measure measure)
    : cell_(cell), measure_(measure) {
  if (measure == Measure::radial) {
    if (dim != 2 || !(cell.lo[0] >= 0.0)) return;
    rm_ = 0.5 * (cell.lo[0] + cell.hi[0]);
    hr_ = half_width(cell, 0);
  }
  for (int i = 0; i < dim; ++i)
    if (!(cell.hi[i] > cell.lo[i])) return;
  bool listed = false;
  if constexpr (dim == 1) {
    listed = !u.breaks(cell.lo, 0, cell.lo[0], cell.hi[0], t).empty();
  } else if constexpr (dim == 3) {
    // The questions of the adaptive path at the cell's corners; the grid's
    // own lines are asked in sample().
    listed = !u.section_breaks(cell.lo, 0, cell, t).empty();
    for (double x : {cell.lo[0], cell.hi[0]}) {
      listed = listed || !u.section_breaks(Point<3>{x, cell.lo[1], cell.lo[2]}, 1, cell, t).empty();
      for (double y : {cell.lo[1], cell.hi[1]})
        listed = listed || !u.breaks(Point<3>{x, y, cell.lo[2]}, 2, cell.lo[2], cell.hi[2], t).empty();
    }
  } else {
    listed = !u.section_breaks(cell.lo, 0, cell, t).empty();
    for (double x : {cell.lo[0], cell.hi[0]})
      listed = listed || !u.breaks(Point<2>{x, cell.lo[1]}, 1, cell.lo[1], cell.hi[1], t).empty();
  }
  // Not tried where a break is listed: a grid that misses a small feature
  // (a disc between the points) would see no jump at all.
  if (listed) return;
  for (int n : kDegrees) {
    if (dim >= 2 && n > 16) break;
    if (!sample(u, t, n)) return;
    if (chebyshev::converged(a_, n, dim, scale_)) {
      ok_ = true;
      return;
    }
    // Between this grid and the next (twice as fine), the degree its
    // coefficients' decay predicts: in 3D a cell of degree 12 costs 13³
    // samples and ~13⁴ operations against 17³ and 17⁴ at 16.  Tried on a
    // grid of its own; if it fails, the next grid reuses this one's points.
    const int next = n == kDegrees[std::size(kDegrees) - 1] || (dim >= 2 && n >= 16) ? 0 : 2 * n;
    if (const int guess = next ? chebyshev::predicted_degree(a_, n, dim, scale_, next) : 0) {
      std::vector<double> f = f_, a = a_;
      const double scale = scale_;
      if (!sample(u, t, guess)) return;
      if (chebyshev::converged(a_, guess, dim, scale_)) {
        ok_ = true;
        return;
      }
      f_ = std::move(f), a_ = std::move(a), n_ = n, scale_ = scale;
    }
  }
}

template <int dim>
bool ChebyshevCell<dim>::sample(const Field<dim>& u, double t, int n) {
  const int m = n + 1, half = n_ && n % n_ == 0 ? n / n_ : 0;  // the previous grid (if nested) is every half-th point
  const int mo = n_ + 1;
  std::vector<double> x(m);
  std::vector<double> f(dim == 3 ? m * m * m : dim == 2 ? m * m : m);
  const std::vector<double>& cs = chebyshev::cos_table(n);
  auto node = [&](int axis, int i) { return 0.5 * (cell_.lo[axis] + cell_.hi[axis]) + half_width(cell_, axis) * cs[i]; };
  // A product form gives the whole grid at once (tensor_values.hpp); the
  // loops below then only ask for breaks.
  std::vector<double> tensor;
  if (const auto* tv = dynamic_cast<const TensorValues<dim>*>(&u); tv && dim >= 2) {
    std::array<std::vector<double>, dim> nodes;
    for (int a = 0; a < dim; ++a)
      for (int i = 0; i < m; ++i) nodes[a].push_back(node(a, i));
    tv->tensor_values(nodes, t, tensor);
  }
  const bool product = !tensor.empty();
  if constexpr (dim == 1) {
    for (int i = 0; i < m; ++i)
      f[i] = half && i % half == 0 ? f_[i / half] : u(Point<1>{node(0, i)}, t);
    a_ = chebyshev::coefficients(f);
  } else if constexpr (dim == 2) {
    for (int i = 0; i < m; ++i) {
      const double x0 = node(0, i);
      const bool old_row = half && i % half == 0;
      // The inner lines of the grid: a break on one (a discontinuity that
      // enters and leaves through the same side) sends the cell to the
      // adaptive path.
      if (!old_row && !u.breaks(Point<2>{x0, cell_.lo[1]}, 1, cell_.lo[1], cell_.hi[1], t).empty()) return false;
      for (int j = 0; j < m; ++j)
        f[i * m + j] = product                       ? tensor[i * m + j]
                       : old_row && j % half == 0 ? f_[(i / half) * mo + j / half]
                                                  : u(Point<2>{x0, node(1, j)}, t);
    }
    // Transform along axis 1 for each row, then along axis 0 for each column.
    std::vector<double> row(m), b(m * m);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) row[j] = f[i * m + j];
      const auto c = chebyshev::coefficients(row);
      for (int l = 0; l < m; ++l) b[i * m + l] = c[l];
    }
    a_.assign(m * m, 0.0);
    for (int l = 0; l < m; ++l) {
      for (int i = 0; i < m; ++i) row[i] = b[i * m + l];
      const auto c = chebyshev::coefficients(row);
      for (int k = 0; k < m; ++k) a_[k * m + l] = c[k];
    }
  } else {
    for (int i = 0; i < m; ++i) {
      const double x0 = node(0, i);
      const bool old_plane = half && i % half == 0;
      if (!old_plane && !u.section_breaks(Point<3>{x0, cell_.lo[1], cell_.lo[2]}, 1, cell_, t).empty()) return false;
      for (int j = 0; j < m; ++j) {
        const double x1 = node(1, j);
        const bool old_line = old_plane && j % half == 0;
        // A break on a grid line (a front that enters and leaves through
        // one face between the corner lines) sends the cell to the adaptive path.
        if (!old_line && !u.breaks(Point<3>{x0, x1, cell_.lo[2]}, 2, cell_.lo[2], cell_.hi[2], t).empty()) return false;
        for (int k = 0; k < m; ++k)
          f[(i * m + j) * m + k] = product                        ? tensor[(i * m + j) * m + k]
                                   : old_line && k % half == 0 ? f_[((i / half) * mo + j / half) * mo + k / half]
                                                               : u(Point<3>{x0, x1, node(2, k)}, t);
      }
    }
    a_ = chebyshev::coefficients_3d(f, m);
  }
  // A constant cell (u ≡ c on a plateau: the normal case of an error norm)
  // keeps its exact coefficients: ∫|c − u|^p is then exactly 0, not the
  // round-off of the transform.
  if (std::all_of(f.begin(), f.end(), [&](double v) { return v == f[0]; })) {
    std::fill(a_.begin(), a_.end(), 0.0);
    a_[0] = f[0];
  }
  f_ = std::move(f);
  n_ = n;
  scale_ = 0.0;
  for (double v : f_) scale_ = std::max(scale_, std::abs(v));
  return true;
}

template <int dim>
double ChebyshevCell<dim>::axis0_integral(int k) const {
  // s T_k = (T_{k+1} + T_{|k−1|})/2.
  const double plain = chebyshev::t_integral(k);
  if (measure_ == Measure::plain) return plain;
  return rm_ * plain + hr_ * chebyshev::t_product(1, k);
}

template <int dim>
double ChebyshevCell<dim>::axis0_product(int k, int l) const {
  const double plain = chebyshev::t_product(k, l);
  if (measure_ == Measure::plain) return plain;
  // T_k T_l = (T_{k+l} + T_{|k−l|})/2, each times s as above.
  return rm_ * plain + 0.5 * hr_ * (chebyshev::t_product(1, k + l) + chebyshev::t_product(1, k > l ? k - l : l - k));
}

template <int dim>
double ChebyshevCell<dim>::integral() const {
  double jac = 1.0;
  for (int i = 0; i < dim; ++i) jac *= half_width(cell_, i);
  if constexpr (dim == 1) {
    return jac * chebyshev::integral(a_);
  } else if constexpr (dim == 3) {
    return jac * chebyshev::integral_3d(a_, n_ + 1);
  } else {
    const int m = n_ + 1;
    double s = 0.0;
    for (int k = 0; k < m; ++k) {
      const double w = axis0_integral(k);
      if (w == 0.0) continue;
      for (int l = 0; l < m; l += 2) s += a_[k * m + l] * w * chebyshev::t_integral(l);
    }
    return jac * s;
  }
}

template <int dim>
std::optional<double> ChebyshevCell<dim>::deviation(double c, double p) const {
  if (!ok_) return std::nullopt;
  double jac = 1.0;
  for (int i = 0; i < dim; ++i) jac *= half_width(cell_, i);
  std::vector<double> a = a_;
  a[0] -= c;  // P − c
  if (p == 2.0) {
    if constexpr (dim == 1) {
      return jac * chebyshev::square_integral(a);
    } else if constexpr (dim == 3) {
      return jac * chebyshev::square_integral_3d(a, n_ + 1);
    } else {
      // Σ a_kl a_k'l' M0_kk' M1_ll', M_kl = ∫ T_k T_l (times the weight along
      // axis 0), in two contractions.
      const int m = n_ + 1;
      std::vector<double> M0(m * m), M1(m * m), T(m * m, 0.0);
      for (int k = 0; k < m; ++k)
        for (int l = 0; l < m; ++l) {
          M1[k * m + l] = chebyshev::t_product(k, l);
          M0[k * m + l] = axis0_product(k, l);
        }
      for (int k = 0; k < m; ++k)
        for (int kk = 0; kk < m; ++kk)
          for (int l = 0; l < m; ++l) T[k * m + l] += M0[k * m + kk] * a[kk * m + l];  // (M0 a)_kl
      double s = 0.0;
      for (int l = 0; l < m; ++l)
        for (int ll = 0; ll < m; ++ll) {
          double g = 0.0;  // Σ_k a_kl (M0 a)_kl'
          for (int k = 0; k < m; ++k) g += a[k * m + l] * T[k * m + ll];
          s += g * M1[l * m + ll];
        }
      return jac * s;
    }
  }
  if (p != 1.0) return std::nullopt;
  if constexpr (dim == 1) {
    return jac * chebyshev::abs_integral(a, -1.0, 1.0);
  } else {
    return abs_deviation(c);
  }
}

namespace {

std::optional<double> abs_integral_2d(const std::vector<double>& a, int m, double scale, int depth);

// P on [−1, 1]² re-expanded on each quadrant (the same degree: exact up to
// round-off), each quadrant taken by abs_integral_2d one level deeper.
std::optional<double> quadrants(const std::vector<double>& a, int m, double scale, int depth) {
  const int n = m - 1;
  const std::vector<double>& cs = chebyshev::cos_table(n);
  double sum = 0.0;
  std::vector<double> col(m), line(m), b(m * m), f(m), q(m * m);
  for (double c0 : {-0.5, 0.5})
    for (double c1 : {-0.5, 0.5}) {
      // Coefficients along axis 1 at each grid x of the quadrant, then transform.
      for (int i = 0; i < m; ++i) {
        const double x = c0 + 0.5 * cs[i];
        for (int l = 0; l < m; ++l) {
          for (int k = 0; k < m; ++k) col[k] = a[k * m + l];
          line[l] = chebyshev::value(col, x);  // P(x, ·) as a series in y
        }
        for (int j = 0; j < m; ++j) f[j] = chebyshev::value(line, c1 + 0.5 * cs[j]);
        const auto c = chebyshev::coefficients(f);
        for (int l = 0; l < m; ++l) b[i * m + l] = c[l];
      }
      for (int l = 0; l < m; ++l) {
        for (int i = 0; i < m; ++i) f[i] = b[i * m + l];
        const auto c = chebyshev::coefficients(f);
        for (int k = 0; k < m; ++k) q[k * m + l] = c[k];
      }
      const auto v = abs_integral_2d(q, m, scale, depth - 1);
      if (!v) return std::nullopt;
      sum += 0.25 * *v;
    }
  return sum;
}

// ∫_{[−1,1]²} |P| for P = Σ a_kl T_k T_l: P of one sign (bounded by its
// coefficients), or strictly monotone along one axis (one root per line of
// that axis, and the outer integrand smooth between the sides' roots);
// else, up to `depth` times, the four quadrants; else nullopt.
std::optional<double> abs_integral_2d(const std::vector<double>& a, int m, double scale, int depth) {
    // One sign on the whole cell: |T_k| ≤ 1 bounds the rest by its coefficients.
    if (chebyshev::sign_margin(a) > 0.0) {
      double s = 0.0;
      for (int k = 0; k < m; k += 2)
        for (int l = 0; l < m; l += 2)
          s += a[k * m + l] * (2.0 / (1.0 - double(k * k))) * (2.0 / (1.0 - double(l * l)));
      return std::abs(s);
    }
    // An axis along which P is strictly monotone (the same bound on ∂P).
    const double m0 = chebyshev::monotone_margin_2d(a, m, 0), m1 = chebyshev::monotone_margin_2d(a, m, 1);
    if (!(std::max(m0, m1) > 0.0)) return depth > 0 ? quadrants(a, m, scale, depth) : std::nullopt;
    const int in = m1 >= m0 ? 1 : 0;
    // The inner line at outer coordinate s, and its ends.
    auto inner = [&](double s) {
      std::vector<double> line(m), col(m);
      for (int i = 0; i < m; ++i) {
        for (int o = 0; o < m; ++o) col[o] = in == 1 ? a[o * m + i] : a[i * m + o];
        line[i] = chebyshev::value(col, s);
      }
      return line;
    };
    auto F = [&](double s) { return chebyshev::monotone_abs_integral(inner(s)); };
    // The outer integrand has kinks where the root leaves through a side
    // (the roots of P = c on the two sides along the outer axis).
    std::vector<double> s{-1.0, 1.0};
    for (double side : {-1.0, 1.0}) {
      std::vector<double> edge(m), line(m);
      for (int o = 0; o < m; ++o) {
        for (int i = 0; i < m; ++i) line[i] = in == 1 ? a[o * m + i] : a[i * m + o];
        edge[o] = chebyshev::value(line, side);
      }
      const auto r = chebyshev::roots(edge, -1.0, 1.0);
      s.insert(s.end(), r.begin(), r.end());
    }
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      double err = 0.0, L1 = 0.0;
      const double tol = 1e-14;
      sum += gauss_kronrod_unit(F, s[i], s[i + 1], 6, tol, &err, &L1, tol * (s[i + 1] - s[i]) * scale);
      if (!(err <= 1e2 * tol * std::max(L1, (s[i + 1] - s[i]) * scale))) return std::nullopt;
    }
    return sum;
}

}  // namespace

template <int dim>
std::optional<double> ChebyshevCell<dim>::abs_deviation(double c) const {
  if constexpr (dim == 1) {
    (void)c;
    return std::nullopt;
  } else if constexpr (dim == 3) {
    std::vector<double> a = a_;
    a[0] -= c;
    const auto v = chebyshev::abs_integral_3d(a, n_ + 1, scale_ + std::abs(c), kOctantDepth);
    if (!v) return std::nullopt;
    return half_width(cell_, 0) * half_width(cell_, 1) * half_width(cell_, 2) * *v;
  } else {
    std::vector<double> a = a_;
    a[0] -= c;
    int m = n_ + 1;
    double scale = scale_ + std::abs(c);
    if (measure_ == Measure::radial) {
      // (P − c) r(s), r = rm + hr s ≥ 0: one degree more along axis 0 (and,
      // to keep the array square, along axis 1), s T_0 = T_1,
      // s T_k = (T_{k+1} + T_{k−1})/2.
      const int w = m + 1;
      std::vector<double> b(w * w, 0.0);
      for (int k = 0; k < m; ++k)
        for (int l = 0; l < m; ++l) {
          const double v = a[k * m + l];
          b[k * w + l] += rm_ * v;
          if (k == 0) {
            b[1 * w + l] += hr_ * v;
          } else {
            b[(k + 1) * w + l] += 0.5 * hr_ * v;
            b[(k - 1) * w + l] += 0.5 * hr_ * v;
          }
        }
      a = std::move(b);
      m = w;
      scale *= rm_ + hr_;
    }
    const auto v = abs_integral_2d(a, m, scale, kQuadrantDepth);
    if (!v) return std::nullopt;
    return half_width(cell_, 0) * half_width(cell_, 1) * *v;
  }
}

template class ChebyshevCell<1>;
template class ChebyshevCell<2>;
template class ChebyshevCell<3>;

}  // namespace sphconv::reference
