// Cells clipped by discs and polygons against closed-form areas and moments.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/clipped.hpp"
#include "reference/initial_fields.hpp"
#include "reference/profile.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

DomainShape unit_disc() { return disc_shape(0.0, 0.0, 1.0); }

TEST(Clipped, DiscAreaOverAGridIsPi) {
  double sum = 0.0;
  const int n = 10;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      sum += clipped_volume<2>({{x, y}, {x + 0.2, y + 0.2}}, unit_disc());
    }
  EXPECT_NEAR(sum, pi, 1e-12);
}

TEST(Clipped, DiscCellClosedForm) {
  // [0.5, 1] × [0, 0.5] ∩ unit disc: 0.5 (√0.75 − 0.5) + ∫_{√.75}^1 √(1 − x²).
  auto F = [](double x) { return 0.5 * (x * std::sqrt(1 - x * x) + std::asin(x)); };
  const double r = std::sqrt(0.75);
  const double area = 0.5 * (r - 0.5) + F(1.0) - F(r);
  EXPECT_NEAR(clipped_volume<2>({{0.5, 0.0}, {1.0, 0.5}}, unit_disc()), area, 1e-14);
}

TEST(Clipped, TriangleMomentsAndDeviation) {
  const DomainShape tri = polygon_shape({0, 0, 1, 0, 0, 1});
  const Box<2> b{{0, 0}, {1, 1}};
  EXPECT_NEAR(clipped_volume<2>(b, tri), 0.5, 1e-15);
  auto u = make_initial<2>({"affine", {}});  // u = x
  EXPECT_NEAR(cell_integral_clipped<2>(*u, b, tri, 0.0), 1.0 / 6, 1e-15);
  EXPECT_NEAR(cell_average_clipped<2>(*u, b, tri, 0.0), 1.0 / 3, 1e-15);
  // ∫_T |x − 1/2| = ∫_0^1 |x − 1/2| (1 − x) dx = 1/8.
  EXPECT_NEAR(cell_deviation_clipped<2>(*u, b, tri, 0.0, 0.5, 1.0), 0.125, 1e-14);
}

// A uniform state against a level an ulp away, on cells the polygon and the
// circle cut: ∫_{B∩Ω} |c − u|^p = |c − u|^p |B ∩ Ω| to round-off of that
// small value.  (Integrating 0 outside Ω and subtracting |c|^p |B \ Ω| left
// an error of an ulp of |c|^p |B \ Ω|: an L¹ of −1e-17 and an L² of 1e-9
// where the state is exact to 1e-16, its L² 1e-17.)
TEST(Clipped, UniformStateDeviationsAreRelativeToTheirOwnSize) {
  const ConstantField<2> one(1.0);
  const double c = 1.0 + 4 * std::numeric_limits<double>::epsilon(), delta = c - 1.0;
  const DomainShape tri = polygon_shape({0, 0, 1, 0, 0, 1});
  for (const auto& [cell, shape] : {std::pair{Box<2>{{0.45, 0.45}, {0.6, 0.6}}, tri},
                                    std::pair{Box<2>{{0.5, 0.0}, {1.0, 0.5}}, unit_disc()}}) {
    const double area = clipped_volume<2>(cell, shape);
    ASSERT_GT(area, 0.0);
    const auto d = cell_deviations_clipped<2>(one, cell, shape, 0.0, c, {1.0, 2.0});
    // Measured: 1.1–1.4e-6 relative (the quadrature's absolute floor, 1e-13
    // of |B|, is far above these values); the cancellation missed both by
    // 1e-18 to 1e-17, an ulp of |c|^p |B \ Ω|.
    EXPECT_NEAR(d[0], delta * area, 1e-4 * delta * area);
    EXPECT_NEAR(d[1], delta * delta * area, 1e-4 * delta * delta * area);
    const auto zero = cell_deviations_clipped<2>(one, cell, shape, 0.0, 1.0, {1.0, 2.0});
    // u ≡ c: what is left is the outside part's quadrature error, kept ≥ 0
    // (measured −7e-23 and −2e-38 before that).
    EXPECT_GE(zero[0], 0.0);
    EXPECT_LE(zero[0], 1e-21);
    EXPECT_GE(zero[1], 0.0);
    EXPECT_LE(zero[1], 1e-36);
  }
}

