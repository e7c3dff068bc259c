// The method layer on its own (lib/method, CMake target sphconv_method): this
// program links nothing of the harness — no scene, no TOML, no JSON — and
// runs the scheme (35) directly, as a user embedding the method in another
// code would.  Periodic linear advection of a sine on a 1D lattice: mass is
// conserved to round-off (27) and the wave moves at speed 1.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {
namespace {

TEST(MethodLayer, RunsTheSchemeWithoutTheHarness) {
  PeriodicBox<1> box;
  box.periodic.fill(true);
  ParticleSet<1> p = make_lattice(box, 0.01);
  for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = std::sin(2.0 * M_PI * p.x[k][0]);
  SolverConfig<1> c;
  c.box = box;
  c.eps = 0.04;
  c.cfl = 0.5;
  c.velocity = std::make_shared<ConstantField<1>>(Vec<1>::Ones());
  FluxChoice choice;
  choice.flux = FluxKind::linear;
  choice.numerical_flux = NumericalFluxKind::godunov;
  const double mass0 = p.mass();
  Solver<1> solver(c, std::move(p), make_flux_kernel(choice));
  solver.run(0.25);
  EXPECT_NEAR(solver.particles().mass(), mass0, 1e-14);
  // After a quarter period the crest is at x = 0.5: u(0.5) ≈ sin(2π·0.25) = 1,
  // damped by the scheme's viscosity but clearly the largest value there.
  double u_at_half = 0.0, u_max = 0.0;
  for (std::size_t k = 0; k < solver.particles().size(); ++k) {
    const double x = solver.particles().x[k][0], u = solver.particles().u[k];
    u_max = std::max(u_max, u);
    if (std::abs(x - 0.505) < 1e-9 || std::abs(x - 0.495) < 1e-9) u_at_half = std::max(u_at_half, u);
  }
  EXPECT_GT(u_at_half, 0.5);
  EXPECT_NEAR(u_at_half, u_max, 0.05);
}

}  // namespace
}  // namespace sphconv
