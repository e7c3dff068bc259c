// sphconv::method alone: the scheme (35) on a periodic 1D lattice, built by
// hand as a code embedding the method would.  Prints the mass defect (27).
#include <cmath>
#include <cstdio>
#include <memory>

#include "lib/method/flux_kernel.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/vector_field.hpp"

int main() {
  using namespace sphconv;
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
  choice.flux = FluxKind::burgers;
  choice.numerical_flux = NumericalFluxKind::godunov;
  const double mass0 = p.mass();
  Solver<1> solver(c, std::move(p), make_flux_kernel(choice));
  solver.run(0.25);
  std::printf("particles %zu mass_defect %.3e\n", solver.particles().size(),
              std::abs(solver.particles().mass() - mass0));
  return std::abs(solver.particles().mass() - mass0) < 1e-13 ? 0 : 1;
}
