// ∫|c − u|^p over cells where the level circle u = c of a Gaussian is tangent
// to the inner integration lines (arcs r = const of a polar cell, lines
// x = const of a box): the outer integrand has a square-root-type singularity
// there.  The oracle is independent of the engine: the crossings and the
// outer kinks (tangencies, crossings of the cell's sides) in closed form, a
// substitution r = r* ± s² at a tangency (which makes the outer integrand
// analytic in s for integer p) and composite Gauss–Legendre, no adaptivity
// and no root finding.  Its error is far below 1e-15 relative here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include "reference/catalogue.hpp"
#include "reference/polar.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

// Composite Gauss–Legendre (20 points) on m equal parts of [a, b].
double gl(const std::function<double(double)>& f, double a, double b, int m = 24) {
  double sum = 0.0;
  for (int k = 0; k < m; ++k) {
    const double lo = a + (b - a) * k / m, hi = a + (b - a) * (k + 1) / m;
    sum += boost::math::quadrature::gauss<double, 20>::integrate(f, lo, hi);
  }
  return sum;
}

// ∫_a^b F, split at `kinks`, with r = r* ± s² at the ends listed in `tangent`.
double outer(const std::function<double(double)>& F, double a, double b, std::vector<double> kinks,
             const std::vector<double>& tangent) {
  kinks.push_back(a);
  kinks.push_back(b);
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::remove_if(kinks.begin(), kinks.end(), [&](double v) { return !(v >= a && v <= b); }),
              kinks.end());
  auto is_t = [&](double v) {
    return std::any_of(tangent.begin(), tangent.end(), [&](double x) { return x == v; });
  };
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < kinks.size(); ++i) {
    const double lo = kinks[i], hi = kinks[i + 1], L = hi - lo;
    const bool tl = is_t(lo), th = is_t(hi);
    if (tl && th) {
      const double h = 0.5 * L;
      sum += gl([&](double s) { return F(lo + h * s * s) * 2 * h * s; }, 0, 1);
      sum += gl([&](double s) { return F(hi - h * s * s) * 2 * h * s; }, 0, 1);
    } else if (tl) {
      sum += gl([&](double s) { return F(lo + L * s * s) * 2 * L * s; }, 0, 1);
    } else if (th) {
      sum += gl([&](double s) { return F(hi - L * s * s) * 2 * L * s; }, 0, 1);
    } else {
      sum += gl(F, lo, hi);
    }
  }
  return sum;
}

// ∫ over a piecewise-smooth 1D integrand split at `at`.
double inner(const std::function<double(double)>& g, double a, double b, std::vector<double> at) {
  at.push_back(a);
  at.push_back(b);
  std::sort(at.begin(), at.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < at.size(); ++i)
    if (at[i] >= a && at[i + 1] <= b) sum += gl(g, at[i], at[i + 1], 8);
  return sum;
}

// u = exp(−|x − xc|²/w²), center at polar (d, φ) about the origin.
struct Gauss {
  double d, phi, w;
  double operator()(double r, double th) const {
    return std::exp(-(r * r + d * d - 2 * r * d * std::cos(th - phi)) / (w * w));
  }
};

double polar_oracle(const Gauss& G, const PolarCell& cell, double c, double p) {
  const double rho2 = -G.w * G.w * std::log(c), rho = std::sqrt(rho2);
  auto F = [&](double r) {
    std::vector<double> cuts;
    const double q = (r * r + G.d * G.d - rho2) / (2 * r * G.d);
    if (std::abs(q) < 1)
      for (double sg : {-1.0, 1.0})
        for (int k = -1; k <= 1; ++k) cuts.push_back(G.phi + sg * std::acos(q) + 2 * pi * k);
    return r * inner([&](double th) { return std::pow(std::abs(c - G(r, th)), p); }, cell.theta0,
                     cell.theta1, cuts);
  };
  std::vector<double> kinks{G.d - rho, G.d + rho};
  // The level circle on the rays: r² − 2 r d cos α + d² − ρ² = 0.
  for (double th : {cell.theta0, cell.theta1}) {
    const double ca = std::cos(th - G.phi), disc = G.d * G.d * ca * ca - (G.d * G.d - rho2);
    if (disc > 0)
      for (double sg : {-1.0, 1.0}) kinks.push_back(G.d * ca + sg * std::sqrt(disc));
  }
  return outer(F, cell.r0, cell.r1, kinks, {G.d - rho, G.d + rho});
}

