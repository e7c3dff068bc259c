// Reading Problem::domain: the shapes of the scene's [domain] table.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/field.hpp"

namespace sphconv::reference {

struct DomainShape {
  std::string shape;                 // interval | box | disc | polygon
  std::vector<double> lo, hi;        // interval, box
  std::vector<double> center;        // disc
  double radius = 0.0;               // disc
  std::vector<double> vertices;      // polygon: x0, y0, x1, y1, ...
};

// The disc of `radius` about (cx, cy), and the polygon with vertices
// (x0, y0, x1, y1, ...): the shapes cell quadrature clips by.
inline DomainShape disc_shape(double cx, double cy, double radius) {
  DomainShape d;
  d.shape = "disc";
  d.center = {cx, cy};
  d.radius = radius;
  return d;
}
inline DomainShape polygon_shape(std::vector<double> vertices) {
  DomainShape d;
  d.shape = "polygon";
  d.vertices = std::move(vertices);
  return d;
}

// Validates the domain spec for dimension dim (keys "shape" and "periodic",
// if lib/ leaves them in the table, are tolerated).
DomainShape read_domain(const Spec& domain, int dim);

template <int dim>
Box<dim> domain_box(const DomainShape& d) {
  Box<dim> b;
  for (int i = 0; i < dim; ++i) b.lo[i] = d.lo[i], b.hi[i] = d.hi[i];
  return b;
}

}  // namespace sphconv::reference
