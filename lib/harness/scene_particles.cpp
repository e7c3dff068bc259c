#include "lib/harness/scene_particles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sphconv {

template <int dim>
PeriodicBox<dim> scene_box(const Scene& s) {
  PeriodicBox<dim> b;
  for (int i = 0; i < dim; ++i) {
    if (s.domain.shape == "disc" || s.domain.shape == "ball") {
      b.lo[i] = s.domain.center[i] - s.domain.radius;
      b.hi[i] = s.domain.center[i] + s.domain.radius;
    } else if (s.domain.shape == "polygon") {
      b.lo[i] = b.hi[i] = s.domain.vertices[0][i];
      for (const auto& v : s.domain.vertices) b.lo[i] = std::min(b.lo[i], v[i]), b.hi[i] = std::max(b.hi[i], v[i]);
    } else {
      b.lo[i] = s.domain.lo[i];
      b.hi[i] = s.domain.hi[i];
    }
    b.periodic[i] = s.domain.periodic;
  }
  return b;
}

template <int dim>
Vec<dim> scene_disc_center(const Scene& s) {
  Vec<dim> c = Vec<dim>::Zero();
  for (int i = 0; i < dim && i < static_cast<int>(s.domain.center.size()); ++i) c[i] = s.domain.center[i];
  return c;
}

template <int dim>
ParticleSet<dim> make_scene_particles(const Scene& s, Vec<dim>* spacing) {
  const auto& z = s.discretization;
  Vec<dim> dx = Vec<dim>::Constant(z.h);
  ParticleSet<dim> p = s.domain.shape == "polygon" ? make_clipped_lattice<dim>(s.domain.vertices, z.h)
                       : z.particles == "rings"    ? make_rings(scene_disc_center<dim>(s), s.domain.radius, z.h)
                       : s.domain.shape == "disc" || s.domain.shape == "ball" ? make_disc_lattice(scene_disc_center<dim>(s), s.domain.radius, z.h, &dx)
                       : z.particles == "jittered" ? make_jittered_lattice(scene_box<dim>(s), z.h, z.jitter, z.seed, &dx)
                                                   : make_lattice(scene_box<dim>(s), z.h, &dx);
  // An empty set has nothing to run or measure (the scene reader refuses
  // degenerate polygons; this catches what remains, e.g. a polygon thinner
  // than 1e-14 of a cell).
  if (p.size() == 0)
    throw SceneError(scene_key_error(s, "discretization", "h",
                                     "a spacing that puts at least one particle in the domain; the " + s.domain.shape +
                                         " holds no cell of the lattice of spacing h = " + std::to_string(z.h)));
  // Rings: m = round(R/h) rings of width R/m (make_rings).
  if (z.particles == "rings") dx = Vec<dim>::Constant(s.domain.radius / std::max(1L, std::lround(s.domain.radius / z.h)));
  if (spacing) *spacing = dx;
  return p;
}

template PeriodicBox<1> scene_box(const Scene&);
template PeriodicBox<2> scene_box(const Scene&);
template PeriodicBox<3> scene_box(const Scene&);
template Vec<1> scene_disc_center(const Scene&);
template Vec<2> scene_disc_center(const Scene&);
template Vec<3> scene_disc_center(const Scene&);
template ParticleSet<1> make_scene_particles(const Scene&, Vec<1>*);
template ParticleSet<2> make_scene_particles(const Scene&, Vec<2>*);
template ParticleSet<3> make_scene_particles(const Scene&, Vec<3>*);

}  // namespace sphconv
