// Cell integrals of a Field, split at its known breaks: the one quadrature
// engine that serves initial values (36 i) and error norms of (23).
#pragma once

#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

// Absolute accuracy requested from every cell integral, relative to |B|.
inline constexpr double kCellTolerance = 1e-12;

// A field that integrates its own box cells (own_cells.hpp: the diagonal
// decoupling, along its lines) is handed them.  Box cells of a plane wave in 2D and 3D take the 1D rule of
// plane_wave_cell.hpp.  Other cells take a fixed Chebyshev rule where the
// field has no break on it and the rule converges (chebyshev_cell.hpp, in
// 3D chebyshev_series_3d.hpp), the adaptive path below otherwise; in 3D the
// adaptive path's sections x_0 = const take the 2D fixed rule where it
// applies, and only the outer axis is Gauss–Kronrod.
//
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

// ∫_B |c − u(x, t)|^p for each p of ps, from one sampling of the cell where
// the fixed rule applies (chebyshev_cell.hpp): what error norms ask of a cell.
template <int dim>
std::vector<double> cell_deviations(const Field<dim>& u, const Box<dim>& cell, double t,
                                    double c, const std::vector<double>& ps);

// The adaptive path alone (every cell split at its breaks and level
// crossings, iterated Gauss–Kronrod on every axis, no fixed rule on any
// section): what tests compare the functions above with.
template <int dim>
double cell_integral_adaptive(const Field<dim>& u, const Box<dim>& cell, double t);
template <int dim>
double cell_deviation_adaptive(const Field<dim>& u, const Box<dim>& cell, double t,
                               double c, double p);

}  // namespace sphconv::reference
