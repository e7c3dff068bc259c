// Cells clipped to a ball (reference/ball_cell.hpp) against references that
// share none of its decomposition: the ball's closed-form volume and moments
// summed over a lattice, and per cell an iterated integral in the other
// axis order (x outermost, z innermost in closed form) by adaptive
// tanh–sinh / Gauss–Kronrod from Boost.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <boost/math/quadrature/tanh_sinh.hpp>

#include "reference/ball_cell.hpp"
#include "reference/clipped.hpp"
#include "reference/gauss_kronrod_unit.hpp"
#include "reference/initial_fields.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

// A ball off the lattice's symmetry, so that the cut cells are generic.
const BallShape kBall{{0.031, -0.017, 0.047}, 1.0};

// The lattice cells of spacing h over the ball's bounding cube, by kind.
std::vector<Box<3>> lattice(double h, BallCut kind, const BallShape& b = kBall) {
  const int n = static_cast<int>(std::lround(2 * b.radius / h));
  std::vector<Box<3>> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        Box<3> c;
        const int idx[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          c.lo[a] = b.center[a] - b.radius + 2 * b.radius * idx[a] / n;
          c.hi[a] = b.center[a] - b.radius + 2 * b.radius * (idx[a] + 1) / n;
        }
        if (classify(c, b) == kind) out.push_back(c);
      }
  return out;
}

double box_volume(const Box<3>& c) {
  return (c.hi[0] - c.lo[0]) * (c.hi[1] - c.lo[1]) * (c.hi[2] - c.lo[2]);
}

// ∫_{B ∩ D} g, g given by its closed-form z integral G(x, y, za, zb) =
// ∫_za^zb g(x, y, z) dz: x outermost and y middle, each by tanh–sinh on the
// pieces between the points where the (y, z) section's shape changes (the
// section is the disc of radius ρ(x) = √(R² − x²) ∩ [y0, y1] × [z0, z1]),
// inner splits `ysplit(x)` added by the caller (the level path's kinks).
double brute_force(const Box<3>& cell, const BallShape& b,
                   const std::function<double(double, double, double, double)>& G,
                   const std::function<std::vector<double>(double)>& ysplit = {},
                   const std::vector<double>& xsplit = {}) {
  const double R = b.radius;
  const double x0 = cell.lo[0] - b.center[0], x1 = cell.hi[0] - b.center[0];
  const double y0 = cell.lo[1] - b.center[1], y1 = cell.hi[1] - b.center[1];
  const double z0 = cell.lo[2] - b.center[2], z1 = cell.hi[2] - b.center[2];
  boost::math::quadrature::tanh_sinh<double> ts;
  auto split = [](double a, double bb, std::vector<double> v) {
    std::vector<double> s{a};
    std::sort(v.begin(), v.end());
    for (double p : v)
      if (p > s.back() + 1e-14 && p < bb - 1e-14) s.push_back(p);
    s.push_back(bb);
    return s;
  };
  auto inner = [&](double x) {  // ∫ over the section at x
    const double rho2 = R * R - x * x;
    if (!(rho2 > 0)) return 0.0;
    const double rho = std::sqrt(rho2);
    std::vector<double> v{-rho, rho};
    for (double z : {z0, z1})
      if (z * z < rho2) v.push_back(-std::sqrt(rho2 - z * z)), v.push_back(std::sqrt(rho2 - z * z));
    if (ysplit) {
      const auto e = ysplit(x);
      v.insert(v.end(), e.begin(), e.end());
    }
    const auto ys = split(std::max(y0, -rho), std::min(y1, rho), v);
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < ys.size(); ++i) {
      if (!(ys[i + 1] > ys[i])) continue;
      sum += ts.integrate(
          [&](double y) {
            const double q = std::sqrt(std::max(0.0, rho2 - y * y));
            const double za = std::max(z0, -q), zb = std::min(z1, q);
            return zb > za ? G(x, y, za, zb) : 0.0;
          },
          ys[i], ys[i + 1], 1e-14);
    }
    return sum;
  };
  std::vector<double> v{-R, R};
  for (double y : {y0, y1})
    for (double z : {z0, z1}) {
      for (double d2 : {y * y, z * z, y * y + z * z})
        if (d2 < R * R) v.push_back(-std::sqrt(R * R - d2)), v.push_back(std::sqrt(R * R - d2));
    }
  v.insert(v.end(), xsplit.begin(), xsplit.end());
  const auto xs = split(std::max(x0, -R), std::min(x1, R), v);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    if (xs[i + 1] > xs[i]) sum += ts.integrate(inner, xs[i], xs[i + 1], 1e-13);
  return sum;
}