// --- A jump of the field crossing the clip boundary inside a cell ----------
//
// Where the jump line meets a polygon edge or the circle inside the cell, the
// inner integral of the iterated quadrature has a kink in the outer variable:
// without that point as a section break the cell "did not converge".  The
// closed forms below are independent of the quadrature: exact polygon
// clipping (Sutherland–Hodgman) with the shoelace area, and for the disc the
// area of a convex polygon ∩ disc edge by edge (triangles from the centre
// where an edge runs inside, circular sectors where it runs outside).

using P2 = std::array<double, 2>;
using Poly = std::vector<P2>;

double cross(const P2& a, const P2& b) { return a[0] * b[1] - a[1] * b[0]; }

// {x : g(x) < 0} ∩ poly for an affine g (one Sutherland–Hodgman step).
template <class G>
Poly clip_half_plane(const Poly& poly, G g) {
  Poly out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P2& a = poly[i];
    const P2& b = poly[(i + 1) % poly.size()];
    if (g(a) < 0) out.push_back(a);
    if ((g(a) < 0) != (g(b) < 0)) {
      const double l = g(a) / (g(a) - g(b));
      out.push_back({a[0] + l * (b[0] - a[0]), a[1] + l * (b[1] - a[1])});
    }
  }
  return out;
}

// poly ∩ the convex counter-clockwise polygon `clip`.
Poly clip_convex(Poly poly, const Poly& clip) {
  for (std::size_t i = 0; i < clip.size() && !poly.empty(); ++i) {
    const P2 p = clip[i], q = clip[(i + 1) % clip.size()];
    poly = clip_half_plane(poly, [&](const P2& x) {
      return -cross({q[0] - p[0], q[1] - p[1]}, {x[0] - p[0], x[1] - p[1]});
    });
  }
  return poly;
}

double shoelace(const Poly& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

// The area and first moments (about the origin) of poly ∩ disc(c, r) for a
// counter-clockwise polygon: those of each triangle (c, a, b) ∩ disc, signed,
// summed.  The edge is cut where it meets the circle; a sub-segment inside
// contributes its triangle (area × centroid (c + a + b)/3), one outside the
// sector between its ends' directions (∫∫ ρ (cos θ, sin θ) ρ dρ dθ =
// r³/3 (sin β − sin α, cos α − cos β)).
std::array<double, 3> disc_polygon_moments(const Poly& poly, const P2& c, double r) {
  double area = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P2 a{poly[i][0] - c[0], poly[i][1] - c[1]};
    const P2 b{poly[(i + 1) % poly.size()][0] - c[0], poly[(i + 1) % poly.size()][1] - c[1]};
    const P2 d{b[0] - a[0], b[1] - a[1]};
    // |a + s d|² = r²: s² |d|² + 2 s a·d + |a|² − r² = 0.
    const double A = d[0] * d[0] + d[1] * d[1], B = a[0] * d[0] + a[1] * d[1];
    const double C = a[0] * a[0] + a[1] * a[1] - r * r, disc = B * B - A * C;
    std::vector<double> s = {0.0};
    if (disc > 0)
      for (double root : {(-B - std::sqrt(disc)) / A, (-B + std::sqrt(disc)) / A})
        if (root > 0 && root < 1) s.push_back(root);
    s.push_back(1.0);
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const P2 p{a[0] + s[k] * d[0], a[1] + s[k] * d[1]};
      const P2 q{a[0] + s[k + 1] * d[0], a[1] + s[k + 1] * d[1]};
      const double sm = 0.5 * (s[k] + s[k + 1]);
      const P2 m{a[0] + sm * d[0], a[1] + sm * d[1]};
      if (m[0] * m[0] + m[1] * m[1] < r * r) {
        const double tri = 0.5 * cross(p, q);
        area += tri;
        mx += tri * (p[0] + q[0]) / 3;
        my += tri * (p[1] + q[1]) / 3;
      } else {
        const double al = std::atan2(p[1], p[0]);
        const double be = al + std::atan2(cross(p, q), p[0] * q[0] + p[1] * q[1]);
        area += 0.5 * r * r * (be - al);
        mx += r * r * r / 3 * (std::sin(be) - std::sin(al));
        my += r * r * r / 3 * (std::cos(al) - std::cos(be));
      }
    }
  }
  // Moments about the origin: shift back from the centre.
  return {area, mx + c[0] * area, my + c[1] * area};
}

