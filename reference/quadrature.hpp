// Cell integrals of a Field, split at its known breaks: the one quadrature
// engine that serves initial values (36 i) and error norms of (23).
#pragma once

#include "reference/field.hpp"

namespace sphconv::reference {

// Absolute accuracy requested from every cell integral, relative to |B|.
inline constexpr double kCellTolerance = 1e-12;

// ∫_B u(x, t) dx.
template <int dim>
double cell_integral(const Field<dim>& u, const Box<dim>& cell, double t);

// (1/|B|) ∫_B u(x, t) dx.
template <int dim>
double cell_average(const Field<dim>& u, const Box<dim>& cell, double t);

// ∫_B |c - u(x, t)|^p dx for a constant c and p >= 1, exact at jumps: the
// integrand is also split where u = c.
template <int dim>
double cell_deviation(const Field<dim>& u, const Box<dim>& cell, double t,
                      double c, double p);

}  // namespace sphconv::reference
