// The radial flux velocities V = s (x − c)/|x − c| and V = s (x − c): their
// values, and the divergence each returns against central differences of
// the field itself (the solver integrates (38) with it when a field moves
// particles, and the exact solutions rely on div V = s d, s (d − 1)/|x − c|).
#include <gtest/gtest.h>

#include <random>

#include "lib/method/vector_field.hpp"

namespace sphconv {
namespace {

template <int dim>
double numerical_divergence(const VectorField<dim>& f, const Vec<dim>& x) {
  const double d = 1e-6;
  double div = 0.0;
  for (int i = 0; i < dim; ++i) {
    Vec<dim> a = x, b = x;
    a[i] -= d, b[i] += d;
    div += (f(b, 0.0)[i] - f(a, 0.0)[i]) / (2 * d);
  }
  return div;
}

template <int dim>
void check_fields() {
  std::mt19937 g(7 + dim);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Vec<dim> c;
  for (int i = 0; i < dim; ++i) c[i] = 0.1 * (i + 1);
  for (double s : {1.0, -2.5}) {
    const RadialField<dim> radial(s, c);
    const RadialLinearField<dim> linear(s, c);
    for (int k = 0; k < 20; ++k) {
      Vec<dim> x;
      for (int i = 0; i < dim; ++i) x[i] = U(g);
      const Vec<dim> r = x - c;
      EXPECT_NEAR((radial(x, 0.0) - s * r / r.norm()).norm(), 0.0, 1e-15);
      EXPECT_NEAR(radial(x, 0.0).norm(), std::abs(s), 1e-15);
      EXPECT_NEAR((linear(x, 0.0) - s * r).norm(), 0.0, 1e-15);
      if (r.norm() > 0.05) {
        EXPECT_NEAR(radial.divergence(x, 0.0), numerical_divergence(radial, x), 1e-6);
      }
      EXPECT_NEAR(linear.divergence(x, 0.0), numerical_divergence(linear, x), 1e-8);
    }
    EXPECT_EQ(radial(c, 0.0).norm(), 0.0);  // 0 at the centre, not NaN
    EXPECT_EQ(radial.divergence(c, 0.0), 0.0);
    EXPECT_EQ(linear.divergence(c, 0.0), s * dim);
  }
}

TEST(RadialField, ValuesAndDivergence1D) { check_fields<1>(); }
TEST(RadialField, ValuesAndDivergence2D) { check_fields<2>(); }
TEST(RadialField, ValuesAndDivergence3D) { check_fields<3>(); }

}  // namespace
}  // namespace sphconv