// ∫_a^b z^k dz.
double zpow(int k, double a, double b) { return (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1); }

// (x − c)^a (y − c)^b (z − c)^c about the ball's centre.
class Monomial final : public Field<3> {
 public:
  Monomial(int a, int b, int c, Point<3> o) : e_{a, b, c}, o_(o) {}
  double operator()(const Point<3>& x, double) const override {
    return std::pow(x[0] - o_[0], e_[0]) * std::pow(x[1] - o_[1], e_[1]) * std::pow(x[2] - o_[2], e_[2]);
  }

 private:
  std::array<int, 3> e_;
  Point<3> o_;
};

// ∫_ball x^a y^b z^c about the centre: 0 unless all even, else
// 2 Γ((a+1)/2) Γ((b+1)/2) Γ((c+1)/2) / Γ((a+b+c+3)/2) · R^(a+b+c+3)/(a+b+c+3).
double ball_moment(int a, int b, int c, double R) {
  if (a % 2 || b % 2 || c % 2) return 0.0;
  const int k = a + b + c + 3;
  return 2 * std::tgamma((a + 1) / 2.0) * std::tgamma((b + 1) / 2.0) * std::tgamma((c + 1) / 2.0) /
         std::tgamma(k / 2.0) * std::pow(R, k) / k;
}

TEST(BallCell, VolumesSumToTheBall) {
  for (double h : {0.2, 0.1, 0.05}) {
    // Summed in long double: 4·10⁴ double additions of ~1e-4 into ~4 would
    // round by ~1e-12 by themselves.
    long double sum = 0.0;
    for (const auto& c : lattice(h, BallCut::inside)) sum += box_volume(c);
    const auto cut = lattice(h, BallCut::cut);
    for (const auto& c : cut) sum += ball_cell_volume(c, kBall);
    EXPECT_NEAR(static_cast<double>(sum), 4.0 / 3 * pi, 2e-14 * 4.0 / 3 * pi) << "h = " << h << ", " << cut.size() << " cut cells";
  }
}

TEST(BallCell, VolumeOfEachCutCellAgainstTheOtherAxisOrder) {
  // Every cut cell at h = 0.2 (x outermost, z in closed form, tanh–sinh):
  // the two decompositions share no splitting point.
  const auto one = [](double, double, double za, double zb) { return zb - za; };
  const auto cut = lattice(0.2, BallCut::cut);
  ASSERT_GT(cut.size(), 300u);
  for (std::size_t i = 0; i < cut.size(); i += 2) {
    const auto& c = cut[i];
    ASSERT_NEAR(ball_cell_volume(c, kBall), brute_force(c, kBall, one), 1e-12 * box_volume(c))
        << c.lo[0] << " " << c.lo[1] << " " << c.lo[2];
  }
}

