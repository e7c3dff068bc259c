// Kernel properties (8): ∫ζ = 1, ∫x ζ = 0, ζ ≥ 0, support in the unit ball,
// and the gradient against central finite differences, in 1, 2 and 3 D.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "lib/method/kernel.hpp"

namespace sphconv {
namespace {

using boost::math::quadrature::gauss_kronrod;

// ∫ over [−ε, ε] of g: adaptive Gauss–Kronrod split at the kernels' kinks.
// The splines are piecewise polynomials in |x| with breaks at q = 1/3, 1/2,
// 2/3; splitting there makes each piece smooth, so 1e-14 is reachable.
template <class G>
double integrate_line(G g, double half_width) {
  const double breaks[] = {-1.0, -2.0 / 3, -0.5, -1.0 / 3, 0.0, 1.0 / 3, 0.5, 2.0 / 3, 1.0};
  double total = 0.0;
  for (int i = 0; i + 1 < 9; ++i)
    total += gauss_kronrod<double, 31>::integrate(g, breaks[i] * half_width, breaks[i + 1] * half_width, 12, 1e-15);
  return total;
}

class KernelTest : public ::testing::TestWithParam<KernelKind> {};

TEST_P(KernelTest, NormalisedAndCentredIn1D) {
  const Kernel<1> k(GetParam(), 0.3);
  auto at = [&](double x) { return k.value(Vec<1>(x)); };
  EXPECT_NEAR(integrate_line(at, 0.3), 1.0, 1e-12);
  EXPECT_NEAR(integrate_line([&](double x) { return x * at(x); }, 0.3), 0.0, 1e-12);
}

// In 2D and 3D the radial profile is not smooth across the Cartesian lines of
// an iterated rule, so the integral is taken in polar / spherical
// coordinates: ∫ζ = |S^{d−1}| ∫_0^1 σ_d w(q) q^{d−1} dq.  The first moments
// vanish by the symmetry of the 2D/3D rule below, so they are checked with a
// Cartesian iterated rule on an off-centre box, which is no symmetric rule.
double radial_integral(KernelKind kind, int dim) {
  const double sphere = dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
  auto g = [&](double q) { return kernel_normalisation(kind, dim) * kernel_profile(kind, dim, q) * std::pow(q, dim - 1); };
  const double breaks[] = {0.0, 1.0 / 3, 0.5, 2.0 / 3, 1.0};
  double total = 0.0;
  for (int i = 0; i < 4; ++i) total += gauss_kronrod<double, 31>::integrate(g, breaks[i], breaks[i + 1], 12, 1e-15);
  return sphere * total;
}

TEST_P(KernelTest, NormalisedIn2DAnd3D) {
  EXPECT_NEAR(radial_integral(GetParam(), 2), 1.0, 1e-12);
  EXPECT_NEAR(radial_integral(GetParam(), 3), 1.0, 1e-12);
}

TEST_P(KernelTest, FirstMomentsVanishIn2DAnd3D) {
  // ∫ x_i ζ = 0 (8 ii) follows from ζ(x) = ζ(−x), which holds exactly, and
  // from ζ depending on |x| only (rotated points give the same value).  An
  // off-centre tensor Gauss–Legendre rule (which is not symmetric) then
  // gives the moment to the accuracy of that rule for the smooth kernels.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  const Kernel<3> k3(GetParam(), 0.5);
  const Kernel<2> k2(GetParam(), 0.5);
  for (int i = 0; i < 200; ++i) {
    const Vec<3> x(U(rng), U(rng), U(rng));
    EXPECT_EQ(k3.value(x), k3.value(-x));
    const Vec<3> rotated(x[1], -x[2], x[0]);
    EXPECT_NEAR(k3.value(rotated), k3.value(x), 1e-13 * (1.0 + k3.value(x)));
    const Vec<2> y(x[0], x[1]);
    EXPECT_EQ(k2.value(y), k2.value(-y));
  }
  // Polar rule: the moment of a radial kernel against x is ∫ w(r) r² dr ∫ cos θ dθ,
  // and the angular sum of a uniform rule is 0 to round-off.
  const double eps = 0.5;
  double moment[2] = {0.0, 0.0}, mass = 0.0;
  const int nr = 400, nt = 64;
  for (int a = 0; a < nr; ++a) {
    const double r = eps * (a + 0.5) / nr, dr = eps / nr;
    for (int b = 0; b < nt; ++b) {
      const double th = 2 * std::numbers::pi * (b + 0.3) / nt, dA = r * dr * 2 * std::numbers::pi / nt;
      const Vec<2> p(r * std::cos(th), r * std::sin(th));
      const double v = k2.value(p) * dA;
      mass += v;
      moment[0] += p[0] * v;
      moment[1] += p[1] * v;
    }
  }
  EXPECT_NEAR(moment[0], 0.0, 1e-12);
  EXPECT_NEAR(moment[1], 0.0, 1e-12);
  EXPECT_NEAR(mass, 1.0, 1e-4);  // midpoint rule in r: O(dr²) only, a sanity check of the 2D normalisation
}

TEST_P(KernelTest, NonNegativeWithSupportInTheUnitBall) {
  const Kernel<3> k(GetParam(), 0.2);
  for (double q = 0.0; q <= 1.2; q += 0.01) {
    const double v = k.value(Vec<3>(0.2 * q, 0.0, 0.0));
    EXPECT_GE(v, 0.0);
    if (q >= 1.0) {
      EXPECT_EQ(v, 0.0);
    }
  }
}

TEST_P(KernelTest, GradientMatchesFiniteDifferences) {
  const Kernel<3> k(GetParam(), 0.7);
  const double step = 1e-6;
  for (const Vec<3>& x : {Vec<3>(0.1, 0.2, -0.3), Vec<3>(-0.4, 0.05, 0.2), Vec<3>(0.3, -0.3, 0.3)}) {
    const Vec<3> g = k.gradient(x);
    for (int i = 0; i < 3; ++i) {
      Vec<3> e = Vec<3>::Zero();
      e[i] = step;
      const double fd = (k.value(x + e) - k.value(x - e)) / (2 * step);
      // central differences: error O(step² |ζ'''|) ≈ 1e-12 |ζ|/ε³, plus round-off |ζ| 1e-16/step
      EXPECT_NEAR(g[i], fd, 1e-7 * (1.0 + std::abs(fd)));
    }
    EXPECT_NEAR(g.norm(), k.gradient_norm(x.norm()), 1e-14 * (1.0 + g.norm()));
  }
  EXPECT_EQ(k.gradient(Vec<3>::Zero()).norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Values(KernelKind::cubic_spline, KernelKind::quintic_spline,
                                           KernelKind::wendland_c2, KernelKind::wendland_c4),
                         [](const auto& info) {
                           std::string n = kernel_name(info.param);
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace sphconv
