// The runtime pieces of a scene's physical model: the flux velocity V, the
// advection field a and the source S, built from the scene's names and
// parameters.  Only what the scene needs is built: "none" gives a null
// pointer, which the solver reads as "skip this term".
#pragma once

#include <memory>
#include <vector>

#include "lib/harness/scene.hpp"
#include "lib/method/source.hpp"
#include "lib/method/vector_field.hpp"

namespace sphconv {

template <int dim>
struct ModelFields {
  std::shared_ptr<const VectorField<dim>> velocity;   // never null (several terms: term 0's)
  std::vector<std::shared_ptr<const VectorField<dim>>> terms;  // V_j of [[model.terms]], two or more; else empty
  std::shared_ptr<const VectorField<dim>> advection;  // null: particles fixed
  std::shared_ptr<const Source<dim>> source;          // null: no source
};

// Throws reference::ParameterError for a bad parameter (the scene reader
// places it on the scene's line).
template <int dim>
ModelFields<dim> make_model_fields(const Scene& scene);

}  // namespace sphconv