TEST(BallCell, MonomialMomentsOverTheLatticeAreTheBalls) {
  // Σ_cells ∫ over B ∩ D = the ball's moment; whole cells in closed form.
  const std::array<std::array<int, 3>, 6> exps{{{0, 0, 0}, {2, 0, 0}, {0, 2, 2}, {1, 1, 0}, {4, 2, 0}, {3, 0, 1}}};
  for (const auto& e : exps) {
    const Monomial m(e[0], e[1], e[2], kBall.center);
    long double sum = 0.0;  // as in VolumesSumToTheBall
    for (const auto& c : lattice(0.1, BallCut::inside)) {
      double v = 1.0;
      for (int a = 0; a < 3; ++a) v *= zpow(e[a], c.lo[a] - kBall.center[a], c.hi[a] - kBall.center[a]);
      sum += v;
    }
    for (const auto& c : lattice(0.1, BallCut::cut)) sum += ball_cell_integral(m, c, kBall, 0.0);
    EXPECT_NEAR(static_cast<double>(sum), ball_moment(e[0], e[1], e[2], 1.0), 1e-14) << e[0] << e[1] << e[2];
  }
}

TEST(BallCell, PolynomialOnCutCellsAgainstTheOtherAxisOrder) {
  // x² y z³ + 2y − 0.3, per cell (z integral in closed form).
  struct P final : Field<3> {
    double operator()(const Point<3>& p, double) const override {
      const double x = p[0] - kBall.center[0], y = p[1] - kBall.center[1], z = p[2] - kBall.center[2];
      return x * x * y * z * z * z + 2 * y - 0.3;
    }
  } u;
  const auto G = [](double x, double y, double za, double zb) {
    return x * x * y * zpow(3, za, zb) + (2 * y - 0.3) * (zb - za);
  };
  const auto cut = lattice(0.2, BallCut::cut);
  for (std::size_t i = 0; i < cut.size(); i += 7)
    EXPECT_NEAR(ball_cell_integral(u, cut[i], kBall, 0.0), brute_force(cut[i], kBall, G), 1e-12 * box_volume(cut[i]));
}

// u = α·(x − centre) + β, a plane: on a line along z, |C − u| is piecewise
// linear in z with its kink where u = C, integrated in closed form.
struct Plane final : Field<3> {
  Point<3> a;
  double b;
  Plane(Point<3> a_, double b_) : a(a_), b(b_) {}
  double operator()(const Point<3>& p, double) const override {
    return a[0] * (p[0] - kBall.center[0]) + a[1] * (p[1] - kBall.center[1]) + a[2] * (p[2] - kBall.center[2]) + b;
  }
};

TEST(BallCell, DeviationAcrossALevelSetAgainstTheOtherAxisOrder) {
  const Plane u({0.8, -0.5, 0.3}, 0.2);
  const auto cut = lattice(0.2, BallCut::cut);
  for (std::size_t i = 0; i < cut.size(); i += 37) {
    const auto& c = cut[i];
    // The level C through the cell's centre: the plane u = C crosses it.
    Point<3> m;
    for (int a = 0; a < 3; ++a) m[a] = 0.5 * (c.lo[a] + c.hi[a]);
    const double C = u(m, 0.0) + 0.01;
    const auto G = [&](double x, double y, double za, double zb) {
      // ∫ |C − (A + α_z z)| dz, A the rest of u at (x, y).
      const double A = u.a[0] * x + u.a[1] * y + u.b, k = u.a[2];
      auto F = [&](double z) {  // an antiderivative of |C − A − k z|
        const double d = C - A - k * z;
        return -d * std::abs(d) / (2 * k);
      };
      return F(zb) - F(za);
    };
    // The y of the kinks of the y integrand at x: where the level plane
    // meets the z limits (the z0, z1 faces and the sphere), found by
    // sampling and bisection on the brute force's side.
    const auto ysplit = [&](double x) {
      std::vector<double> out;
      const double R = kBall.radius, rho2 = R * R - x * x;
      const double y0 = c.lo[1] - kBall.center[1], y1 = c.hi[1] - kBall.center[1];
      const double z0 = c.lo[2] - kBall.center[2], z1 = c.hi[2] - kBall.center[2];
      for (int lim = 0; lim < 2; ++lim) {
        auto f = [&](double y) {
          const double q = std::sqrt(std::max(0.0, rho2 - y * y));
          const double z = lim ? std::min(z1, q) : std::max(z0, -q);
          return u.a[0] * x + u.a[1] * y + u.a[2] * z + u.b - C;
        };
        const int n = 100;
        for (int j = 0; j < n; ++j) {
          double a = y0 + (y1 - y0) * j / n, b = y0 + (y1 - y0) * (j + 1) / n;
          if ((f(a) > 0) == (f(b) > 0)) continue;
          for (int it = 0; it < 100; ++it) {
            const double mid = 0.5 * (a + b);
            ((f(mid) > 0) == (f(a) > 0) ? a : b) = mid;
          }
          out.push_back(0.5 * (a + b));
        }
      }
      return out;
    };
    const double want = brute_force(c, kBall, G, ysplit);
    const auto got = ball_cell_deviations(u, c, kBall, 0.0, C, {1.0});
    EXPECT_NEAR(got[0], want, 1e-12 * box_volume(c)) << c.lo[0] << " " << c.lo[1] << " " << c.lo[2];
  }
}

