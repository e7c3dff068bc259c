#include "reference/ball_cell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/level_tangency.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

thread_local long evaluations = 0, interior_searches = 0;

// Gauss–Legendre on (0, 1): nodes and weights of order n, by Newton's method
// on P_n from the Chebyshev guess (the textbook recurrence; converged to
// round-off, which the tests' polynomial integrals check).
struct Rule01 {
  std::vector<double> x, w;
};

Rule01 gauss_legendre01(int n) {
  Rule01 r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - z * z) * dp * dp);
    r.x[i] = 0.5 * (1.0 - z), r.x[n - 1 - i] = 0.5 * (1.0 + z);
    r.w[i] = r.w[n - 1 - i] = 0.5 * w;
  }
  return r;
}

const Rule01& rule(int n) {
  constexpr int kMax = 64;
  static const std::vector<Rule01> table = [] {
    std::vector<Rule01> t(kMax + 1);
    for (int k = 1; k <= kMax; ++k) t[k] = gauss_legendre01(k);
    return t;
  }();
  if (n < 1 || n > kMax) throw std::invalid_argument("ball cell: Gauss–Legendre order 1..64");
  return table[n];
}

// The cell about the ball's centre.
struct Geometry {
  double x0, x1, y0, y1, z0, z1, R;
  Point<3> c;
  double lo(int a) const { return a == 0 ? x0 : a == 1 ? y0 : z0; }
  double hi(int a) const { return a == 0 ? x1 : a == 1 ? y1 : z1; }
};

Geometry geometry(const Box<3>& cell, const BallShape& b) {
  const auto& c = b.center;
  return {cell.lo[0] - c[0], cell.hi[0] - c[0], cell.lo[1] - c[1], cell.hi[1] - c[1],
          cell.lo[2] - c[2], cell.hi[2] - c[2], b.radius, c};
}

// The splits [a, extra..., b], sorted, without points within a sliver of
// another (splitting points that agree to round-off).
std::vector<double> pieces(double a, double b, std::vector<double> extra) {
  const double sliver = 1e-13 * (b - a);
  std::vector<double> s{a};
  std::sort(extra.begin(), extra.end());
  for (double v : extra)
    if (v > s.back() + sliver && v < b - sliver) s.push_back(v);
  s.push_back(b);
  return s;
}

// The critical heights: where s(z) = √(R² − z²) equals the distance from the
// axis to a side line or a vertical edge (as lib's box ∩ ball volume).
std::vector<double> z_pieces(const Geometry& g) {
  const double za = std::max(g.z0, -g.R), zb = std::min(g.z1, g.R);
  if (!(zb > za)) return {};
  std::vector<double> d{std::abs(g.x0), std::abs(g.x1), std::abs(g.y0), std::abs(g.y1)};
  for (double x : {g.x0, g.x1})
    for (double y : {g.y0, g.y1}) d.push_back(std::hypot(x, y));
  std::vector<double> extra;
  for (double v : d)
    if (v < g.R)
      for (double z : {-std::sqrt(g.R * g.R - v * v), std::sqrt(g.R * g.R - v * v)}) extra.push_back(z);
  return pieces(za, zb, extra);
}

double section_radius(const Geometry& g, double z) { return std::sqrt(std::max(0.0, g.R * g.R - z * z)); }

// On a face at distance d from the axis, the chord of the section circle of
// radius s clipped to [lo, hi]: its ends, or {lo} if the chord misses the face.
std::vector<double> face_chord(double s, double d, double lo, double hi) {
  if (!(std::abs(d) < s)) return {lo};
  const double w = std::sqrt(s * s - d * d), a = std::max(lo, -w), b = std::min(hi, w);
  return b > a ? std::vector<double>{a, b} : std::vector<double>{a};
}

// The y limits of the section rectangle ∩ disc at an x where the circle is
// at ±q (q = √(s² − x²)).
std::pair<double, double> y_limits(const Geometry& g, double q) { return {std::max(g.y0, -q), std::min(g.y1, q)}; }
std::pair<double, double> y_limits(const Geometry& g, double s, double x) {
  return y_limits(g, std::sqrt(std::max(0.0, s * s - x * x)));
}

// An x piece of the section: whether a y limit on it is the circle.
struct XPiece {
  double a, b;
  bool arc;
};

