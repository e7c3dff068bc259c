// The exact area and centroid of an axis-aligned box cut by a disc, B ∩ D:
// the weight w_k = |B_k ∩ Ω| and the position x_k (its centroid) of a lattice
// cell clipped to a disc domain, so that the particle set is a quadrature
// rule (5) of exact area π R² (the cells tile the disc).
//
// Written by hand: no library here clips a box by a disc.  Along x the
// section of B ∩ D is [max(y0, −s(x)), min(y1, s(x))], s = √(R² − x²); between
// the breaks where the box's sides meet the circle each end is either a side
// of the box or an arc, so area and first moments are sums of closed-form
// antiderivatives (∫ s = (x s + R² asin(x/R))/2, ∫ x s = −s³/3,
// ∫ s² = R² x − x³/3).  A box inside the disc returns its own area and
// centre exactly, so full lattice cells keep the lattice's symmetry (and the
// interior sums Σ_l w_l A_kl of (32) vanish there to round-off).
#pragma once

#include "lib/method/vector.hpp"

namespace sphconv {

struct BoxDiscIntersection {
  double area = 0.0;
  Vec<2> centroid = Vec<2>::Zero();  // meaningful only if area > 0
  bool whole_box = false;            // the box lies inside the disc
};

BoxDiscIntersection intersect_box_disc(const Vec<2>& lo, const Vec<2>& hi, const Vec<2>& center, double radius);

}  // namespace sphconv
