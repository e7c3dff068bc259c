// The manufactured source against an independent residual: fourth-order
// central differences of u_ex and of F(u_ex(x, t), x) = V(x) f(u_ex), never
// the closed-form derivatives.
#include <gtest/gtest.h>

#include "reference/catalogue.hpp"
#include "reference/manufactured.hpp"

namespace sphconv::reference {
namespace {

// (−g(2h) + 8g(h) − 8g(−h) + g(−2h)) / 12h: error h⁴ g⁽⁵⁾/30.  With
// h = 1e-3 and |g⁽⁵⁾| <= (2π)⁵·0.25·|V f'| ≈ 1e4 that is ~1e-9; round-off
// ~1e-16/h = 1e-13.
template <class G>
double d4(const G& g, double h) {
  return (-g(2 * h) + 8 * g(h) - 8 * g(-h) + g(-2 * h)) / (12 * h);
}

template <int dim>
void check_residual(const Problem& p, const Spec& exact) {
  auto m = make_manufactured<dim>(exact, p);
  auto S = make_manufactured_source<dim>(exact, p);
  auto u = make_exact<dim>(exact, p);
  const double h = 1e-3;
  for (int k = 0; k < 20; ++k) {
    Point<dim> x;
    for (int i = 0; i < dim; ++i) x[i] = 0.05 + 0.9 * ((k * (i + 3) * 7) % 20) / 20.0;
    const double t = 0.05 * k;
    double fd = d4([&](double s) { return (*u)(x, t + s); }, h);
    for (int i = 0; i < dim; ++i)
      fd += d4([&](double s) {
              Point<dim> y = x;
              y[i] += s;
              return m->flux((*u)(y, t), y)[i];
            }, h);
    EXPECT_NEAR((*S)(x, t), fd, 1e-8) << "dim " << dim << " k " << k;
    EXPECT_NEAR(m->source((*u)(x, t), x, t), fd, 1e-8);
  }
}

TEST(Manufactured, SourceEqualsFiniteDifferenceResidual) {
  for (const Spec& f : {Spec{"burgers", {}}, Spec{"buckley-leverett", {{"a", 0.5}}}}) {
    Problem p;
    p.flux = f;
    p.domain = {"interval", {{"lo", std::vector<double>{-0.5}}, {"hi", std::vector<double>{1.5}}}};
    p.velocity_field = {"sine", {{"amplitude", 0.8}}};  // V = 0.8 sin(2π(x + 0.5)/2) e_0
    check_residual<1>(p, {"manufactured", {}});
    p.domain = {"box", {{"lo", std::vector<double>{-0.5, 0}}, {"hi", std::vector<double>{1.5, 1}}}};
    check_residual<2>(p, {"manufactured", {{"lambda", 2.0}}});
    p.velocity_field = {"rotation", {{"omega", 1.5}, {"center", std::vector<double>{0.2, 0.1}}}};
    check_residual<2>(p, {"manufactured", {}});
    p.velocity_field = {};
    p.velocity = {1.0, 0.5, -0.3};
    p.domain = {};
    check_residual<3>(p, {"manufactured", {{"amplitude", 0.1}}});
  }
}

TEST(Manufactured, LambdaTermVanishesOnTheSolution) {
  Problem p;
  p.flux = {"burgers", {}};
  auto m = make_manufactured<2>({"manufactured", {{"lambda", 3.0}}}, p);
  const Point<2> x{0.3, 0.7};
  EXPECT_EQ(m->source(m->u(x, 0.2), x, 0.2), m->residual(x, 0.2));
  EXPECT_NEAR(m->source(m->u(x, 0.2) + 0.1, x, 0.2), m->residual(x, 0.2) - 0.3, 1e-15);
}

}  // namespace
}  // namespace sphconv::reference