// The x pieces of the section of radius s: the circle's crossings of
// y = y0, y1 and x = ±s split it; pieces with an empty section dropped.
std::vector<XPiece> x_pieces(const Geometry& g, double s) {
  const double xa = std::max(g.x0, -s), xb = std::min(g.x1, s);
  std::vector<XPiece> out;
  if (!(xb > xa)) return out;
  std::vector<double> extra;
  for (double y : {g.y0, g.y1})
    if (std::abs(y) < s) {
      const double w = std::sqrt(s * s - y * y);
      extra.push_back(-w), extra.push_back(w);
    }
  const auto p = pieces(xa, xb, extra);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double m = 0.5 * (p[i] + p[i + 1]), q = std::sqrt(std::max(0.0, s * s - m * m));
    const auto [lo, hi] = y_limits(g, q);
    if (hi > lo) out.push_back({p[i], p[i + 1], -q > g.y0 || q < g.y1});
  }
  return out;
}

// The corners of the section as functions of z: the x of a corner type at
// section radius s (side planes x = x0, x1, the tangencies x = ∓s, the
// circle's crossings of y = y0, y1), or NaN where undefined.
double corner_x(const Geometry& g, int type, double s) {
  switch (type) {
    case 0: return g.x0;
    case 1: return g.x1;
    case 2: return -s;
    case 3: return s;
    default: {
      const double y = type < 6 ? g.y0 : g.y1;
      if (!(std::abs(y) < s)) return std::nan("");
      const double w = std::sqrt(s * s - y * y);
      return type % 2 == 0 ? -w : w;
    }
  }
}

double acos_clamped(double v) { return std::acos(std::clamp(v, -1.0, 1.0)); }

// The nodes of one piece [a, b] of order n: plain Gauss–Legendre, or
// (ends) after v = a + (b − a)(3τ² − 2τ³), which smooths a power
// singularity (v − a)^(k/2) at either end.
template <class Node>
void piece_nodes(const Rule01& r, double a, double b, bool ends, const Node& node) {
  const double l = b - a;
  for (std::size_t k = 0; k < r.x.size(); ++k) {
    const double t = r.x[k];
    if (ends)
      node(a + l * t * t * (3.0 - 2.0 * t), l * 6.0 * t * (1.0 - t) * r.w[k]);
    else
      node(a + l * t, l * r.w[k]);
  }
}

// The y lines of the section at height z (radius s): line(x, ylo, yhi,
// weight) for every x node, weight the x node's; xsplit(z, s, a, b) adds
// splitting points inside an x piece (the level path), none for smooth
// integrands.  On an x piece where a y limit is the circle, x = s cos θ
// (so that √(s² − x²) = s sin θ: in x its branch point at ±s lies just
// beyond the piece for the heights near a critical one, and Gauss–Legendre
// would converge slowly there).  The x or θ pieces take the end
// substitution on the level path only (its splits end at tangencies of the
// level curve, where the line integral behaves like |x − x*|^(p + 1/2)).
template <class XSplit, class Line>
void section_lines(const Geometry& g, const Rule01& r, bool level, double z, double s, const XSplit& xsplit,
                   const Line& line) {
  for (const auto& xp : x_pieces(g, s)) {
    const auto xs = pieces(xp.a, xp.b, xsplit(z, s, xp.a, xp.b));
    for (std::size_t jx = 0; jx + 1 < xs.size(); ++jx) {
      if (xp.arc) {
        const double ta = acos_clamped(xs[jx + 1] / s), tb = acos_clamped(xs[jx] / s);
        piece_nodes(r, ta, tb, level, [&](double th, double wth) {
          const auto [ylo, yhi] = y_limits(g, s * std::sin(th));
          if (yhi > ylo) line(s * std::cos(th), ylo, yhi, s * std::sin(th) * wth);
        });
      } else {
        piece_nodes(r, xs[jx], xs[jx + 1], level, [&](double x, double wx) {
          const auto [ylo, yhi] = y_limits(g, s, x);
          if (yhi > ylo) line(x, ylo, yhi, wx);
        });
      }
    }
  }
}

