#include "reference/diagonal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference/profile.hpp"

namespace sphconv::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double max_speed(const RiemannSolution& r) {
  return r.waves().empty() ? -kInf : r.waves().back().speed_plus;
}
double min_speed(const RiemannSolution& r) {
  return r.waves().empty() ? kInf : r.waves().front().speed_minus;
}

}  // namespace

DiagonalQuadrants::DiagonalQuadrants(const QuadrantStates& q, const ScalarFlux& f,
                                     bool burgers)
    : q_(q),
      f_(f),
      burgers_(burgers),
      c0_(q.center[0] - q.center[1]),
      sm_(0.5 * (q.center[0] + q.center[1])),
      pos_(make_side(q.sw, q.se, q.ne)),
      neg_(make_side(q.sw, q.nw, q.ne)) {}

DiagonalQuadrants::Side DiagonalQuadrants::make_side(double a, double m, double b) const {
  Side s{a, m, b, solve_riemann(f_, a, m), solve_riemann(f_, m, b)};
  const double gap = max_speed(s.left) - min_speed(s.right);
  // Waves of the left jump outrun those of the right one: they meet at
  // t* = γ / gap (both jumps have waves, so gap is finite).
  s.interact = std::isfinite(gap) && gap > 0.0;
  if (!s.interact) return s;
  s.gamma1 = gap;
  if (!burgers_) return s;
  // Burgers (f' = u): a > m > b two shocks; a < m > b fan then shock;
  // a > m < b shock then fan (a ≤ m ≤ b does not interact).
  if (a > m && m > b) {
    s.kind = Side::Kind::shocks;
  } else if (a < m && m > b) {
    s.kind = Side::Kind::fan_shock;
    // The shock's left state b + (m − b)√(t*/t) reaches a at
    // t** = t* ((m − b)/(a − b))², i.e. γ = t (a − b)² / (2 (m − b)).
    if (a > b) s.gamma2 = (a - b) * (a - b) / (2.0 * (m - b));
  } else if (a > m && m < b) {
    s.kind = Side::Kind::shock_fan;
    if (b < a) s.gamma2 = (a - b) * (a - b) / (2.0 * (a - m));
  }
  return s;
}

std::vector<double> DiagonalQuadrants::regime_edges(const Side& s, double t) const {
  std::vector<double> out;
  if (s.interact) out.push_back(s.gamma1 * t);
  if (s.gamma2 > 0.0) out.push_back(s.gamma2 * t);
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

[[noreturn]] void unsolved(const DiagonalQuadrants::Side& s, double gamma, double t,
                           const std::string& flux) {
  throw std::runtime_error(
      "exact kind diagonal: on this line x − y = c (|c − (cx − cy)| = " + std::to_string(gamma) +
      ") the waves of the two jumps meet at t = " + std::to_string(gamma / s.gamma1) +
      " < t = " + std::to_string(t) + "; past their interaction only flux burgers is solved, not " +
      flux);
}

}  // namespace

double DiagonalQuadrants::line_value(const Side& s, double z, double gamma, double t) const {
  const double a = s.a, b = s.b;
  if (!s.interact || gamma >= s.gamma1 * t) {
    // The two Riemann solutions side by side; left of the right problem's
    // slowest wave the left solution holds (it is m on its right).
    if ((z - 0.5 * gamma) < min_speed(s.right) * t) return s.left.value((z + 0.5 * gamma) / t);
    return s.right.value((z - 0.5 * gamma) / t);
  }
  if (s.kind == Side::Kind::none) unsolved(s, gamma, t, f_.name);
  const auto c = curves(s, gamma, t);
  const auto at = [&](const Curve& k) { return k.alpha + k.beta * gamma + k.kappa * std::sqrt(gamma); };
  const bool merged = s.kind == Side::Kind::shocks || gamma < s.gamma2 * t;
  if (merged) return z < at(c[0]) ? a : b;  // one shock a | b
  if (s.kind == Side::Kind::fan_shock) {
    // a | fan from z = −γ/2 | shock | b.
    if (z < at(c[0])) return a;
    if (z < at(c[1])) return (z + 0.5 * gamma) / t;
    return b;
  }
  // shock_fan: a | shock | fan from z = +γ/2 | b.
  if (z < at(c[0])) return a;
  if (z < at(c[1])) return (z - 0.5 * gamma) / t;
  return b;
}

