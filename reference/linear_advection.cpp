// Exact kind "linear-advection": u(x, t) = u0(x − V t) for F = V u (flux
// "linear"), on the line or wrapped into the periodic box of the domain.
#include <optional>

#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/translated.hpp"

namespace sphconv::reference {

template <int dim>
std::unique_ptr<Field<dim>> make_linear_advection(const ParamReader&,
                                                  const Problem& problem) {
  if (problem.flux.kind != "linear")
    throw ParameterError("flux", "\"linear\" for exact kind linear-advection");
  (void)make_flux(problem.flux);  // validates its (absent) parameters
  const auto V = flux_velocity<dim>(problem);
  std::optional<Box<dim>> box;
  if (problem.periodic) {
    const auto d = read_domain(problem.domain, dim);
    if (d.shape != "interval" && d.shape != "box")
      throw ParameterError("periodic", "an interval or a box");
    box = domain_box<dim>(d);
  }
  std::shared_ptr<const Field<dim>> u0 = make_initial<dim>(problem.initial);
  return std::make_unique<Translated<dim>>(u0, V, box);
}

SPHCONV_INSTANTIATE_MAKER(make_linear_advection)

}  // namespace sphconv::reference