// The φ pieces of the cell, z = R cos φ (so that s = R sin φ is analytic:
// near a pole outside the cell √(R² − z²) would have a branch point just
// beyond the piece): piece(φa, φb) for each piece between critical heights
// and the points zsplit(za, zb) adds inside one (the level path).
template <class ZSplit, class Piece>
void phi_pieces(const Geometry& g, const ZSplit& zsplit, const Piece& piece) {
  const auto zp = z_pieces(g);
  for (std::size_t iz = 0; iz + 1 < zp.size(); ++iz) {
    const auto zs = pieces(zp[iz], zp[iz + 1], zsplit(zp[iz], zp[iz + 1]));
    for (std::size_t jz = 0; jz + 1 < zs.size(); ++jz)
      piece(acos_clamped(zs[jz + 1] / g.R), acos_clamped(zs[jz] / g.R));
  }
}

// Walks the rule's y lines: line(z, x, ylo, yhi, weight) for every (z, x)
// node.  The φ pieces take the end substitution (the section's area
// behaves like a power (s − d)^(3/2) at a critical height).
template <class ZSplit, class XSplit, class Line>
void for_each_line(const Geometry& g, int n, bool level, const ZSplit& zsplit, const XSplit& xsplit,
                   const Line& line) {
  const Rule01& r = rule(n);
  phi_pieces(g, zsplit, [&](double pa, double pb) {
    piece_nodes(r, pa, pb, true, [&](double phi, double wphi) {
      const double z = g.R * std::cos(phi), s = g.R * std::sin(phi), wz = g.R * std::sin(phi) * wphi;
      section_lines(g, r, level, z, s, xsplit,
                    [&](double x, double ylo, double yhi, double wx) { line(z, x, ylo, yhi, wz * wx); });
    });
  });
}

// |v|^p with the common exponents exact.
double power(double v, double p) {
  const double a = std::abs(v);
  return p == 1.0 ? a : p == 2.0 ? a * a : std::pow(a, p);
}

// Whether |c − u|^p is smooth in u whatever the sign of c − u.
bool smooth_power(double p) { return p == 2.0 || p == 4.0; }

// The roots of h in (a, b) from the samples hs at the sorted points xs
// (xs[0] = a, xs.back() = b): each sign change between consecutive samples
// beyond noise refined by bracketed_root; and where a discrete interior
// extremum comes within its own variation of zero (a pair of roots between
// two samples may hide there: a level curve nearly tangent to the line),
// extremum_roots' full search instead.  Unlike extremum_roots it runs no
// Brent search at the ends or at extrema far from zero, the common case on
// the short lines of a cut cell, where that was most of the cost.
template <class H>
std::vector<double> level_roots(const H& h, const std::vector<double>& xs, const std::vector<double>& hs,
                                double noise) {
  const std::size_t m = hs.size();
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const double l = hs[i - 1], v = hs[i], r = hs[i + 1];
    const bool ext = (v <= l && v <= r) || (v >= l && v >= r);
    if (ext && std::abs(v) <= std::abs(l - v) + std::abs(r - v) && std::abs(v) > noise)
      return extremum_roots(h, xs.front(), xs.back(), kLevelSamples, noise);
  }
  std::vector<double> out;
  std::size_t last = m;  // the last sample beyond noise
  for (std::size_t i = 0; i < m; ++i) {
    if (!(std::abs(hs[i]) > noise)) continue;
    if (last < m && (hs[last] > 0) != (hs[i] > 0)) out.push_back(bracketed_root(h, xs[last], xs[i], hs[last], hs[i]));
    last = i;
  }
  return out;
}

// level_roots on kLevelSamples + 1 equispaced samples of [a, b].
template <class H>
std::vector<double> level_roots(const H& h, double a, double b, double noise) {
  std::vector<double> xs(kLevelSamples + 1), hs(kLevelSamples + 1);
  for (int i = 0; i <= kLevelSamples; ++i) {
    xs[i] = i == kLevelSamples ? b : a + (b - a) * i / kLevelSamples;
    hs[i] = h(xs[i]);
  }
  return level_roots(h, xs, hs, noise);
}

class CellRule {
 public:
  CellRule(const Field<3>& u, const Box<3>& cell, const BallShape& ball, double t, int n)
      : u_(u), g_(geometry(cell, ball)), t_(t), n_(n) {
    refuse_breaks(cell);
  }

  double at(double x, double y, double z) const {
    ++evaluations;
    return u_({g_.c[0] + x, g_.c[1] + y, g_.c[2] + z}, t_);
  }

