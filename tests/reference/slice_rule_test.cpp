// 3D cells: the adaptive path with its sections x_0 = const taken by the 2D
// fixed rule (what cell_integral and cell_deviations do in 3D) against the
// nested Gauss–Kronrod on every axis (cell_*_adaptive), on smooth cells and
// on cells a flat jump crosses (where the sections fall back), with levels c
// inside the cell's range so that |c − u| has its kinks; and what it saves,
// counted in field evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference/quadrature.hpp"
#include "tests/reference/counting_field.hpp"

namespace sphconv::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// A smooth field of the size and frequency of the 3D manufactured problem,
// plus (jump != 0) a jump across the plane z = 0.43.
class Wave3 final : public Field<3> {
 public:
  explicit Wave3(double jump) : jump_(jump) {}
  double operator()(const Point<3>& x, double t) const override {
    const double smooth = 0.5 + 0.25 * std::sin(2 * kPi * (x[0] - 0.3 * t)) * std::cos(kPi * x[1]) * std::cos(kPi * x[2]);
    return smooth + (x[2] > kJumpAt ? jump_ : 0.0);
  }
  std::vector<double> breaks(const Point<3>&, int axis, double a, double b, double) const override {
    if (jump_ != 0.0 && axis == 2 && a < kJumpAt && kJumpAt < b) return {kJumpAt};
    return {};
  }
  static constexpr double kJumpAt = 0.43;

 private:
  double jump_;
};

double volume(const Box<3>& b) { return (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]); }

TEST(SliceRule, ThreeDCellsAgreeWithTheNestedAdaptivePath) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(0.0, 0.9), size(0.04, 0.1), shift(-0.08, 0.08);
  for (double jump : {0.0, 0.7}) {
    const Wave3 u(jump);
    int crossed = 0;
    for (int i = 0; i < 12; ++i) {
      Box<3> b;
      for (int a = 0; a < 3; ++a) b.lo[a] = pos(rng), b.hi[a] = b.lo[a] + size(rng);
      if (jump != 0.0) b.lo[2] = Wave3::kJumpAt - 0.03, b.hi[2] = Wave3::kJumpAt + 0.04;  // the jump inside
      const double t = 0.2, V = volume(b);
      const Point<3> mid{0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
      const double c = u(mid, t) + shift(rng);
      // Each path is accurate to kCellTolerance |B|; they may differ by twice that.
      const double tol = 2 * kCellTolerance * V;
      EXPECT_NEAR(cell_integral(u, b, t), cell_integral_adaptive(u, b, t), tol) << "jump " << jump << " cell " << i;
      const auto d = cell_deviations(u, b, t, c, {1.0, 2.0});
      EXPECT_NEAR(d[0], cell_deviation_adaptive(u, b, t, c, 1.0), tol) << "jump " << jump << " cell " << i;
      EXPECT_NEAR(d[1], cell_deviation_adaptive(u, b, t, c, 2.0), tol) << "jump " << jump << " cell " << i;
      crossed += d[0] > std::abs(cell_integral(u, b, t) - c * V) + 1e-9 * V;  // |c − u| changes sign in the cell
    }
    EXPECT_GE(crossed, 6) << "most cells must have a level crossing, or the kinks are not tested";
  }
}

// The saving that makes 3D error norms affordable: on smooth cells the
// sections' fixed rule needs far fewer evaluations than nested
// Gauss–Kronrod with its level-crossing searches on every line.
TEST(SliceRule, SmoothThreeDCellsCostAFractionOfTheNestedPath) {
  const Wave3 smooth(0.0);
  const test_support::Counting<3> u(smooth);
  long sliced = 0, nested = 0;
  for (int i = 0; i < 4; ++i) {
    const double x = 0.1 + 0.2 * i;
    const Box<3> b{{x, 0.2, 0.3}, {x + 0.1, 0.3, 0.4}};
    const double c = smooth({x + 0.05, 0.25, 0.35}, 0.0) + 0.01;
    u.count = 0;
    (void)cell_deviations(u, b, 0.0, c, {1.0});
    sliced += u.count;
    u.count = 0;
    (void)cell_deviation_adaptive(u, b, 0.0, c, 1.0);
    nested += u.count;
  }
  std::printf("field evaluations for 4 cells, |c - u|: sliced %ld, nested %ld (%.1fx)\n", sliced, nested,
              double(nested) / double(sliced));
  EXPECT_LT(20 * sliced, nested);  // 56x when written
}

}  // namespace
}  // namespace sphconv::reference
