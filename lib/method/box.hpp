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
    for (int i = 0; i < dim; ++i)
      if (periodic[i]) {
        const double L = hi[i] - lo[i];
        x[i] -= L * std::floor((x[i] - lo[i]) / L);
        if (x[i] >= hi[i]) x[i] -= L;  // round-off at the top
      }
    return x;
  }
};

}  // namespace sphconv