std::vector<DiagonalQuadrants::Curve> DiagonalQuadrants::curves(const Side& s, double gamma,
                                                                double t) const {
  std::vector<Curve> out;
  const double a = s.a, m = s.m, b = s.b;
  if (!s.interact || gamma >= s.gamma1 * t) {
    for (double xi : s.left.breaks()) out.push_back({xi * t, -0.5, 0.0});
    for (double xi : s.right.breaks()) out.push_back({xi * t, 0.5, 0.0});
    return out;
  }
  if (s.kind == Side::Kind::none) unsolved(s, gamma, t, f_.name);
  if (s.kind == Side::Kind::shocks || (s.kind == Side::Kind::fan_shock && gamma < s.gamma2 * t)) {
    // The merged shock a | b: X = X* + (a + b)/2 (t − t*), X* where the two
    // shocks (or the shock and the fan's tail) met.
    out.push_back({0.5 * (a + b) * t, (m - b) / (a - b) - 0.5, 0.0});
  } else if (s.kind == Side::Kind::shock_fan && gamma < s.gamma2 * t) {
    out.push_back({0.5 * (a + b) * t, 0.5 - (a - m) / (a - b), 0.0});
  } else if (s.kind == Side::Kind::fan_shock) {
    // Fan head z = −γ/2 + a t; shock X = −γ/2 + b t + √(2 (m − b) t γ).
    out.push_back({a * t, -0.5, 0.0});
    out.push_back({b * t, -0.5, std::sqrt(2.0 * (m - b) * t)});
  } else {
    // Shock X = γ/2 + a t − √(2 (a − m) t γ); fan tail z = γ/2 + b t.
    out.push_back({a * t, 0.5, -std::sqrt(2.0 * (a - m) * t)});
    out.push_back({b * t, 0.5, 0.0});
  }
  return out;
}

double DiagonalQuadrants::operator()(const Point<2>& x, double t) const {
  if (t <= 0.0) return QuadrantsField(q_)(x, 0.0);
  const double g = x[0] - x[1] - c0_, z = 0.5 * (x[0] + x[1]) - sm_;
  return line_value(g > 0 ? pos_ : neg_, z, std::abs(g), t);
}

std::vector<double> DiagonalQuadrants::line_breaks(const Point<2>& p, const Point<2>& d,
                                                   double a, double b, double t) const {
  if (t <= 0.0) return QuadrantsField(q_).line_breaks(p, d, a, b, 0.0);
  // Along the line: g(r) = g0 + rho r, z(r) = z0 + delta r.
  const double g0 = p[0] - p[1] - c0_, rho = d[0] - d[1];
  const double z0 = 0.5 * (p[0] + p[1]) - sm_, delta = 0.5 * (d[0] + d[1]);
  // Pieces of (a, b) on which the side and the regime are fixed: split where
  // g = 0 and where |g| crosses a regime edge of either side.
  std::vector<double> cuts{a, b};
  if (rho != 0.0) {
    cuts.push_back(-g0 / rho);
    for (const Side* s : {&pos_, &neg_})
      for (double e : regime_edges(*s, t)) {
        const double sg = s == &pos_ ? 1.0 : -1.0;
        cuts.push_back((sg * e - g0) / rho);
      }
  }
  cuts = clip_sorted(cuts, a, b);
  std::vector<double> out(cuts.begin(), cuts.end());  // junctions: harmless extras
  cuts.insert(cuts.begin(), a);
  cuts.push_back(b);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1];
    if (!(hi > lo)) continue;
    const double gm = g0 + rho * 0.5 * (lo + hi);
    const bool positive = gm > 0;
    const Side& s = positive ? pos_ : neg_;
    const double sg = positive ? 1.0 : -1.0;
    // γ(r) = gam0 + gam1 r on the piece.
    const double gam0 = sg * g0, gam1 = sg * rho;
    for (const Curve& k : curves(s, std::abs(gm), t)) {
      std::vector<double> roots;
      if (k.kappa == 0.0 || gam1 == 0.0) {
        // z0 + delta r = alpha + beta (gam0 + gam1 r) + kappa √γ (γ fixed if gam1 = 0).
        const double lin = delta - k.beta * gam1;
        const double rhs = k.alpha + k.beta * gam0 +
                           (k.kappa != 0.0 ? k.kappa * std::sqrt(std::max(0.0, gam0)) : 0.0) - z0;
        if (lin != 0.0) roots.push_back(rhs / lin);
      } else {
        // q = √γ ≥ 0, r = (q² − gam0)/gam1:  A q² + B q + C = 0.
        const double A = (delta - k.beta * gam1) / gam1, B = -k.kappa;
        const double C = z0 - k.alpha - delta * gam0 / gam1;
        std::vector<double> qs;
        if (A == 0.0) {
          qs.push_back(-C / B);
        } else {
          const double disc = B * B - 4 * A * C;
          if (disc >= 0.0) {
            // The stable pair of roots (no cancellation).
            const double w = -0.5 * (B + std::copysign(std::sqrt(disc), B));
            if (w != 0.0) qs.push_back(C / w);
            qs.push_back(w / A);
          }
        }
        for (double q : qs)
          if (q >= 0.0) roots.push_back((q * q - gam0) / gam1);
      }
      for (double r : roots)
        if (r > lo && r < hi) out.push_back(r);
    }
  }
  return clip_sorted(out, a, b);
}

