// Internal: one maker per exact kind, each in its own file.  Each reads its
// parameters from r (make_exact calls r.finish()) and the problem.
#pragma once

#include <memory>

#include "reference/catalogue.hpp"
#include "reference/params.hpp"

namespace sphconv::reference {

#define SPHCONV_DECLARE_MAKER(name)                               \
  template <int dim>                                              \
  std::unique_ptr<Field<dim>> name(const ParamReader& r, const Problem& problem);
SPHCONV_DECLARE_MAKER(make_linear_advection)
SPHCONV_DECLARE_MAKER(make_riemann_exact)
SPHCONV_DECLARE_MAKER(make_lax_oleinik_exact)
SPHCONV_DECLARE_MAKER(make_boundary_riemann_exact)
SPHCONV_DECLARE_MAKER(make_burgers_linear_profile)
SPHCONV_DECLARE_MAKER(make_rotation_exact)
SPHCONV_DECLARE_MAKER(make_sine_advection_exact)
SPHCONV_DECLARE_MAKER(make_manufactured_exact)
SPHCONV_DECLARE_MAKER(make_diagonal_exact)
SPHCONV_DECLARE_MAKER(make_diagonal_lax_oleinik_exact)
SPHCONV_DECLARE_MAKER(make_radial_linear_exact)
SPHCONV_DECLARE_MAKER(make_radial_exact)
SPHCONV_DECLARE_MAKER(make_rotating_translation_exact)
SPHCONV_DECLARE_MAKER(make_rotating_plane_wave_exact)
#undef SPHCONV_DECLARE_MAKER

#define SPHCONV_INSTANTIATE_MAKER(name)                                 \
  template std::unique_ptr<Field<1>> name<1>(const ParamReader&,        \
                                             const Problem&);           \
  template std::unique_ptr<Field<2>> name<2>(const ParamReader&,        \
                                             const Problem&);           \
  template std::unique_ptr<Field<3>> name<3>(const ParamReader&,        \
                                             const Problem&);

}  // namespace sphconv::reference