double disc_polygon_area(const Poly& poly, const P2& c, double r) {
  return disc_polygon_moments(poly, c, r)[0];
}

// The area and first moments of a polygon (shoelace).
std::array<double, 3> polygon_moments(const Poly& poly) {
  double area = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P2& p = poly[i];
    const P2& q = poly[(i + 1) % poly.size()];
    const double w = cross(p, q);
    area += 0.5 * w;
    mx += w * (p[0] + q[0]) / 6;
    my += w * (p[1] + q[1]) / 6;
  }
  return {area, mx, my};
}

Poly box_poly(const Box<2>& b) {
  return {{b.lo[0], b.lo[1]}, {b.hi[0], b.lo[1]}, {b.hi[0], b.hi[1]}, {b.lo[0], b.hi[1]}};
}

// The step u = ul where n·x < pos, ur elsewhere (a Riemann initial datum).
struct Step {
  P2 n;
  double pos, ul, ur;
  PlaneWave<2> field() const {
    return PlaneWave<2>(std::make_shared<StepProfile>(ul, ur), {n[0], n[1]}, pos);
  }
  double g(const P2& x) const { return n[0] * x[0] + n[1] * x[1] - pos; }
};

// The reproducer's scene: a convex quadrilateral (counter-clockwise), the
// unit-square disc, and a jump along n = (0.8, 0.6).
const Poly kQuad = {{0.0, 0.0}, {1.0, 0.0}, {0.9, 0.8}, {0.1, 0.9}};

DomainShape quad_domain() {
  std::vector<double> vertices;
  for (const auto& v : kQuad) vertices.insert(vertices.end(), {v[0], v[1]});
  return polygon_shape(std::move(vertices));
}

DomainShape half_disc_domain() { return disc_shape(0.5, 0.5, 0.5); }

// The check of the closed forms themselves, where the answer is known
// without them (a helper that is wrong would make the tests below vacuous).
TEST(ClippedJump, ClosedFormsAgreeWithKnownAreas) {
  const Poly unit = box_poly({{0, 0}, {1, 1}});
  EXPECT_NEAR(shoelace(clip_convex(unit, kQuad)), shoelace(kQuad), 1e-15);
  EXPECT_NEAR(shoelace(clip_half_plane(unit, [](const P2& x) { return x[0] + x[1] - 1; })), 0.5,
              1e-15);
  EXPECT_NEAR(disc_polygon_area(unit, {0.5, 0.5}, 0.5), pi / 4, 1e-15);
  EXPECT_NEAR(disc_polygon_area(unit, {0.5, 0.5}, 0.1), pi * 0.01, 1e-15);
  // The unit square's moments are its centroid (1/2, 1/2); the half of the
  // unit disc x > 0 has x-moment 2/3 (∫∫ x = ∫_{−π/2}^{π/2} cos θ dθ / 3).
  const auto sq = polygon_moments(unit);
  EXPECT_NEAR(sq[1], 0.5, 1e-15);
  EXPECT_NEAR(sq[2], 0.5, 1e-15);
  const auto half = disc_polygon_moments(box_poly({{0, -2}, {2, 2}}), {0, 0}, 1.0);
  EXPECT_NEAR(half[0], pi / 2, 1e-15);
  EXPECT_NEAR(half[1], 2.0 / 3, 1e-15);
  EXPECT_NEAR(half[2], 0.0, 1e-15);
  // DiscCellClosedForm's cell, by the other formula.
  auto F = [](double x) { return 0.5 * (x * std::sqrt(1 - x * x) + std::asin(x)); };
  const double r = std::sqrt(0.75);
  EXPECT_NEAR(disc_polygon_area(box_poly({{0.5, 0.0}, {1.0, 0.5}}), {0, 0}, 1.0),
              0.5 * (r - 0.5) + F(1.0) - F(r), 1e-15);
}

