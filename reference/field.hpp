// A piecewise-smooth function of (x, t) whose discontinuities are known exactly.
//
// This is the yardstick the studies measure lib/ against, so reference/ depends
// on nothing in lib/: a defect in the scheme cannot hide in its own reference.
#pragma once

#include <array>
#include <vector>

namespace sphconv::reference {

template <int dim>
using Point = std::array<double, dim>;

// The axis-aligned cell [lo, hi] (an interval in 1D, a box in 2D and 3D).
template <int dim>
struct Box {
  Point<dim> lo{};
  Point<dim> hi{};
};

template <int dim>
class Field {
 public:
  virtual ~Field() = default;

  virtual double operator()(const Point<dim>& x, double t) const = 0;

  // The parameters s in the open interval (a, b), sorted, at which the
  // restriction s -> u(x0 + s e_axis, t) is discontinuous or has a kink (the
  // points where quadrature must split).  x0[axis] is ignored.  A smooth field
  // returns none.
  virtual std::vector<double> breaks(const Point<dim>& x0, int axis, double a,
                                     double b, double t) const {
    (void)x0, (void)axis, (void)a, (void)b, (void)t;
    return {};
  }

  // The parameters s in the open interval (cell.lo[axis], cell.hi[axis]) at
  // which the section integral
  //     s -> ∫ u(x0[0..axis-1], s, y) dy,  y over the cell's axes axis+1..dim-1,
  // is not smooth (the outer splitting points of an iterated integral).  For
  // axis == dim - 1 this is breaks().  The default is exact for fields whose
  // discontinuities are flat (hyperplanes): the section integral then has kinks
  // only where a discontinuity passes through an edge of the section, i.e.
  // where the lines along `axis` through the corners of the remaining face
  // cross it.  Fields with curved discontinuities override this to add the
  // points where a discontinuity is tangent to a section (e.g. x0 ± r for a
  // circle), where the section integral has a square-root singularity.
  virtual std::vector<double> section_breaks(const Point<dim>& x0, int axis,
                                             const Box<dim>& cell,
                                             double t) const {
    std::vector<double> out;
    const int free_axes = dim - 1 - axis;
    for (int corner = 0; corner < (1 << free_axes); ++corner) {
      Point<dim> line = x0;
      for (int j = 0; j < free_axes; ++j) {
        const int ax = axis + 1 + j;
        line[ax] = (corner >> j) & 1 ? cell.hi[ax] : cell.lo[ax];
      }
      const auto b = breaks(line, axis, cell.lo[axis], cell.hi[axis], t);
      out.insert(out.end(), b.begin(), b.end());
    }
    return out;  // the caller sorts and removes duplicates
  }
};

}  // namespace sphconv::reference