std::unique_ptr<Field<2>> rotated_gaussian() {
  Problem pr;
  pr.flux = {"linear", {}};
  pr.velocity = {0.0, 0.0};
  pr.advection = {"rotation", {{"omega", 1.0}}};
  pr.initial = {"gaussian", {{"center", std::vector<double>{0.0, 0.5}}, {"width", 0.2}}};
  pr.domain = {"disc", {{"center", std::vector<double>{0, 0}}, {"radius", 1.0}}};
  return make_exact<2>({"rotation", {}}, pr);
}

// The two ring cells of an SPH error norm on a disc that failed to converge
// (the level circle u = u_k tangent to an arc inside the cell), p = 1 and 2.
TEST(LevelTangency, RotatedGaussianRingCells) {
  auto u = rotated_gaussian();
  const double t = 0.5;
  // The center (0, 0.5) rotated by ±ωt: the one where u = 1.
  Gauss G{0.5, 0.5 * pi + t, 0.2};
  if (std::abs((*u)({0.5 * std::cos(G.phi), 0.5 * std::sin(G.phi)}, t) - 1.0) > 1e-14)
    G.phi = 0.5 * pi - t;
  ASSERT_NEAR((*u)({0.5 * std::cos(G.phi), 0.5 * std::sin(G.phi)}, t), 1.0, 1e-14);
  struct Case {
    double r0, r1, th0, th1, c;
  };
  const Case cases[] = {
      {0.59999999999999998, 0.64000000000000001, 2.0222149969876497, 2.0869901032472331,
       0.69284695227969562},
      {0.71999999999999997, 0.76000000000000001, 2.0582848420071058, 2.11245023258624,
       0.2173141620490508}};
  for (const auto& k : cases)
    for (double p : {1.0, 2.0}) {
      const PolarCell cell{{0, 0}, k.r0, k.r1, k.th0, k.th1};
      const double v = cell_deviation_polar(*u, cell, t, k.c, p);
      const double e = polar_oracle(G, cell, k.c, p);
      EXPECT_NEAR(v, e, 1e-12 * std::max(std::abs(e), polar_area(cell)))
          << "r " << k.r0 << ".." << k.r1 << " c " << k.c << " p " << p;
    }
}

// A box with the level circle tangent to a line x = const inside it, and one
// with the tangency near a corner; p = 1 and 2.
TEST(LevelTangency, GaussianBoxCells) {
  const double xc = 0.3, yc = -0.1, w = 0.2;
  auto u = make_initial<2>({"gaussian", {{"center", std::vector<double>{xc, yc}}, {"width", w}}});
  for (double c : {0.5, 0.2173141620490508, 0.9})
    for (int layout = 0; layout < 3; ++layout)
      for (double p : {1.0, 2.0}) {
        const double rho2 = -w * w * std::log(c), rho = std::sqrt(rho2);
        Box<2> b;
        if (layout == 0) b = {{xc + rho - 0.03, yc - 0.05}, {xc + rho + 0.02, yc + 0.1}};
        if (layout == 1) b = {{xc - rho - 0.011, yc + 0.004}, {xc - rho + 0.037, yc + 0.05}};
        if (layout == 2) b = {{xc - 0.02, yc + rho - 0.01}, {xc + 0.03, yc + rho + 0.02}};
        auto F = [&](double x) {
          std::vector<double> cuts;
          const double q = rho2 - (x - xc) * (x - xc);
          if (q > 0) cuts = {yc - std::sqrt(q), yc + std::sqrt(q)};
          return inner(
              [&](double y) {
                return std::pow(std::abs(c - std::exp(-((x - xc) * (x - xc) + (y - yc) * (y - yc)) /
                                                      (w * w))),
                                p);
              },
              b.lo[1], b.hi[1], cuts);
        };
        std::vector<double> kinks{xc - rho, xc + rho};
        for (double y : {b.lo[1], b.hi[1]}) {
          const double q = rho2 - (y - yc) * (y - yc);
          if (q > 0) kinks.insert(kinks.end(), {xc - std::sqrt(q), xc + std::sqrt(q)});
        }
        const double e = outer(F, b.lo[0], b.hi[0], kinks, {xc - rho, xc + rho});
        const double area = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]);
        const double v = cell_deviation<2>(*u, b, 0.0, c, p);
        EXPECT_NEAR(v, e, 1e-12 * std::max(std::abs(e), area))
            << "c " << c << " layout " << layout << " p " << p;
      }
}

}  // namespace
}  // namespace sphconv::reference