// The reference's answers on one cell against the closed-form areas of the
// two states' parts: the integral of the step and ∫|c − u|^p for a generic c,
// for c equal to a state (runs where u ≡ c) and for p = 1, 1.5, 2.  The
// tolerance is the engine's contract, kCellTolerance |B| (the closed forms
// are exact to round-off, ~1e-17 here).
void expect_step_cell(const Step& st, const Box<2>& cell, const DomainShape& d, double a_left,
                      double a_right) {
  const auto u = st.field();
  const double vol = (cell.hi[0] - cell.lo[0]) * (cell.hi[1] - cell.lo[1]);
  const double tol = kCellTolerance * vol;
  EXPECT_NEAR(clipped_volume<2>(cell, d), a_left + a_right, tol);
  EXPECT_NEAR(cell_integral_clipped<2>(u, cell, d, 0.0), st.ul * a_left + st.ur * a_right, tol)
      << cell.lo[0] << " " << cell.lo[1];
  for (double c : {0.3, st.ul, st.ur})
    for (double p : {1.0, 1.5, 2.0})
      EXPECT_NEAR(cell_deviation_clipped<2>(u, cell, d, 0.0, c, p),
                  std::pow(std::abs(c - st.ul), p) * a_left +
                      std::pow(std::abs(c - st.ur), p) * a_right,
                  tol)
          << cell.lo[0] << " " << cell.lo[1] << " c=" << c << " p=" << p;
}

// A cell that the quadrilateral's right edge (1, 0)–(0.9, 0.8) cuts, with the
// jump crossing that edge inside it: on the edge n·x = 0.8 + 0.5 y, so for
// y in [0.3, 0.4] the crossing is at n·x in [0.95, 1.0].
TEST(ClippedJump, StepCrossingAPolygonEdgeInsideTheCell) {
  const Box<2> cell{{0.9, 0.3}, {1.0, 0.4}};
  for (double pos : {0.955, 0.975, 0.99, 0.999}) {
    const Step st{{0.8, 0.6}, pos, 1.0, -0.5};
    const Poly in = clip_convex(box_poly(cell), kQuad);
    const double left = shoelace(clip_half_plane(in, [&](const P2& x) { return st.g(x); }));
    expect_step_cell(st, cell, quad_domain(), left, shoelace(in) - left);
  }
}

// A cell that the circle cuts, with the jump crossing the circle inside it:
// the circle of radius 0.5 about (0.5, 0.5) runs through [0.9, 1] × [0.2, 0.3]
// from (0.9, 0.2) to (0.958, 0.3), where n·x rises from 0.84 to 0.947.
TEST(ClippedJump, StepCrossingTheCircleInsideTheCell) {
  const Box<2> cell{{0.9, 0.2}, {1.0, 0.3}};
  for (double pos : {0.85, 0.9, 0.94}) {
    const Step st{{0.8, 0.6}, pos, 1.0, -0.5};
    const P2 c{0.5, 0.5};
    const double all = disc_polygon_area(box_poly(cell), c, 0.5);
    const double left = disc_polygon_area(
        clip_half_plane(box_poly(cell), [&](const P2& x) { return st.g(x); }), c, 0.5);
    expect_step_cell(st, cell, half_disc_domain(), left, all - left);
  }
}

