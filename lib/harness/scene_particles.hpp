// From a checked scene to its particle set, before any solver exists: the
// bounding box, the particle constructor the scene asks for, and the lattice
// spacing actually used.  run_scene's setup and the scene fuzz target
// (tests/fuzz/) both start here, so what the fuzzer exercises is what runs.
#pragma once

#include "lib/method/box.hpp"
#include "lib/method/particles.hpp"
#include "lib/harness/scene.hpp"

namespace sphconv {

// The scene's domain as a box: an interval's or box's [lo, hi] (periodic if
// the scene is), a disc's or polygon's bounding box.
template <int dim>
PeriodicBox<dim> scene_box(const Scene& scene);

// A disc's centre (zero for the other shapes).
template <int dim>
Vec<dim> scene_disc_center(const Scene& scene);

// The particle set of (5) the scene's [discretization] asks for: a clipped
// lattice on a polygon, rings or a clipped lattice on a disc, a jittered or
// plain lattice on a box; values u_k are zero (set_cell_averages fills them).
// `spacing` gets the spacing per axis (h for a polygon, R/m for rings).
template <int dim>
ParticleSet<dim> make_scene_particles(const Scene& scene, Vec<dim>* spacing = nullptr);

}  // namespace sphconv
