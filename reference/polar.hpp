// Cell integrals over polar cells (annular sectors), the cells of ring
// particle sets on discs: {c + r (cos θ, sin θ) : r0 < r < r1, θ0 < θ < θ1}.
// Iterated as ∫ r dr ∫ dθ, split at Field::arc_breaks on the arcs and, for
// the outer integral, at Field::radial_breaks and at the breaks along the
// cell's two rays (Field::line_breaks) — the polar analogue of the corner
// lines of a box.  Fields must implement those for their discontinuities;
// all of reference/'s 2D fields do.
#pragma once

#include "reference/field.hpp"

namespace sphconv::reference {

struct PolarCell {
  Point<2> center{};
  double r0 = 0.0, r1 = 0.0;          // 0 <= r0 < r1
  double theta0 = 0.0, theta1 = 0.0;  // θ0 < θ1 <= θ0 + 2π
};

// |cell| = (r1² − r0²)(θ1 − θ0)/2.
double polar_area(const PolarCell& cell);

// ∫_cell u(x, t) dx.
double cell_integral_polar(const Field<2>& u, const PolarCell& cell, double t);

// (1/|cell|) ∫_cell u.
double cell_average_polar(const Field<2>& u, const PolarCell& cell, double t);

// ∫_cell |c − u|^p, split also where u = c.
double cell_deviation_polar(const Field<2>& u, const PolarCell& cell, double t,
                            double c, double p);

}  // namespace sphconv::reference