// ∫|c − u| for u = n·x (smooth): the level line u = c plays the jump's part
// (|c − u| has its kink there) and crosses the boundary inside the cell as
// the jumps above do.  Closed form: c |below| − n·M(below) + n·M(above) −
// c |above|, with M the first moments of the two exactly clipped parts.
void expect_level_cell(const Box<2>& cell, const DomainShape& d, double c,
                       const std::array<double, 3>& below, const std::array<double, 3>& above) {
  const AffineField<2> u({0.8, 0.6}, {0.0, 0.0}, 0.0);
  const double vol = (cell.hi[0] - cell.lo[0]) * (cell.hi[1] - cell.lo[1]);
  const double nm_b = 0.8 * below[1] + 0.6 * below[2], nm_a = 0.8 * above[1] + 0.6 * above[2];
  EXPECT_NEAR(cell_deviation_clipped<2>(u, cell, d, 0.0, c, 1.0),
              c * below[0] - nm_b + nm_a - c * above[0], kCellTolerance * vol)
      << "c=" << c;
}

TEST(ClippedJump, LevelLineCrossingAPolygonEdgeInsideTheCell) {
  const Box<2> cell{{0.9, 0.3}, {1.0, 0.4}};  // as for the step
  const Poly in = clip_convex(box_poly(cell), kQuad);
  for (double c : {0.955, 0.975, 0.99, 0.999}) {
    auto g = [&](const P2& x) { return 0.8 * x[0] + 0.6 * x[1] - c; };
    expect_level_cell(cell, quad_domain(), c, polygon_moments(clip_half_plane(in, g)),
                      polygon_moments(clip_half_plane(in, [&](const P2& x) { return -g(x); })));
  }
}

TEST(ClippedJump, LevelLineCrossingTheCircleInsideTheCell) {
  const Box<2> cell{{0.9, 0.2}, {1.0, 0.3}};  // as for the step
  for (double c : {0.85, 0.9, 0.94}) {
    auto g = [&](const P2& x) { return 0.8 * x[0] + 0.6 * x[1] - c; };
    const P2 ctr{0.5, 0.5};
    expect_level_cell(
        cell, half_disc_domain(), c, disc_polygon_moments(clip_half_plane(box_poly(cell), g), ctr, 0.5),
        disc_polygon_moments(clip_half_plane(box_poly(cell), [&](const P2& x) { return -g(x); }), ctr,
                             0.5));
  }
}

// Every cell of a grid over the two domains, for jumps at several positions:
// crossings of the boundary at all angles, near corners and at vertices,
// and cells the boundary or the jump miss.
TEST(ClippedJump, StepOverAGridMatchesExactClipping) {
  const double h = 0.05;
  for (double pos : {0.4, 0.5, 0.6, 0.913}) {
    const Step st{{0.8, 0.6}, pos, 1.0, 0.0};
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        const Box<2> cell{{i * h, j * h}, {(i + 1) * h, (j + 1) * h}};
        const Poly b = box_poly(cell);
        auto below = [&](const Poly& p) {
          return clip_half_plane(p, [&](const P2& x) { return st.g(x); });
        };
        const Poly in = clip_convex(b, kQuad);
        const double ql = in.empty() ? 0.0 : shoelace(below(in));
        expect_step_cell(st, cell, quad_domain(), ql, (in.empty() ? 0.0 : shoelace(in)) - ql);
        const double dl = disc_polygon_area(below(b), {0.5, 0.5}, 0.5);
        expect_step_cell(st, cell, half_disc_domain(), dl,
                         disc_polygon_area(b, {0.5, 0.5}, 0.5) - dl);
      }
  }
}

}  // namespace
}  // namespace sphconv::reference
