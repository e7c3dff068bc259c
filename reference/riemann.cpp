#include "reference/riemann.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

// One piece of the lower convex envelope of g on [a, b]: a chord (where the
// envelope lies below g: a shock) or a stretch where it equals g (a fan).
struct Piece {
  bool chord;
  double p, q;  // p < q
};

// The residual of "the chord from (p, g(p)) touches g tangentially at v":
// g'(v)(v − p) − (g(v) − g(p)).  Zero at a tangent point; it changes sign
// there wherever g'' ≠ 0.
template <class G, class DG>
double tangency(const G& g, const DG& dg, double v, double p) {
  return dg(v) * (v - p) - (g(v) - g(p));
}

// The root of h in [lo, hi] near the sampled seed: the bracket is widened up
// to 8 grid steps; if no sign change is found the seed is returned (this only
// happens where g'' vanishes at the tangent point, where the seed is then the
// tangent point to within one grid step).
template <class H>
double refine(const H& h, double seed, double step, double lo, double hi) {
  for (double w = step; w <= 8 * step; w *= 2) {
    const double a = std::max(lo, seed - w), b = std::min(hi, seed + w);
    const double ha = h(a), hb = h(b);
    if (ha == 0.0) return a;
    if (hb == 0.0) return b;
    if ((ha > 0) != (hb > 0)) return bracketed_root(h, a, b, ha, hb);
  }
  return seed;
}

template <class G, class DG>
std::vector<Piece> lower_envelope(const G& g, const DG& dg, double a, double b,
                                  int n) {
  std::vector<double> u(n + 1), v(n + 1);
  for (int i = 0; i <= n; ++i) {
    u[i] = i == n ? b : a + (b - a) * i / n;
    v[i] = g(u[i]);
  }
  // Andrew's monotone chain, lower hull: collinear points are dropped, so a
  // linear stretch of g is one chord (a contact discontinuity).
  std::vector<int> hull;
  for (int i = 0; i <= n; ++i) {
    while (hull.size() >= 2) {
      const int o = hull[hull.size() - 2], m = hull.back();
      const double cross =
          (u[m] - u[o]) * (v[i] - v[o]) - (v[m] - v[o]) * (u[i] - u[o]);
      if (cross > 0) break;
      hull.pop_back();
    }
    hull.push_back(i);
  }
  // Consecutive grid points on the hull are a fan stretch, gaps a chord.
  std::vector<std::pair<int, int>> runs;  // [first, last] hull indices, chord?
  std::vector<Piece> pieces;
  for (std::size_t k = 0; k + 1 < hull.size(); ++k) {
    const bool chord = hull[k + 1] - hull[k] > 1;
    if (!pieces.empty() && pieces.back().chord == chord && !chord) {
      pieces.back().q = u[hull[k + 1]];
      runs.back().second = hull[k + 1];
    } else {
      pieces.push_back({chord, u[hull[k]], u[hull[k + 1]]});
      runs.push_back({hull[k], hull[k + 1]});
    }
  }
  // A "fan" on which g' does not change is a linear stretch: a contact.
  const double scale = std::max(std::abs(dg(a)), std::abs(dg(b))) + 1.0;
  for (auto& pc : pieces)
    if (!pc.chord && std::abs(dg(pc.q) - dg(pc.p)) <= 1e-13 * scale) pc.chord = true;
  // Merge adjacent chords (a contact next to a shock of the same speed).
  std::vector<Piece> merged;
  for (const auto& pc : pieces) {
    if (!merged.empty() && merged.back().chord && pc.chord)
      merged.back().q = pc.q;
    else
      merged.push_back(pc);
  }
  // Refine chord ends that are tangent points (interior ends).
  const double step = (b - a) / n;
  for (std::size_t k = 0; k < merged.size(); ++k) {
    Piece& c = merged[k];
    if (!c.chord) continue;
    const bool free_p = c.p > a, free_q = c.q < b;
    const double lo = k > 0 ? merged[k - 1].p : a;
    const double hi = k + 1 < merged.size() ? merged[k + 1].q : b;
    if (free_p && free_q) {
      // Bitangent: for each p, q(p) is the tangent point of the chord from p;
      // then p solves the tangency at p of the chord to q(p).
      const double qs = c.q;
      auto q_of = [&](double p) {
        return refine([&](double q) { return tangency(g, dg, q, p); }, qs,
                      step, p + step, hi);
      };
      c.p = refine(
          [&](double p) {
            const double q = q_of(p);
            return dg(p) * (q - p) - (g(q) - g(p));
          },
          c.p, step, lo, c.q - step);
      c.q = q_of(c.p);
    } else if (free_q) {
      const double p = c.p;
      c.q = refine([&](double q) { return tangency(g, dg, q, p); }, c.q, step,
                   p + step, hi);
    } else if (free_p) {
      const double q = c.q;
      c.p = refine([&](double p) { return tangency(g, dg, p, q); }, c.p, step,
                   lo, q - step);
    }
    if (k > 0) merged[k - 1].q = c.p;
    if (k + 1 < merged.size()) merged[k + 1].p = c.q;
  }
  return merged;
}

}  // namespace

RiemannSolution solve_riemann(const ScalarFlux& f, double ul, double ur,
                              int samples) {
  std::vector<Wave> waves;
  if (ul == ur) return RiemannSolution(f, ul, ur, waves);
  // ul < ur: lower convex envelope of f; ul > ur: upper concave envelope of f
  // = −(lower convex envelope of −f), traversed from ul down to ur.
  const double sg = ul < ur ? 1.0 : -1.0;
  auto g = [&](double u) { return sg * f.f(u); };
  auto dg = [&](double u) { return sg * f.df(u); };
  auto pieces = lower_envelope(g, dg, std::min(ul, ur), std::max(ul, ur), samples);
  if (sg < 0) std::reverse(pieces.begin(), pieces.end());
  for (const auto& pc : pieces) {
    const double um = sg > 0 ? pc.p : pc.q, up = sg > 0 ? pc.q : pc.p;
    if (pc.chord) {
      // Rankine–Hugoniot: s = [f]/[u].
      const double s = (f.f(up) - f.f(um)) / (up - um);
      waves.push_back({Wave::Kind::shock, um, up, s, s});
    } else {
      waves.push_back({Wave::Kind::fan, um, up, f.df(um), f.df(up)});
    }
  }
  return RiemannSolution(f, ul, ur, waves);
}

RiemannSolution::RiemannSolution(ScalarFlux f, double u_left, double u_right,
                                 std::vector<Wave> waves)
    : f_(std::move(f)), ul_(u_left), ur_(u_right), waves_(std::move(waves)) {}

double RiemannSolution::value(double xi) const {
  for (const auto& w : waves_) {
    if (xi < w.speed_minus) return w.u_minus;
    if (w.kind == Wave::Kind::fan && xi <= w.speed_plus) {
      // Invert f' on the fan: f' is monotone there (the envelope is f).
      auto h = [&](double u) { return f_.df(u) - xi; };
      return bracketed_root(h, std::min(w.u_minus, w.u_plus),
                            std::max(w.u_minus, w.u_plus));
    }
  }
  return ur_;
}

std::vector<double> RiemannSolution::breaks() const {
  std::vector<double> out;
  for (const auto& w : waves_) {
    out.push_back(w.speed_minus);
    out.push_back(w.speed_plus);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace sphconv::reference
