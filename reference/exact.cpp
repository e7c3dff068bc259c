// make_exact: the named exact entropy solutions and their catalogue entries.
#include <memory>

#include "reference/catalogue.hpp"
#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {

template <int dim>
std::unique_ptr<Field<dim>> make_exact(const Spec& exact,
                                       const Problem& problem) {
  ParamReader r(exact.params);
  std::unique_ptr<Field<dim>> out;
  if (exact.kind == "linear-advection")
    out = make_linear_advection<dim>(r, problem);
  else if (exact.kind == "riemann")
    out = make_riemann_exact<dim>(r, problem);
  else if (exact.kind == "lax-oleinik")
    out = make_lax_oleinik_exact<dim>(r, problem);
  else if (exact.kind == "boundary-riemann")
    out = make_boundary_riemann_exact<dim>(r, problem);
  else if (exact.kind == "burgers-linear-profile")
    out = make_burgers_linear_profile<dim>(r, problem);
  else if (exact.kind == "rotation")
    out = make_rotation_exact<dim>(r, problem);
  else if (exact.kind == "sine-advection")
    out = make_sine_advection_exact<dim>(r, problem);
  else if (exact.kind == "manufactured")
    out = make_manufactured_exact<dim>(r, problem);
  else if (exact.kind == "diagonal")
    out = make_diagonal_exact<dim>(r, problem);
  else if (exact.kind == "diagonal-lax-oleinik")
    out = make_diagonal_lax_oleinik_exact<dim>(r, problem);
  else if (exact.kind == "radial-linear")
    out = make_radial_linear_exact<dim>(r, problem);
  else if (exact.kind == "radial")
    out = make_radial_exact<dim>(r, problem);
  else if (exact.kind == "rotating-translation")
    out = make_rotating_translation_exact<dim>(r, problem);
  else if (exact.kind == "rotating-plane-wave")
    out = make_rotating_plane_wave_exact<dim>(r, problem);
  else
    throw ParameterError("kind", "one of the exact solutions of `sphconv list`, not '" +
                                     exact.kind + "'");
  r.finish();
  return out;
}

#define SPHCONV_INSTANTIATE(d)                      \
  template std::unique_ptr<Field<d>> make_exact<d>( \
      const Spec&, const Problem&);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv::reference
