// Cell integrals over a box clipped by the domain: B ∩ Ω for Ω a disc or a
// polygon (2D), a ball (3D: the rule of ball_cell.hpp, for fields smooth in
// the cell), or an interval/box (any dim).  The clip boundary is one more
// set of known breaks, so the same split-and-Gauss–Kronrod engine applies:
// the values near a curved wall keep the 1e-12 accuracy of (36 i).  Where
// the field's own breaks (Field::line_breaks along polygon edges,
// Field::arc_breaks along the circle) or, for ∫|c − u|^p, its level curve
// u = c meet the clip boundary inside the cell, the outer integral is split
// too: fields with discontinuities must implement both (as for polar cells).
#pragma once

#include <vector>

#include "reference/domain.hpp"
#include "reference/field.hpp"

namespace sphconv::reference {

// ∫_{B ∩ Ω} u(x, t) dx.
template <int dim>
double cell_integral_clipped(const Field<dim>& u, const Box<dim>& cell,
                             const DomainShape& domain, double t);

// |B ∩ Ω|.
template <int dim>
double clipped_volume(const Box<dim>& cell, const DomainShape& domain);

// (1/|B ∩ Ω|) ∫_{B ∩ Ω} u; throws std::domain_error if B ∩ Ω is empty.
template <int dim>
double cell_average_clipped(const Field<dim>& u, const Box<dim>& cell,
                            const DomainShape& domain, double t);

// ∫_{B ∩ Ω} |c − u|^p.
template <int dim>
double cell_deviation_clipped(const Field<dim>& u, const Box<dim>& cell,
                              const DomainShape& domain, double t, double c,
                              double p);

// ∫_{B ∩ Ω} |c − u|^p for each p of ps (one sampling of a cell inside Ω).
template <int dim>
std::vector<double> cell_deviations_clipped(const Field<dim>& u, const Box<dim>& cell,
                                            const DomainShape& domain, double t, double c,
                                            const std::vector<double>& ps);

// Whether B ⊂ Ω (closed B in open Ω): then B ∩ Ω = B, the clip boundary is
// no break of the cell, and each function above is the box cell's
// (quadrature.hpp: the fixed rule where u has no break on B).  Discs and
// polygons (2D) only; false for the others.
bool box_inside(const Box<2>& cell, const DomainShape& domain);

}  // namespace sphconv::reference