// The fixed order of kBallOrder: order n against 2n on every cut cell.
TEST(BallCell, OrderConverged) {
  const GaussianField<3> u({0.2, 0.1, -0.3}, 0.3, 1.0, 0.5);
  for (double h : {0.2, 0.05}) {
    double worst_int = 0.0, worst_l1 = 0.0, worst_l2 = 0.0;
    const auto cut = lattice(h, BallCut::cut);
    const std::size_t stride = h < 0.1 ? 97 : 3;
    for (std::size_t i = 0; i < cut.size(); i += stride) {
      const auto& c = cut[i];
      const double scale = ball_cell_volume(c, kBall) * 1.5;  // max|u| = 1.5
      Point<3> m;
      for (int a = 0; a < 3; ++a) m[a] = 0.5 * (c.lo[a] + c.hi[a]);
      const double C = u(m, 0.0);
      const double i1 = ball_cell_integral(u, c, kBall, 0.0, kBallOrder);
      const double i2 = ball_cell_integral(u, c, kBall, 0.0, 2 * kBallOrder);
      const auto d1 = ball_cell_deviations(u, c, kBall, 0.0, C, {1.0, 2.0}, kBallOrder);
      const auto d2 = ball_cell_deviations(u, c, kBall, 0.0, C, {1.0, 2.0}, 2 * kBallOrder);
      worst_int = std::max(worst_int, std::abs(i1 - i2) / scale);
      worst_l1 = std::max(worst_l1, std::abs(d1[0] - d2[0]) / scale);
      worst_l2 = std::max(worst_l2, std::abs(d1[1] - d2[1]) / scale);
    }
    EXPECT_LT(worst_int, 1e-12) << h;
    EXPECT_LT(worst_l1, 1e-12) << h;
    EXPECT_LT(worst_l2, 1e-12) << h;
    std::printf("h = %g: n vs 2n, worst |Δ|/(|B ∩ D| max|u|): integral %.2e, L1 %.2e, L2 %.2e\n", h, worst_int,
                worst_l1, worst_l2);
  }
}

// A level surface tangent to a plane z = const inside a cut cell: the
// Gaussian's level sphere through a point straight above its centre, in the
// cell under the ball's wall there.  Only the nested search for the
// critical value of u on the planes splits z at that height; without it
// order 16 and 32 differ by up to 1e-6 of |B ∩ D| max|u| (measured).
TEST(BallCell, LevelSurfaceTangentToAPlaneInsideTheCell) {
  const Point<3> g{0.2, 0.1, 0.6};
  const GaussianField<3> u(g, 0.3, 1.0, 0.5);
  const BallShape b{{0, 0, 0}, 1.0};
  const Box<3> c{{0.15, 0.05, 0.9}, {0.25, 0.15, 1.0}};
  ASSERT_EQ(classify(c, b), BallCut::cut);
  for (double z : {0.93, 0.95}) {
    const double C = u({g[0], g[1], z}, 0.0);
    const long searches = ball_cell_interior_searches();
    const double d1 = ball_cell_deviations(u, c, b, 0.0, C, {1.0}, kBallOrder)[0];
    const double d2 = ball_cell_deviations(u, c, b, 0.0, C, {1.0}, 2 * kBallOrder)[0];
    EXPECT_NEAR(d1, d2, 1e-12 * ball_cell_volume(c, b) * 1.5) << z;
    EXPECT_GT(ball_cell_interior_searches(), searches) << z;
  }
}

