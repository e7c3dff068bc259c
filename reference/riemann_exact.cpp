// Exact kind "riemann": the [initial] riemann data evolved by Osher's solution
// (riemann.hpp), as a plane wave along the data's normal n in 2D/3D with the
// flux n·F = (n·V) f(u) (issue 3: data depending on n·x reduce to 1D).
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial.hpp"
#include "reference/initial_fields.hpp"
#include "reference/riemann_profile.hpp"

namespace sphconv::reference {

template <int dim>
std::unique_ptr<Field<dim>> make_riemann_exact(const ParamReader&,
                                               const Problem& problem) {
  if (problem.initial.kind != "riemann")
    throw ParameterError("kind", "[initial] kind = \"riemann\" for exact kind riemann");
  const auto plane = make_plane_initial<dim>(problem.initial);
  const auto& step = dynamic_cast<const StepProfile&>(plane->profile());
  const auto V = flux_velocity<dim>(problem);
  double c = 0.0;
  for (int i = 0; i < dim; ++i) c += plane->w()[i] * V[i];
  const auto f = scaled(make_flux(problem.flux), c);
  auto p = std::make_shared<RiemannProfile>(
      solve_riemann(f, step.left(), step.right()));
  return std::make_unique<PlaneWave<dim>>(p, plane->w(), plane->shift());
}

SPHCONV_INSTANTIATE_MAKER(make_riemann_exact)

}  // namespace sphconv::reference
