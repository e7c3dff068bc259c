// The Bardos–LeRoux–Nédélec boundary condition (2) for a 1D flux f along the
// outward normal n = ±1:
//   (sgn(γ − k) − sgn(b − k)) (f(γ) − f(k)) n >= 0 for all k,        (2)
// γ the trace of u at the boundary and b the datum.
#pragma once

#include "reference/flux.hpp"
#include "reference/riemann.hpp"

namespace sphconv::reference {

// The side of the domain the boundary is on: left (outward n = −1, the
// domain is x > x_b) or right (n = +1, the domain is x < x_b).
enum class Side { left, right };

// Dubois–LeFloch: the trace is the state at ξ = 0± of the Riemann problem
// between the datum and the interior state: W(0+; b, u) at a left boundary,
// W(0−; u, b) at a right one.
double bln_trace(const ScalarFlux& f, double b, double u_interior, Side side);

// The Riemann problem whose restriction to the domain is the solution near
// the boundary for constant interior data: (b | u) on the left, (u | b) on
// the right.
RiemannSolution boundary_riemann(const ScalarFlux& f, double b,
                                 double u_interior, Side side);

// Whether γ satisfies (2) for datum b, i.e. with n the outward normal:
//   left  (n = −1): γ > b ⇒ f(γ) = min f on [b, γ];  γ < b ⇒ f(γ) = max f on [γ, b];
//   right (n = +1): the same with min and max exchanged.
// (The factor sgn(γ − k) − sgn(b − k) vanishes for k outside [γ, b].)  The
// extremum over the interval is taken over its ends and the local extrema of
// f (dense sampling refined by Brent's method); tol absorbs round-off.
bool bln_admissible(const ScalarFlux& f, double b, double gamma, Side side,
                    double tol = 1e-13);

}  // namespace sphconv::reference
