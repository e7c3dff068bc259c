// An axis-aligned box [lo, hi] with optionally periodic axes: the domain of
// this library's interval and box scenes, and the bounding box of the others.
#pragma once

#include <array>
#include <cmath>

#include "lib/method/vector.hpp"

namespace sphconv {

template <int dim>
struct PeriodicBox {
  Vec<dim> lo = Vec<dim>::Zero();
  Vec<dim> hi = Vec<dim>::Ones();
  std::array<bool, dim> periodic{};

  Vec<dim> length() const { return hi - lo; }
  double volume() const { return length().prod(); }

  // b − a, by the minimum image on periodic axes.
  Vec<dim> displacement(const Vec<dim>& a, const Vec<dim>& b) const {
    Vec<dim> d = b - a;
    for (int i = 0; i < dim; ++i)
      if (periodic[i]) {
        const double L = hi[i] - lo[i];
        d[i] -= L * std::round(d[i] / L);
      }
    return d;
  }

  // x brought back into [lo, hi) on periodic axes.
  Vec<dim> wrap(Vec<dim> x) const {
    for (int i = 0; i < dim; ++i) x[i] = wrap_coordinate(i, x[i]);
    return x;
  }
  // Coordinate i of wrap(x), for loops that store it in place (a Vec
  // returned by wrap and copied whole is read back as a vector from its
  // elements' stores: a store-forwarding stall, most of a translation step).
  double wrap_coordinate(int i, double v) const {
    if (!periodic[i]) return v;
    const double L = hi[i] - lo[i];
    v -= L * std::floor((v - lo[i]) / L);
    if (v >= hi[i]) v -= L;  // round-off at the top
    return v;
  }
};

}  // namespace sphconv
