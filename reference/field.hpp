// A piecewise-smooth function of (x, t) whose discontinuities are known exactly.
//
// This is the yardstick the studies measure lib/ against, so reference/ depends
// on nothing in lib/: a defect in the scheme cannot hide in its own reference.
#pragma once

#include <algorithm>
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

  // Lines in any direction: the s in the open interval (a, b) at which
  // s -> u(p + s d, t) jumps or has a kink, |d| = 1.  The default answers for
  // d = ±e_axis through breaks() and knows nothing otherwise: fields with
  // discontinuities override it (polar cells need it along their rays,
  // polygon-clipped cells along the polygon's edges: clipped.cpp).
  virtual std::vector<double> line_breaks(const Point<dim>& p,
                                          const Point<dim>& d, double a,
                                          double b, double t) const {
    for (int axis = 0; axis < dim; ++axis) {
      bool along = true;
      for (int i = 0; i < dim; ++i)
        if (i != axis && d[i] != 0.0) along = false;
      if (!along || (d[axis] != 1.0 && d[axis] != -1.0)) continue;
      const double sg = d[axis];
      const double lo = sg > 0 ? p[axis] + a : p[axis] - b;
      const double hi = sg > 0 ? p[axis] + b : p[axis] - a;
      std::vector<double> out;
      for (double x : breaks(p, axis, lo, hi, t)) out.push_back(sg * (x - p[axis]));
      if (sg < 0) std::reverse(out.begin(), out.end());
      return out;
    }
    return {};
  }

  // Arcs, for polar (ring) cells and disc-clipped cells in 2D: the θ in
  // (a, b) at which θ -> u(c + r (cos θ, sin θ), t) (coordinates 0 and 1)
  // jumps or has a kink.  The default (none) is right for smooth fields only.
  virtual std::vector<double> arc_breaks(const Point<dim>& c, double r,
                                         double a, double b, double t) const {
    (void)c, (void)r, (void)a, (void)b, (void)t;
    return {};
  }

  // The radii in (r0, r1) at which the arc integral r -> ∫ u over the arc of
  // radius r about c is not smooth although the cell's rays do not see it:
  // where a discontinuity is tangent to a circle about c, or a corner of one
  // lies on it.  The default (none) is right for smooth fields only.
  virtual std::vector<double> radial_breaks(const Point<dim>& c, double r0,
                                            double r1, double t) const {
    (void)c, (void)r0, (void)r1, (void)t;
    return {};
  }

  // Says that many evaluations at time t follow: the cell quadrature calls it
  // once before the cells of the initial averages or the error norms, so
  // that a field whose evaluation is a search can build per-time tables
  // (the periodic Lax–Oleinik solutions' foot grid, lax_oleinik.hpp).  Not
  // calling it changes values by round-off at most.  Called from one
  // thread, before the cells go to the others.
  virtual void prepare(double t) const { (void)t; }
};

// breaks() for a field whose line_breaks answers in every direction: the
// axis line through x0 is the line p + s e_axis with p = x0 but p[axis] = 0,
// so that its parameter s is the coordinate x_axis itself.
template <int dim>
std::vector<double> axis_breaks_from_lines(const Field<dim>& u, const Point<dim>& x0, int axis, double a,
                                           double b, double t) {
  Point<dim> p = x0, d{};
  p[axis] = 0.0;
  d[axis] = 1.0;
  return u.line_breaks(p, d, a, b, t);
}

}  // namespace sphconv::reference