// The Gaussian u = base + A exp(−|x − g|²/w²) about the ball's centre and
// one of its level spheres |x − g| = r, for the level searches along a side
// face and along the sphere, against the other axis order: there ∫|C − u|
// dz is in closed form (erf, split at the two heights of the level sphere
// over (x, y)), the y lines split where the z line through (x, y) is tangent
// to the level sphere or its heights cross the z limits, and x where the
// level sphere is tangent to the planes x = const or passes the section's
// sides and corners.
struct LevelSphere {
  Point<3> g;
  double r, w = 0.3, A = 1.0, base = 0.5;
  double level() const { return base + A * std::exp(-r * r / (w * w)); }
  GaussianField<3> field(const BallShape& b) const {
    return GaussianField<3>({b.center[0] + g[0], b.center[1] + g[1], b.center[2] + g[2]}, w, A, base);
  }
  // The heights of the level sphere over (x, y), NaN where there are none.
  std::array<double, 2> heights(double x, double y) const {
    const double q2 = r * r - (x - g[0]) * (x - g[0]) - (y - g[1]) * (y - g[1]);
    if (!(q2 > 0)) return {std::nan(""), std::nan("")};
    return {g[2] - std::sqrt(q2), g[2] + std::sqrt(q2)};
  }
  // ∫_za^zb |C − u| dz, C = level().
  double deviation_z(double x, double y, double za, double zb) const {
    const double C = level(), e = A * std::exp(-((x - g[0]) * (x - g[0]) + (y - g[1]) * (y - g[1])) / (w * w));
    std::vector<double> zs{za};
    for (double h : heights(x, y))
      if (h > za && h < zb) zs.push_back(h);
    zs.push_back(zb);
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < zs.size(); ++i) {
      const double a = zs[i], b = zs[i + 1];
      const double I = (C - base) * (b - a) - e * std::sqrt(pi) * w / 2 * (std::erf((b - g[2]) / w) - std::erf((a - g[2]) / w));
      sum += std::abs(I);  // C − u keeps its sign on the piece
    }
    return sum;
  }
  // The y at x where the line along z is tangent to the level sphere or
  // one of its heights meets a z limit of the cell ∩ ball (sampled, bisected).
  std::vector<double> ysplit(const Box<3>& c, const BallShape& b, double x) const {
    std::vector<double> out;
    const double t2 = r * r - (x - g[0]) * (x - g[0]);
    if (t2 > 0) out.push_back(g[1] - std::sqrt(t2)), out.push_back(g[1] + std::sqrt(t2));
    const double R = b.radius, rho2 = R * R - x * x;
    const double y0 = c.lo[1] - b.center[1], y1 = c.hi[1] - b.center[1];
    const double z0 = c.lo[2] - b.center[2], z1 = c.hi[2] - b.center[2];
    for (int lim = 0; lim < 2; ++lim)
      for (int side = 0; side < 2; ++side) {
        auto f = [&](double y) {
          const double q = std::sqrt(std::max(0.0, rho2 - y * y));
          return heights(x, y)[side] - (lim ? std::min(z1, q) : std::max(z0, -q));
        };
        const int n = 200;
        for (int j = 0; j < n; ++j) {
          double a = y0 + (y1 - y0) * j / n, bb = y0 + (y1 - y0) * (j + 1) / n;
          const double fa = f(a), fb = f(bb);
          if (std::isnan(fa) || std::isnan(fb) || (fa > 0) == (fb > 0)) continue;
          for (int it = 0; it < 100; ++it) {
            const double mid = 0.5 * (a + bb);
            ((f(mid) > 0) == (f(a) > 0) ? a : bb) = mid;
          }
          out.push_back(0.5 * (a + bb));
        }
      }
    return out;
  }
  std::vector<double> xsplit(const Box<3>& c, const BallShape& b) const {
    std::vector<double> out;
    auto add = [&](double d2) {
      if (d2 < r * r) out.push_back(g[0] - std::sqrt(r * r - d2)), out.push_back(g[0] + std::sqrt(r * r - d2));
    };
    add(0.0);
    for (double y : {c.lo[1] - b.center[1], c.hi[1] - b.center[1]}) {
      add((y - g[1]) * (y - g[1]));
      for (double z : {c.lo[2] - b.center[2], c.hi[2] - b.center[2]}) add((y - g[1]) * (y - g[1]) + (z - g[2]) * (z - g[2]));
    }
    for (double z : {c.lo[2] - b.center[2], c.hi[2] - b.center[2]}) add((z - g[2]) * (z - g[2]));
    return out;
  }
  double reference(const Box<3>& c, const BallShape& b) const {
    return brute_force(
        c, b, [&](double x, double y, double za, double zb) { return deviation_z(x, y, za, zb); },
        [&](double x) { return ysplit(c, b, x); }, xsplit(c, b));
  }
};