  // ∫1, ∫u and ∫|c − u|^p for each p from one sampling (plain rule), with
  // the range of u − c over the nodes.
  struct Sums {
    double volume = 0.0, integral = 0.0, lo = 0.0, hi = 0.0;
    std::vector<double> dev;
  };
  Sums smooth(const double* c, const std::vector<double>& ps) const {
    Sums out;
    out.dev.assign(ps.size(), 0.0);
    const Rule01& r = rule(n_);
    bool first = true;
    auto none = [](auto...) { return std::vector<double>{}; };
    for_each_line(g_, n_, false, none, none, [&](double z, double x, double ylo, double yhi, double w) {
      const double l = yhi - ylo;
      out.volume += w * l;
      for (int k = 0; k < n_; ++k) {
        const double v = at(x, ylo + l * r.x[k], z), wk = w * l * r.w[k];
        out.integral += wk * v;
        if (!c) continue;
        const double d = v - *c;
        if (first) out.lo = out.hi = d, first = false;
        out.lo = std::min(out.lo, d), out.hi = std::max(out.hi, d);
        for (std::size_t i = 0; i < ps.size(); ++i) out.dev[i] += wk * power(d, ps[i]);
      }
    });
    return out;
  }

  // ∫|c − u|^p for each p, split along the level surface u = c.
  std::vector<double> split(double c, const std::vector<double>& ps) const {
    const double noise = kLevelNoise * std::abs(c);
    const Rule01& r = rule(n_);
    std::vector<double> out(ps.size(), 0.0);
    const auto sign = derivative_signs(noise);
    auto zsplit = [&](double a, double b) {
      std::vector<double> extra;
      const double sm = section_radius(g_, 0.5 * (a + b));
      const double xa = std::max(g_.x0, -sm), xb = std::min(g_.x1, sm);
      for (int type = 0; type < 8; ++type) {
        const double xm = corner_x(g_, type, sm);
        if (!(xm >= xa && xm <= xb)) continue;
        for (int upper = 0; upper < 2; ++upper) {
          auto h = [&](double z) {
            const double s = section_radius(g_, z);
            double x = corner_x(g_, type, s);
            if (std::isnan(x)) x = type % 2 == 0 ? -s : s;  // at a piece's end, rounding
            x = std::clamp(x, g_.x0, g_.x1);
            const auto [lo, hi] = y_limits(g_, s, x);
            return at(x, upper ? std::max(lo, hi) : lo, z) - c;
          };
          const auto roots = level_roots(h, a, b, noise);
          extra.insert(extra.end(), roots.begin(), roots.end());
        }
      }
      // The heights where the level curve of a side face or of the sphere
      // is tangent to the planes z = const: the extrema of u along the
      // face's or the sphere's section crossing c (level_tangencies), where
      // the derivative along it can vanish (derivative_signs).
      auto add = [&](const std::vector<double>& v) { extra.insert(extra.end(), v.begin(), v.end()); };
      auto tangencies = [&](const auto& h, const auto& inner) {
        add(level_tangencies(h, inner, a, b, kLevelSamples, kLevelSamples, noise));
      };
      if (!sign.x)  // faces y = y0, y1: u along x
        for (double y : {g_.y0, g_.y1})
          tangencies([&](double z, double x) { return at(x, y, z) - c; },
                     [&](double z) { return face_chord(section_radius(g_, z), y, g_.x0, g_.x1); });
      if (!sign.y)  // faces x = x0, x1: u along y
        for (double x : {g_.x0, g_.x1})
          tangencies([&](double z, double y) { return at(x, y, z) - c; },
                     [&](double z) { return face_chord(section_radius(g_, z), x, g_.y0, g_.y1); });
      if (!sign.x && !sign.y) {  // inside: the critical value of u on the plane z crossing c
        ++interior_searches;
        add(interior_tangencies(c, a, b, noise));
      }
      if (!sign.theta)  // the sphere: u along the section circle
        tangencies(
            [&](double z, double th) {
              const double s = section_radius(g_, z);
              return at(s * std::cos(th), s * std::sin(th), z) - c;
            },
            [&](double z) { return circle_cuts(section_radius(g_, z)); });
      return extra;
    };
    auto xsplit = [&](double z, double s, double a, double b) {
      std::vector<double> extra;
      for (int upper = 0; upper < 2; ++upper) {
        auto h = [&](double x) {
          const auto [lo, hi] = y_limits(g_, s, x);
          return at(x, upper ? std::max(lo, hi) : lo, z) - c;
        };
        const auto roots = level_roots(h, a, b, noise);
        extra.insert(extra.end(), roots.begin(), roots.end());
      }
      auto h2 = [&](double x, double y) { return at(x, y, z) - c; };
      auto inner = [&](double x) {
        const auto [lo, hi] = y_limits(g_, s, x);
        return std::vector<double>{lo, std::max(lo, hi)};
      };
      // A tangency of the level curve to the y lines needs ∂u/∂y = 0 on
      // it: where u is strictly monotone in y, the same way, on a grid of
      // the piece, there is none and level_tangencies' search (~10³
      // evaluations per piece) is skipped.
      if (!monotone_in_y(h2, inner, a, b, noise)) {
        const auto tangencies = level_tangencies(h2, inner, a, b, kLevelSamples, kLevelSamples, noise);
        extra.insert(extra.end(), tangencies.begin(), tangencies.end());
      }
      return extra;
    };
    auto line = [&](double z, double x, double ylo, double yhi, double w, std::vector<double>& acc) {
      auto h = [&](double y) { return at(x, y, z) - c; };
      // The line's samples: its ends and the nodes of the unsplit rule,
      // which are the whole line's integral where no root is found.
      const double l = yhi - ylo;
      ys_.assign(1, ylo), hs_.assign(1, h(ylo));
      for (int k = 0; k < n_; ++k) ys_.push_back(ylo + l * r.x[k]), hs_.push_back(h(ys_.back()));
      ys_.push_back(yhi), hs_.push_back(h(yhi));
      const auto roots = level_roots(h, ys_, hs_, noise);
      if (roots.empty()) {
        for (int k = 0; k < n_; ++k)
          for (std::size_t i = 0; i < ps.size(); ++i) acc[i] += w * l * r.w[k] * power(hs_[k + 1], ps[i]);
        return;
      }
      const auto ys = pieces(ylo, yhi, roots);
      for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
        const double lj = ys[j + 1] - ys[j];
        for (int k = 0; k < n_; ++k) {
          const double d = at(x, ys[j] + lj * r.x[k], z) - c, wk = w * lj * r.w[k];
          for (std::size_t i = 0; i < ps.size(); ++i) acc[i] += wk * power(d, ps[i]);
        }
      }
    };
    for_each_line(g_, n_, true, zsplit, xsplit,
                  [&](double z, double x, double ylo, double yhi, double w) { line(z, x, ylo, yhi, w, out); });
    return out;
  }

 private:
  // This rule assumes u smooth in the cell: a field that lists a break on
  // the cell's axis lines through its centre or its edges is refused (its
  // jumps or kinks would need splits this file does not make).
  void refuse_breaks(const Box<3>& cell) const {
    for (int axis = 0; axis < 3; ++axis) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int corner = 0; corner < 5; ++corner) {
        Point<3> p{};
        p[a] = corner == 4 ? 0.5 * (cell.lo[a] + cell.hi[a]) : corner & 1 ? cell.hi[a] : cell.lo[a];
        p[b] = corner == 4 ? 0.5 * (cell.lo[b] + cell.hi[b]) : corner & 2 ? cell.hi[b] : cell.lo[b];
        if (!u_.breaks(p, axis, cell.lo[axis], cell.hi[axis], t_).empty())
          throw std::domain_error(
              "cell quadrature over a box clipped to a ball: the field has a break in the cell (only "
              "fields smooth in the cell are implemented)");
      }
    }
  }

  // Whether h(x, ·) is strictly monotone on the inner line at x, in one
  // direction for all x, on a grid of 9 × 9 samples of the piece (the
  // lines' ends included; the x inside, where no line is degenerate).
  template <class H2, class Inner>
  static bool monotone_in_y(const H2& h, const Inner& inner, double a, double b, double noise) {
    constexpr int m = 8;
    int sign = 0;
    for (int i = 0; i <= m; ++i) {
      const double x = a + (b - a) * (i + 0.5) / (m + 1);
      const auto lim = inner(x);
      double prev = 0.0;
      for (int j = 0; j <= m; ++j) {
        const double v = h(x, lim[0] + (lim[1] - lim[0]) * j / m);
        if (j > 0) {
          const double d = v - prev;
          if (!(std::abs(d) > noise)) return false;
          const int sg = d > 0 ? 1 : -1;
          if (sign == 0) sign = sg;
          if (sg != sign) return false;
        }
        prev = v;
      }
    }
    return true;
  }

  // The integrand's other singularities in z are the heights where the
  // level surface is tangent to a plane z = const (∂u/∂x = ∂u/∂y = 0 on
  // it), or its section tangent to a side line (∂u/∂x = 0 on a face y = y0,
  // y1; ∂u/∂y = 0 on x = x0, x1) or to the section circle (∂u/∂θ = 0 on
  // the sphere, θ the angle about the z axis through the centre).  Which of
  // ∂u/∂x, ∂u/∂y, ∂u/∂θ keeps one sign on a 6 × 6 × 6 grid of the cell
  // (central differences) says which cannot occur.
  struct Signs {
    bool x = true, y = true, theta = true;
  };
  Signs derivative_signs(double noise) const {
    constexpr int m = 6;
    const double d = 1e-4 * std::min(g_.x1 - g_.x0, g_.y1 - g_.y0);
    int sx = 0, sy = 0, st = 0;
    Signs out;
    auto same = [&](int& sign, double v) {
      if (!(std::abs(v) > noise)) return false;
      const int sg = v > 0 ? 1 : -1;
      if (sign == 0) sign = sg;
      return sg == sign;
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
          const double x = g_.x0 + (g_.x1 - g_.x0) * (i + 0.5) / m, y = g_.y0 + (g_.y1 - g_.y0) * (j + 0.5) / m;
          const double z = g_.z0 + (g_.z1 - g_.z0) * (k + 0.5) / m;
          const double ux = at(x + d, y, z) - at(x - d, y, z), uy = at(x, y + d, z) - at(x, y - d, z);
          out.x = out.x && same(sx, ux);
          out.y = out.y && same(sy, uy);
          out.theta = out.theta && same(st, -y * ux + x * uy);
          if (!out.x && !out.y && !out.theta) return out;
        }
    return out;
  }

  // The heights in (a, b) where the critical value of u on the plane z
  // (∂u/∂x = ∂u/∂y = 0, in the cell's rectangle) crosses c: nested Brent
  // searches (an extremum in y for each x, of the kind u_yy says at the
  // centre, then the extremum of that in x, of the kind its samples say:
  // a maximum, minimum or saddle of u on the plane), sampled over z and
  // refined by bracketed_root.  A critical point at the rectangle's edge is
  // none (the faces' searches cover those).
  std::vector<double> interior_tangencies(double c, double a, double b, double noise) const {
    const double xm = 0.5 * (g_.x0 + g_.x1), ym = 0.5 * (g_.y0 + g_.y1);
    const double edge_x = 1e-9 * (g_.x1 - g_.x0), edge_y = 1e-9 * (g_.y1 - g_.y0);
    const double nan = std::nan("");
    // u − c at the critical point of the plane z, NaN if it is not inside.
    auto critical = [&](double z) {
      const double zc = std::clamp(z, g_.z0, g_.z1);
      const double dy = 1e-3 * (g_.y1 - g_.y0);
      const bool ymin = at(xm, ym + dy, zc) + at(xm, ym - dy, zc) > 2 * at(xm, ym, zc);
      bool inside = true;
      auto fy = [&](double x) {
        const auto [y, v] = detail::local_extremum([&](double y) { return at(x, y, zc); }, g_.y0, g_.y1, ymin);
        if (!(y > g_.y0 + edge_y && y < g_.y1 - edge_y)) inside = false;
        return v;
      };
      const double f0 = fy(g_.x0 + 0.25 * (g_.x1 - g_.x0)), f1 = fy(xm), f2 = fy(g_.x1 - 0.25 * (g_.x1 - g_.x0));
      const bool xmin = f0 + f2 > 2 * f1;
      inside = true;
      const auto [x, v] = detail::local_extremum(fy, g_.x0, g_.x1, xmin);
      fy(x);  // whether the y extremum at x is inside
      if (!inside || !(x > g_.x0 + edge_x && x < g_.x1 - edge_x)) return nan;
      return v - c;
    };
    std::vector<double> out;
    double zp = a, hp = critical(a);
    for (int i = 1; i <= kLevelSamples; ++i) {
      const double z = i == kLevelSamples ? b : a + (b - a) * i / kLevelSamples, h = critical(z);
      if (std::abs(hp) > noise && std::abs(h) > noise && (hp > 0) != (h > 0)) {
        // Refined where the critical point stays inside; else the sample.
        try {
          out.push_back(bracketed_root(
              [&](double v) {
                const double r = critical(v);
                return std::isnan(r) ? (hp > 0 ? 1.0 : -1.0) * noise : r;
              },
              zp, z, hp, h));
        } catch (const std::runtime_error&) {
          out.push_back(0.5 * (zp + z));
        }
      }
      zp = z, hp = h;
    }
    return out;
  }

  // The angles where the circle of radius s crosses the cell's side lines
  // within the sides, sorted over one turn from the direction opposite the
  // cell's centre (the arcs inside the cell lie between them; the others
  // are searched too, harmlessly), with the turn's ends.
  std::vector<double> circle_cuts(double s) const {
    const double th0 = std::atan2(-0.5 * (g_.y0 + g_.y1), -0.5 * (g_.x0 + g_.x1));
    constexpr double tau = 2 * std::numbers::pi;
    std::vector<double> cuts{th0, th0 + tau};
    auto add = [&](double dx, double dy) {
      double th = std::atan2(dy, dx);
      while (th < th0) th += tau;
      while (th >= th0 + tau) th -= tau;
      cuts.push_back(th);
    };
    for (double x : {g_.x0, g_.x1})
      if (std::abs(x) < s)
        for (double sg : {-1.0, 1.0}) {
          const double y = sg * std::sqrt(s * s - x * x);
          if (y >= g_.y0 && y <= g_.y1) add(x, y);
        }
    for (double y : {g_.y0, g_.y1})
      if (std::abs(y) < s)
        for (double sg : {-1.0, 1.0}) {
          const double x = sg * std::sqrt(s * s - y * y);
          if (x >= g_.x0 && x <= g_.x1) add(x, y);
        }
    std::sort(cuts.begin(), cuts.end());
    return cuts;
  }

  const Field<3>& u_;
  Geometry g_;
  double t_;
  int n_;
  mutable std::vector<double> ys_, hs_;  // one line's samples (scratch)
};

}  // namespace

