// A field that integrates its own box cells, in coordinates it knows better
// than the cell's axes (diagonal_lines.hpp: along its characteristic lines
// x − y = c, where its shocks are points of a 1D solution).  cell_integral
// and cell_deviations (quadrature.hpp) hand such a field's box cells to it.
#pragma once

#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

template <int dim>
class OwnCells {
 public:
  virtual ~OwnCells() = default;
  // ∫_B u(x, t) dx.
  virtual double own_cell_integral(const Box<dim>& cell, double t) const = 0;
  // ∫_B |c − u(x, t)|^p dx for each p of ps (p >= 1).
  virtual std::vector<double> own_cell_deviations(const Box<dim>& cell, double t, double c,
                                                  const std::vector<double>& ps) const = 0;
};

}  // namespace sphconv::reference
