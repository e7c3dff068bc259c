// Cell integrals over polar cells (annular sectors), the cells of ring
// particle sets on discs: {c + r (cos θ, sin θ) : r0 < r < r1, θ0 < θ < θ1}.
// Iterated as ∫ r dr ∫ dθ, split at Field::arc_breaks on the arcs and, for
// the outer integral, at Field::radial_breaks and at the breaks along the
// cell's two rays (Field::line_breaks) — the polar analogue of the corner
// lines of a box.  Fields must implement those for their discontinuities;
// all of reference/'s 2D fields do.
#pragma once

#include <vector>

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

// ∫_cell |c − u|^p for each p of ps, from one sampling of the cell where the
// fixed rule applies.
std::vector<double> cell_deviations_polar(const Field<2>& u, const PolarCell& cell, double t,
                                          double c, const std::vector<double>& ps);

// Each function above takes the fixed Chebyshev rule of chebyshev_cell.hpp
// in (r, θ) (Measure::radial) where u lists no break on the cell (radial
// breaks, breaks along its rays and arcs) and the rule converges, the
// adaptive path below otherwise; tests compare the two.
double cell_integral_polar_adaptive(const Field<2>& u, const PolarCell& cell, double t);
double cell_deviation_polar_adaptive(const Field<2>& u, const PolarCell& cell, double t,
                                     double c, double p);

}  // namespace sphconv::reference