BallCut classify(const Box<3>& cell, const BallShape& b) {
  double far = 0.0, near = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = cell.lo[a] - b.center[a], hi = cell.hi[a] - b.center[a];
    far += std::max(lo * lo, hi * hi);
    const double q = std::clamp(0.0, lo, hi);
    near += q * q;
  }
  const double R2 = b.radius * b.radius;
  if (far < R2) return BallCut::inside;
  if (!(near < R2)) return BallCut::outside;
  return BallCut::cut;
}

double ball_cell_volume(const Box<3>& cell, const BallShape& ball, int order) {
  evaluations = 0;
  const Geometry g = geometry(cell, ball);
  double v = 0.0;
  auto none = [](auto...) { return std::vector<double>{}; };
  for_each_line(g, order, false, none, none, [&](double, double, double ylo, double yhi, double w) { v += w * (yhi - ylo); });
  return v;
}

double ball_cell_integral(const Field<3>& u, const Box<3>& cell, const BallShape& ball, double t, int order) {
  evaluations = 0;
  return CellRule(u, cell, ball, t, order).smooth(nullptr, {}).integral;
}

std::vector<double> ball_cell_deviations(const Field<3>& u, const Box<3>& cell, const BallShape& ball, double t,
                                         double c, const std::vector<double>& ps, int order) {
  for (double p : ps)
    if (!(p >= 1.0)) throw std::invalid_argument("cell_deviation: p >= 1");
  evaluations = 0;
  const CellRule rule(u, cell, ball, t, order);
  const auto sums = rule.smooth(&c, ps);
  // A sign change of u − c beyond round-off among the nodes: the level
  // surface crosses the cell, a kink of |c − u|^p for p not even.
  const double noise = kLevelNoise * std::abs(c);
  const bool crossed = sums.lo < -noise && sums.hi > noise;
  std::vector<double> out = sums.dev, kinked;
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (crossed && !smooth_power(ps[i])) kinked.push_back(ps[i]), at.push_back(i);
  if (!kinked.empty()) {
    const auto v = rule.split(c, kinked);
    for (std::size_t i = 0; i < at.size(); ++i) out[at[i]] = v[i];
  }
  return out;
}

long ball_cell_evaluations() { return evaluations; }
long ball_cell_interior_searches() { return interior_searches; }

}  // namespace sphconv::reference
