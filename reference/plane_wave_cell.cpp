// Box-cell integrals of plane waves as 1D integrals (plane_wave_cell.hpp).
#include "reference/plane_wave_cell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/special_functions/legendre.hpp>

#include "reference/chebyshev_cell.hpp"

namespace sphconv::reference {

namespace {

// Degrees of the interpolant tried on a piece, and bisections of a piece
// none of them converges on.
constexpr int kDegrees[] = {8, 16, 32, 64};
constexpr int kMaxBisections = 6;
// Pieces kept before the cache is emptied (a bound on memory, not a tuning).
constexpr std::size_t kMaxCached = 1 << 18;

// The n-point Gauss–Legendre rule on [−1, 1]: exact for degree 2n − 1.
struct GaussRule {
  std::vector<double> x, w;
};
const GaussRule& gauss(int n) {
  thread_local std::map<int, GaussRule> rules;
  auto it = rules.find(n);
  if (it != rules.end()) return it->second;
  GaussRule r;
  for (double z : boost::math::legendre_p_zeros<double>(n)) {
    const double d = boost::math::legendre_p_prime<double>(n, z);
    const double wz = 2.0 / ((1.0 - z * z) * d * d);
    r.x.push_back(z), r.w.push_back(wz);
    if (z != 0.0) r.x.push_back(-z), r.w.push_back(wz);
  }
  return rules.emplace(n, std::move(r)).first->second;
}

}  // namespace

template <int dim>
PlaneWaveCells<dim>::PlaneWaveCells(const PlaneWave<dim>& u, double t)
    : profile_(u.profile_ptr()), w_(u.w()), shift_(u.shift()), t_(t) {}

template <int dim>
bool PlaneWaveCells<dim>::serves(const PlaneWave<dim>& u, double t) const {
  return u.profile_ptr() == profile_ && u.w() == w_ && u.shift() == shift_ && t == t_;
}

template <int dim>
double PlaneWaveCells<dim>::Weight::operator()(double xi) const {
  const int m = static_cast<int>(widths.size());
  double total = 0.0;
  for (double a : widths) total += a;
  // L is symmetric about the middle of the range: evaluated from the nearer
  // end, where fewer terms of the alternating sum are active.
  double x = xi - lo;
  x = std::min(x, total - x);
  if (!(x > 0.0)) return 0.0;
  double s = 0.0;
  for (int S = 0; S < (1 << m); ++S) {
    double aS = 0.0;
    int bits = 0;
    for (int i = 0; i < m; ++i)
      if (S >> i & 1) aS += widths[i], ++bits;
    const double y = x - aS;
    if (!(y > 0.0)) continue;
    const double term = m == 1 ? 1.0 : m == 2 ? y : 0.5 * y * y;  // y₊^{m−1} / (m − 1)!
    s += bits % 2 ? -term : term;
  }
  return factor * s;
}

template <int dim>
std::vector<double> PlaneWaveCells<dim>::Weight::kinks() const {
  const int m = static_cast<int>(widths.size());
  std::vector<double> out;
  for (int S = 0; S < (1 << m); ++S) {
    double aS = 0.0;
    for (int i = 0; i < m; ++i)
      if (S >> i & 1) aS += widths[i];
    out.push_back(lo + aS);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

template <int dim>
auto PlaneWaveCells<dim>::weight(const Box<dim>& cell) const -> std::optional<Weight> {
  Weight L;
  L.lo = -shift_;
  for (int i = 0; i < dim; ++i) {
    const double h = cell.hi[i] - cell.lo[i];
    if (!(h > 0.0)) return std::nullopt;
    if (w_[i] == 0.0) {
      L.factor *= h;
      continue;
    }
    L.lo += w_[i] * (w_[i] > 0 ? cell.lo[i] : cell.hi[i]);
    L.widths.push_back(std::abs(w_[i]) * h);
    L.factor /= std::abs(w_[i]);
  }
  if (L.widths.empty()) return std::nullopt;  // u constant on the cell: the general path
  return L;
}

template <int dim>
double PlaneWaveCells<dim>::Piece::value(double xi) const {
  return chebyshev::value(coef, to_unit(xi));
}

template <int dim>
auto PlaneWaveCells<dim>::piece(double a, double b) -> const Piece* {
  const auto key = std::make_pair(a, b);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second ? &*it->second : nullptr;
  std::optional<Piece> found;
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const double ulps = 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
  // A sliver (a profile break and a kink of L that agree to a few ulps, the
  // jump at one of its ends) is taken as constant at its midpoint, as
  // piece_integral does: its integral is far below the tolerance.
  if (b - a < 4 * ulps) {
    Piece p;
    p.a = p.ia = a, p.b = p.ib = b;
    p.coef = {profile_->value(mid, t_)};
    p.lo = p.hi = p.coef[0];
    p.at_gauss.assign(gauss(2).x.size(), p.coef[0]);
    found = std::move(p);
  }
  // The interpolant is first tried through P at the piece's ends, then (if
  // that fails) through P on the piece less 16 ulps at each end: where the
  // listed break and the jump of value() differ by an ulp or two (the
  // periodic wrap rounds), an end sample is the other side's state.  The
  // series, analytic across the piece, then stands for P on all of it.
  for (int shrink = 0; shrink < 2 && !found; ++shrink) {
    const double ia = shrink ? a + ulps : a, ib = shrink ? b - ulps : b;
    const double imid = 0.5 * (ia + ib), ihalf = 0.5 * (ib - ia);
    for (int n : kDegrees) {
      const std::vector<double>& cs = chebyshev::cos_table(n);
      std::vector<double> f(n + 1);
      double scale = 0.0;
      for (int j = 0; j <= n; ++j) {
        f[j] = profile_->value(imid + ihalf * cs[j], t_);
        scale = std::max(scale, std::abs(f[j]));
      }
      std::vector<double> coef = chebyshev::coefficients(f);
      // A constant piece keeps its exact coefficients (∫|c − P|^p = 0
      // exactly at c = P, as in the fixed cell rule).
      if (std::all_of(f.begin(), f.end(), [&](double v) { return v == f[0]; })) {
        std::fill(coef.begin(), coef.end(), 0.0);
        coef[0] = f[0];
      }
      // The scale is at least 1 (u-units): where P passes through 0 its own
      // maximum on a short piece is far below the round-off of its
      // evaluation (absolute, ~1e-17), which the tail would never get
      // under; an absolute interpolation error of kChebyshevTail is 100
      // times below the absolute floor the adaptive path accepts
      // (quadrature.cpp: kRelTol per unit measure).
      if (!chebyshev::converged(coef, n, 1, std::max(scale, 1.0))) continue;
      Piece p;
      p.a = a, p.b = b, p.ia = ia, p.ib = ib;
      double spread = 0.0;
      for (std::size_t k = 1; k < coef.size(); ++k) spread += std::abs(coef[k]);
      // Bounds on [−1, 1]; beyond it by ~1e-14 (shrunk), |T_k| ≤ 1 + 2k²·1e-14.
      spread *= 1.0 + 1e-9;
      p.lo = coef[0] - spread, p.hi = coef[0] + spread;
      p.coef = std::move(coef);
      for (double x : gauss(n + 2).x) p.at_gauss.push_back(p.value(mid + half * x));
      found = std::move(p);
      break;
    }
  }
  auto& slot = cache_.emplace(key, std::move(found)).first->second;
  return slot ? &*slot : nullptr;
}

template <int dim>
bool PlaneWaveCells<dim>::pieces(double a, double b, int depth, std::vector<const Piece*>& out) {
  if (const Piece* p = piece(a, b)) {
    out.push_back(p);
    return true;
  }
  if (depth >= kMaxBisections) return false;
  const double m = 0.5 * (a + b);
  return pieces(a, m, depth + 1, out) && pieces(m, b, depth + 1, out);
}

template <int dim>
bool PlaneWaveCells<dim>::cell_pieces(const Weight& L, std::vector<const Piece*>& out) {
  if (cache_.size() > kMaxCached) cache_.clear();  // before any pointer into it is taken
  std::vector<double> s = L.kinks();
  const double a = s.front(), b = s.back();
  for (double r : profile_->breaks(a, b, t_)) s.push_back(r);
  s = clip_sorted(std::move(s), a, b);
  s.insert(s.begin(), a);
  s.push_back(b);
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i + 1] > s[i] && !pieces(s[i], s[i + 1], 0, out)) return false;
  return true;
}

template <int dim>
std::optional<double> PlaneWaveCells<dim>::integral(const Box<dim>& cell) {
  const auto L = weight(cell);
  std::vector<const Piece*> ps;
  if (!L || !cell_pieces(*L, ps)) return std::nullopt;
  double sum = 0.0;
  for (const Piece* p : ps) {
    const double mid = 0.5 * (p->a + p->b), half = 0.5 * (p->b - p->a);
    const GaussRule& g = gauss(static_cast<int>(p->coef.size()) + 1);
    double s = 0.0;
    for (std::size_t j = 0; j < g.x.size(); ++j) s += g.w[j] * p->at_gauss[j] * (*L)(mid + half * g.x[j]);
    sum += half * s;
  }
  return sum;
}

template <int dim>
std::optional<std::vector<double>> PlaneWaveCells<dim>::deviations(const Box<dim>& cell, double c,
                                                                  const std::vector<double>& qs) {
  for (double q : qs)
    if (q != 1.0 && q != 2.0) return std::nullopt;
  const auto L = weight(cell);
  std::vector<const Piece*> ps;
  if (!L || !cell_pieces(*L, ps)) return std::nullopt;
  double l1 = 0.0, l2 = 0.0;
  const bool want1 = std::find(qs.begin(), qs.end(), 1.0) != qs.end();
  for (const Piece* p : ps) {
    const double mid = 0.5 * (p->a + p->b), half = 0.5 * (p->b - p->a);
    const int n = static_cast<int>(p->coef.size()) - 1;
    const GaussRule& g = gauss(n + 2);
    // (c − P)² L has degree ≤ 2n + 2: exact with n + 2 nodes; so has
    // (c − P) L where c − P has one sign on the piece.
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t j = 0; j < g.x.size(); ++j) {
      const double d = c - p->at_gauss[j], wl = g.w[j] * (*L)(mid + half * g.x[j]);
      s1 += wl * d;
      s2 += wl * d * d;
    }
    l2 += half * s2;
    if (!want1) continue;
    if (c <= p->lo || c >= p->hi) {
      l1 += half * std::abs(s1);
      continue;
    }
    // c inside P's range: split at the roots of the interpolant = c, where
    // (c − P) L (degree ≤ n + 2) changes sign.
    std::vector<double> shifted = p->coef;
    shifted[0] -= c;
    std::vector<double> r;
    for (double x : chebyshev::roots(shifted, p->to_unit(p->a), p->to_unit(p->b)))
      r.push_back(0.5 * (p->ia + p->ib) + 0.5 * (p->ib - p->ia) * x);
    r.insert(r.begin(), p->a);
    r.push_back(p->b);
    const GaussRule& h = gauss(n / 2 + 2);
    for (std::size_t i = 0; i + 1 < r.size(); ++i) {
      const double sm = 0.5 * (r[i] + r[i + 1]), sh = 0.5 * (r[i + 1] - r[i]);
      double v = 0.0;
      for (std::size_t j = 0; j < h.x.size(); ++j) {
        const double xj = sm + sh * h.x[j];
        v += h.w[j] * (c - p->value(xj)) * (*L)(xj);
      }
      l1 += sh * std::abs(v);
    }
  }
  std::vector<double> out;
  for (double q : qs) out.push_back(q == 1.0 ? l1 : l2);
  return out;
}

template class PlaneWaveCells<2>;
template class PlaneWaveCells<3>;

}  // namespace sphconv::reference
