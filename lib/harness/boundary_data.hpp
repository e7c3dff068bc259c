// The BLN datum b(x̄, t) of a scene ([boundary] data):
//   constant     b = value
//   ends         1D: b = b_left at lo, b_right at hi
//   exact-trace  b = the exact solution at x̄ (problems posed on all of R^d,
//                or manufactured ones with b = u_ex)
//   problem      the problem's own datum: b_left / b_right of a
//                boundary-riemann exact solution (which the solution need not
//                attain: its trace is the BLN trace), otherwise the exact
//                solution's boundary values.
#pragma once

#include <memory>

#include "lib/method/boundary_model.hpp"
#include "lib/harness/scene.hpp"
#include "reference/field.hpp"

namespace sphconv {

// `exact` is the scene's exact solution (may be null if the data do not need it).
template <int dim>
BoundaryData<dim> make_boundary_data(const Scene& scene, std::shared_ptr<const reference::Field<dim>> exact);

}  // namespace sphconv
