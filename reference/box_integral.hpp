// A field whose box integrals have a closed form: ∫_B u(x, t) dx computed
// directly, not sampled.  cell_integral (quadrature.hpp) asks it first, so
// the initial cell averages (36 i) of such data cost a few special-function
// values a cell.  Only ∫u: a deviation ∫|c − u|^p has no closed form for
// p = 1, and the cell is sampled once for every p anyway.
#pragma once

#include <optional>

#include "reference/field.hpp"

namespace sphconv::reference {

template <int dim>
class BoxIntegral {
 public:
  virtual ~BoxIntegral() = default;
  // ∫_B u(x, t) dx, or nullopt where the closed form does not apply.
  virtual std::optional<double> box_integral(const Box<dim>& cell, double t) const = 0;
};

}  // namespace sphconv::reference
