// Temporary: exact kinds not written yet report so.
#include <stdexcept>

#include "reference/exact_kinds.hpp"

namespace sphconv::reference {

#define SPHCONV_STUB(name)                                              \
  template <int dim>                                                    \
  std::unique_ptr<Field<dim>> name(const ParamReader&, const Problem&) { \
    throw std::runtime_error(#name ": not implemented yet");            \
  }                                                                     \
  SPHCONV_INSTANTIATE_MAKER(name)
SPHCONV_STUB(make_rotation_exact)
SPHCONV_STUB(make_manufactured_exact)

}  // namespace sphconv::reference
