// Internal: the initial data as plane waves, for the exact solutions that
// reduce to 1D (Riemann problems, Lax–Oleinik, linear advection).
#pragma once

#include <memory>

#include "reference/catalogue.hpp"
#include "reference/profile.hpp"

namespace sphconv::reference {

// The data of `initial` as a plane wave P(w·x − c), or nullptr when the kind
// is not one (constant data is one, with w = 0).  Validates the parameters.
template <int dim>
std::shared_ptr<const PlaneWave<dim>> make_plane_initial(const Spec& initial);

}  // namespace sphconv::reference
