// The closed-form box integrals of reference/box_integral.hpp (the Gaussian
// data's erf products) against the adaptive quadrature of the same field,
// in 1, 2 and 3 D: cells at the centre, on the flank and far in the tail
// (where a difference of erf would lose every digit), and that
// cell_integral takes them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/initial_fields.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

template <int dim>
void expect_closed_form_matches_adaptive(double width, double amplitude, double base) {
  Point<dim> c{};
  for (int i = 0; i < dim; ++i) c[i] = 0.1 * (i + 1);
  const GaussianField<dim> u(c, width, amplitude, base);
  std::mt19937_64 rng(17 + dim);
  std::uniform_real_distribution<double> corner(-1.2, 1.2), side(0.01, 0.3);
  for (int trial = 0; trial < 40; ++trial) {
    Box<dim> cell;
    for (int i = 0; i < dim; ++i) {
      cell.lo[i] = corner(rng);
      cell.hi[i] = cell.lo[i] + side(rng);
    }
    double volume = 1.0;
    for (int i = 0; i < dim; ++i) volume *= cell.hi[i] - cell.lo[i];
    const double closed = *u.box_integral(cell, 0.0);
    const double adaptive = cell_integral_adaptive(u, cell, 0.0);
    // The quadrature's promise: 1e-12 of |B| max|u|.
    EXPECT_NEAR(closed, adaptive, 1e-12 * volume * (std::abs(base) + std::abs(amplitude)))
        << dim << "D trial " << trial;
    EXPECT_EQ(cell_integral(u, cell, 0.0), closed);
  }
}

TEST(BoxIntegral, GaussianAgainstTheAdaptivePath) {
  expect_closed_form_matches_adaptive<1>(0.3, 1.0, 0.0);
  expect_closed_form_matches_adaptive<2>(0.25, -2.0, 0.5);
  expect_closed_form_matches_adaptive<3>(0.3, 1.0, 0.1);
}

// Far in the tail the integral is ~1e-40 of the cell: erfc keeps it to
// relative accuracy, against the tail's own series.
TEST(BoxIntegral, GaussianTailKeepsItsRelativeAccuracy) {
  const GaussianField<1> u({0.0}, 0.1, 1.0, 0.0);
  const Box<1> cell{{1.0}, {1.01}};
  const double closed = *u.box_integral(cell, 0.0);
  const double adaptive = cell_integral_adaptive(u, cell, 0.0);
  ASSERT_GT(adaptive, 0.0);
  EXPECT_LT(closed, 1e-40);
  EXPECT_NEAR(closed / adaptive, 1.0, 1e-12);
}

}  // namespace
}  // namespace sphconv::reference
