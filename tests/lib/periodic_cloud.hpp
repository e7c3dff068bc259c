// Small helpers of the scheme tests on the unit periodic box: the box, and
// random states on a particle set.
#pragma once

#include <random>

#include "lib/method/box.hpp"
#include "lib/method/particles.hpp"

namespace sphconv::test_clouds {

template <int dim>
PeriodicBox<dim> unit_periodic_box() {
  PeriodicBox<dim> box;
  box.periodic.fill(true);
  return box;
}

// u_k uniform in [lo, hi], reproducibly from seed.
template <int dim>
ParticleSet<dim> random_state(ParticleSet<dim> p, double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  for (double& u : p.u) u = U(rng);
  return p;
}

}  // namespace sphconv::test_clouds
