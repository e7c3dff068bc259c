// Reading Problem::domain: the shapes of the scene's [domain] table.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reference/catalogue.hpp"
#include "reference/field.hpp"

namespace sphconv::reference {

struct DomainShape {
  std::string shape;                 // interval | box | disc | ball | polygon
  std::vector<double> lo, hi;        // interval, box
  std::vector<double> center;        // disc (2), ball (3)
  double radius = 0.0;               // disc, ball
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
// The ball of `radius` about (cx, cy, cz) (3D).
inline DomainShape ball_shape(double cx, double cy, double cz, double radius) {
  DomainShape d;
  d.shape = "ball";
  d.center = {cx, cy, cz};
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
