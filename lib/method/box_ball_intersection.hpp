// The volume and centroid of an axis-aligned box cut by a ball, B ∩ D (3D):
// the weight w_k = |B_k ∩ Ω| and the position x_k (its centroid) of a lattice
// cell clipped to a ball domain, so that the particle set is a quadrature
// rule (5) whose weights sum to (4/3) π R³ to round-off.
//
// Written by hand: no library here clips a box by a ball.  The section of
// B ∩ D at height z is the rectangle of B cut by the disc of radius
// s(z) = √(R² − z²), whose area and centroid intersect_box_disc gives in
// closed form; volume and first moments are the integrals of the section's
// area and moments over z.  As a function of z they are analytic between the
// heights where the section circle passes a side line or a corner of the
// rectangle (and at z = ±R), with square-root behaviour at those heights, so
// each piece between them is integrated by Boost's tanh–sinh rule, which
// converges to double precision with such end-point singularities.  A box
// inside the ball returns its own volume and centre exactly, so full lattice
// cells keep the lattice's symmetry.
#pragma once

#include "lib/method/vector.hpp"

namespace sphconv {

struct BoxBallIntersection {
  double volume = 0.0;
  Vec<3> centroid = Vec<3>::Zero();  // meaningful only if volume > 0
  bool whole_box = false;            // the box lies inside the ball
};

BoxBallIntersection intersect_box_ball(const Vec<3>& lo, const Vec<3>& hi, const Vec<3>& center, double radius);

}  // namespace sphconv
