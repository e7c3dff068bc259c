// Exact kind "diagonal": F = (f(u), f(u)) (V = (1, 1)) solved line by line
// along x − y = c (diagonal.hpp), for [initial] quadrants data.
#include "reference/diagonal.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"

namespace sphconv::reference {

template <int dim>
std::unique_ptr<Field<dim>> make_diagonal_exact(const ParamReader&, const Problem& problem) {
  if constexpr (dim != 2) {
    (void)problem;
    throw ParameterError("kind", "a 2D scene for exact kind diagonal");
  } else {
    if (problem.initial.kind != "quadrants")
      throw ParameterError("kind", "[initial] kind = \"quadrants\" for exact kind diagonal");
    if (!problem.velocity_field.kind.empty() && problem.velocity_field.kind != "none")
      throw ParameterError("kind", "a constant [model] velocity [1, 1] for exact kind diagonal");
    const auto V = flux_velocity<2>(problem);
    if (V[0] != 1.0 || V[1] != 1.0)
      throw ParameterError("kind", "[model] velocity = [1, 1] (F = (f(u), f(u))) for exact kind diagonal");
    // Box cells only (polar and disc-clipped cells would need arc breaks),
    // and not periodic: four-quadrant data are not periodic.
    if (!problem.domain.kind.empty() && problem.domain.kind != "box")
      throw ParameterError("kind", "a box [domain] for exact kind diagonal");
    if (problem.periodic)
      throw ParameterError("kind", "a box that is not periodic for exact kind diagonal (the data are not periodic)");
    ParamReader r(problem.initial.params);
    const auto q = read_quadrants(r);
    return std::make_unique<DiagonalQuadrants>(q, make_flux(problem.flux),
                                               problem.flux.kind == "burgers");
  }
}

SPHCONV_INSTANTIATE_MAKER(make_diagonal_exact)

}  // namespace sphconv::reference