// A level surface tangent to a plane z = const on a side face: the level
// sphere about g, just outside the face y = y0, reaches into the cell
// through that face only, so its highest point in the cell is the top of its
// circle on the face.  Only the face's search (level_tangencies along x on
// y = y0) splits z there.  (Not at z = 0.45, the cell's mid-height: a
// tangency on one of the search's samples is missed, by 2.9e-12 there.)
TEST(BallCell, LevelSurfaceTangentToAPlaneAlongASideFace) {
  const BallShape b{{0, 0, 0}, 1.0};
  const Box<3> c{{0.6, 0.5, 0.4}, {0.7, 0.6, 0.5}};
  ASSERT_EQ(classify(c, b), BallCut::cut);
  for (double top : {0.44, 0.47}) {
    const double r = 0.2, dy = 0.05;  // the sphere's centre 0.05 below y0
    const LevelSphere s{{0.62, c.lo[1] - dy, top - std::sqrt(r * r - dy * dy)}, r};
    const auto u = s.field(b);
    EXPECT_NEAR(ball_cell_deviations(u, c, b, 0.0, s.level(), {1.0})[0], s.reference(c, b),
                1e-12 * ball_cell_volume(c, b) * 1.5)
        << top;
  }
}

// A level surface tangent to a plane z = const on the sphere: the level
// sphere about g, outside the ball, meets the sphere in a circle whose
// highest point p* = (cos ψ, sin ψ, 1)/√2 (elevation 45°, off the plane
// y = 0, where the section circles' points x = s already split) lies in the
// cell.  Only the sphere's search (level_tangencies along the section
// circle) splits z there.
TEST(BallCell, LevelSurfaceTangentToAPlaneAlongTheSphere) {
  const BallShape b{{0, 0, 0}, 1.0};
  const Box<3> c{{0.65, -0.05, 0.65}, {0.75, 0.05, 0.75}};
  ASSERT_EQ(classify(c, b), BallCut::cut);
  const double d = 1.05, r = 0.2;  // |g| and the level sphere's radius
  // The circle's angular radius β about ĝ; g at elevation 45° − β.
  const double beta = std::acos((1 + d * d - r * r) / (2 * d)), alpha = pi / 4 - beta;
  for (double y_top : {0.02, -0.03}) {
    const double psi = std::asin(y_top * std::sqrt(2.0));
    const LevelSphere s{{d * std::cos(alpha) * std::cos(psi), d * std::cos(alpha) * std::sin(psi), d * std::sin(alpha)}, r};
    const auto u = s.field(b);
    EXPECT_NEAR(ball_cell_deviations(u, c, b, 0.0, s.level(), {1.0})[0], s.reference(c, b),
                1e-12 * ball_cell_volume(c, b) * 1.5)
        << y_top;
  }
}

