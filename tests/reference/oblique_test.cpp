// The 30° oblique plane-wave Riemann problem on a box: the box integral by
// the iterated cell quadrature equals an independent one-dimensional
// integral ∫ u(ξ) ℓ(ξ) dξ over level lines ξ = n·x, ℓ(ξ) the length of the
// box's chord (a piecewise-linear function with kinks at the corners'
// projections), and values equal the 1D Riemann solution with flux n·V f.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Oblique30, BoxIntegralEqualsLevelLineIntegral) {
  const double c = std::cos(pi / 6), s = std::sin(pi / 6), t = 0.3, x0 = 0.4;
  for (auto [ul, ur] : {std::pair{1.0, 0.0}, {0.0, 1.0}, {-0.5, 1.0}}) {
    Problem p;
    p.flux = {"burgers", {}};
    p.velocity = {1.0, 1.0};
    p.initial = {"riemann", {{"u_left", ul}, {"u_right", ur}, {"position", x0},
                             {"normal", std::vector<double>{c, s}}}};
    auto u = make_exact<2>({"riemann", {}}, p);
    const double box = cell_integral<2>(*u, {{0, 0}, {1, 1}}, t);
    // ℓ(ξ) for the unit square and n = (c, s), s < c: the length of the chord
    // {n·x = ξ} (|∇ξ| = 1, so dA = ℓ dξ): ξ/(cs) on [0, s], 1/c on [s, c],
    // (c + s − ξ)/(cs) on [c, c + s]; ∫ ℓ = 1.
    auto ell = [&](double xi) {
      if (xi <= 0 || xi >= c + s) return 0.0;
      if (xi < s) return xi / (c * s);
      if (xi < c) return 1.0 / c;
      return (c + s - xi) / (c * s);
    };
    // u along ξ: the 1D solution with flux (c + s) u²/2 (independently: fan
    // u = (ξ − x0)/((c + s) t) clamped, or a shock at speed (c + s)(ul + ur)/2).
    const double nv = c + s;
    auto u1 = [&](double xi) {
      const double z = (xi - x0) / (nv * t);
      if (ul < ur) return std::clamp(z, ul, ur);
      return z < 0.5 * (ul + ur) ? ul : ur;
    };
    std::vector<double> pts = {0.0, s, c, c + s, x0 + nv * t * std::min(ul, ur),
                               x0 + nv * t * std::max(ul, ur), x0 + nv * t * 0.5 * (ul + ur)};
    std::sort(pts.begin(), pts.end());
    double line = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const double a = std::max(0.0, pts[i]), b = std::min(c + s, pts[i + 1]);
      if (b > a)
        line += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
            [&](double xi) { return u1(xi) * ell(xi); }, a, b, 10, 1e-15);
    }
    EXPECT_NEAR(box, line, 1e-13) << ul << "|" << ur;
  }
}

}  // namespace
}  // namespace sphconv::reference