std::vector<double> DiagonalQuadrants::breaks(const Point<2>& x0, int axis, double a, double b,
                                              double t) const {
  return axis_breaks_from_lines<2>(*this, x0, axis, a, b, t);
}

std::vector<double> DiagonalQuadrants::section_breaks(const Point<2>& x0, int axis,
                                                      const Box<2>& cell, double t) const {
  auto out = Field<2>::section_breaks(x0, axis, cell, t);
  if (axis != 0 || t <= 0.0) return out;
  const double lo = cell.lo[0], hi = cell.hi[0], ylo = cell.lo[1], yhi = cell.hi[1];
  // A point (g, z) of the line-coordinates, kept if it lies in the cell.
  const auto add = [&](double g, double z) {
    const double c = c0_ + g, s = sm_ + z, x = s + 0.5 * c, y = s - 0.5 * c;
    if (x > lo && x < hi && y >= ylo && y <= yhi) out.push_back(x);
  };
  for (const Side* sp : {&pos_, &neg_}) {
    const Side& s = *sp;
    const double sg = sp == &pos_ ? 1.0 : -1.0;
    std::vector<double> edges = regime_edges(s, t);
    edges.insert(edges.begin(), 0.0);
    // Junctions: every curve of the regimes on both sides of each edge,
    // evaluated at the edge (on the diagonal γ = 0 the two sides meet).
    for (double e : edges)
      for (double gam : {e * (1 - 1e-12), e * (1 + 1e-12) + 1e-300}) {
        if (s.interact && gam < s.gamma1 * t && s.kind == Side::Kind::none) continue;
        for (const Curve& k : curves(s, gam, t))
          add(sg * e, k.alpha + k.beta * e + k.kappa * std::sqrt(e));
      }
    // Tangency of a curved shock to the lines x = const: along the curve
    // x(γ) = sm + z(γ) + (c0 + sg γ)/2 is stationary where
    // beta + sg/2 + kappa / (2 √γ) = 0.
    if (!s.interact || s.kind == Side::Kind::none) continue;
    const double gin = 0.5 * (s.gamma2 * t + s.gamma1 * t);  // inside the curved regime
    for (const Curve& k : curves(s, gin, t)) {
      if (k.kappa == 0.0 || k.beta + 0.5 * sg == 0.0) continue;
      const double q = -k.kappa / (2.0 * (k.beta + 0.5 * sg));
      const double gam = q * q;
      if (q > 0.0 && gam > s.gamma2 * t && gam < s.gamma1 * t)
        add(sg * gam, k.alpha + k.beta * gam + k.kappa * q);
    }
  }
  return out;
}

std::vector<double> DiagonalQuadrants::arc_breaks(const Point<2>&, double, double, double,
                                                  double) const {
  throw std::logic_error("exact kind diagonal: polar and disc cells are not supported (box cells only)");
}

std::vector<double> DiagonalQuadrants::radial_breaks(const Point<2>&, double, double,
                                                     double) const {
  throw std::logic_error("exact kind diagonal: polar and disc cells are not supported (box cells only)");
}

}  // namespace sphconv::reference