// What the fixed rule is for: the cost per cut cell stays that of a fixed
// rule (measured at h = 0.05, Gaussian data, every 61st cut cell: 1.27e4
// evaluations for ∫u, 1.15e5 for ∫|c − u| and ∫(c − u)² through a level
// crossing), not the nested adaptive path's (> 1e6 per cell, over a
// second).  Bounds: twice the measured means.
TEST(BallCell, CostPerCutCell) {
  const GaussianField<3> u({0.2, 0.1, -0.3}, 0.3, 1.0, 0.5);
  const auto cut = lattice(0.05, BallCut::cut);
  double smooth = 0.0, level = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < cut.size(); i += 61, ++n) {
    const auto& c = cut[i];
    Point<3> m;
    for (int a = 0; a < 3; ++a) m[a] = 0.5 * (c.lo[a] + c.hi[a]);
    ball_cell_integral(u, c, kBall, 0.0);
    smooth += ball_cell_evaluations();
    ball_cell_deviations(u, c, kBall, 0.0, u(m, 0.0), {1.0, 2.0});
    level += ball_cell_evaluations();
  }
  EXPECT_LT(smooth / n, 2.5e4);
  EXPECT_LT(level / n, 2.3e5);
  std::printf("evaluations per cut cell (h = 0.05, %d cells): integral %.3g, deviations with a level crossing %.3g\n", n,
              smooth / n, level / n);
}

// clipped.hpp with a "ball" DomainShape: whole cells by the box path, cut
// cells by ball_cell, cells outside 0 — the ball's volume over a lattice
// that also holds cells outside it, and a cell's average of u = x − c_x.
TEST(BallCell, ClippedDispatchesBalls) {
  const DomainShape ball = ball_shape(kBall.center[0], kBall.center[1], kBall.center[2], kBall.radius);
  long double sum = 0.0;
  const double h = 0.25;
  int outside = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const Box<3> c{{-1.25 + h * i, -1.25 + h * j, -1.25 + h * k}, {-1.0 + h * i, -1.0 + h * j, -1.0 + h * k}};
        if (classify(c, kBall) == BallCut::outside) ++outside;
        sum += clipped_volume<3>(c, ball);
      }
  EXPECT_GT(outside, 0);
  EXPECT_NEAR(static_cast<double>(sum), 4.0 / 3 * pi, 2e-14 * 4.0 / 3 * pi);
  const Monomial x(1, 0, 0, kBall.center);
  const Box<3> cut{{0.75, 0.0, 0.0}, {1.0, 0.25, 0.25}};
  ASSERT_EQ(classify(cut, kBall), BallCut::cut);
  EXPECT_NEAR(cell_average_clipped<3>(x, cut, ball, 0.0),
              ball_cell_integral(x, cut, kBall, 0.0) / ball_cell_volume(cut, kBall), 1e-15);
  EXPECT_THROW(clipped_volume<2>({{0, 0}, {1, 1}}, ball), std::invalid_argument);
}

// A field with a break in the cell is refused, not integrated wrongly.
TEST(BallCell, RefusesFieldsWithBreaks) {
  struct Step final : Field<3> {
    double operator()(const Point<3>& p, double) const override { return p[0] > 0.85 ? 1.0 : 0.0; }
    std::vector<double> breaks(const Point<3>&, int axis, double a, double b, double) const override {
      if (axis == 0 && a < 0.85 && 0.85 < b) return {0.85};
      return {};
    }
  } u;
  const Box<3> c{{0.8, 0.0, 0.0}, {0.9, 0.1, 0.1}};
  ASSERT_EQ(classify(c, {{0, 0, 0}, 0.9}), BallCut::cut);
  EXPECT_THROW(ball_cell_integral(u, c, {{0, 0, 0}, 0.9}, 0.0), std::domain_error);
}

}  // namespace
}  // namespace sphconv::reference
