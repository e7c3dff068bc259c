// sphconv::reference alone: the Burgers Riemann problem u_l = 1, u_r = 0 is
// one shock of speed (u_l + u_r)/2 = 1/2 (Rankine–Hugoniot).
#include <cmath>
#include <cstdio>

#include "reference/riemann.hpp"

int main() {
  using namespace sphconv::reference;
  ScalarFlux burgers{"burgers", [](double u) { return 0.5 * u * u; }, [](double u) { return u; },
                     [](double) { return 1.0; }, true};
  const RiemannSolution s = solve_riemann(burgers, 1.0, 0.0);
  const bool one_shock = s.waves().size() == 1 && s.waves()[0].kind == Wave::Kind::shock;
  const double speed = one_shock ? s.waves()[0].speed_minus : NAN;
  std::printf("waves %zu shock_speed %.15g\n", s.waves().size(), speed);
  return one_shock && std::abs(speed - 0.5) < 1e-14 ? 0 : 1;
}
