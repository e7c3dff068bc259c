#include "reference/domain.hpp"

#include "reference/params.hpp"

namespace sphconv::reference {

DomainShape read_domain(const Spec& domain, int dim) {
  ParamReader r(domain.params);
  DomainShape d;
  d.shape = domain.kind.empty() ? r.string("shape", "") : domain.kind;
  if (r.has("shape")) (void)r.string("shape", "");
  if (r.has("periodic")) (void)domain.params.at("periodic");
  Params rest = domain.params;
  rest.erase("shape");
  rest.erase("periodic");
  ParamReader q(rest);
  if (d.shape == "interval" || d.shape == "box") {
    d.lo = q.vector("lo", dim);
    d.hi = q.vector("hi", dim);
    for (int i = 0; i < dim; ++i)
      if (!(d.hi[i] > d.lo[i])) throw ParameterError("hi", "hi > lo");
  } else if (d.shape == "disc") {
    if (dim != 2) throw ParameterError("shape", "a disc only in 2D");
    d.center = q.vector("center", 2, {0.0, 0.0});
    d.radius = q.positive("radius", 1.0);
  } else if (d.shape == "ball") {
    if (dim != 3) throw ParameterError("shape", "a ball only in 3D");
    d.center = q.vector("center", 3, {0.0, 0.0, 0.0});
    d.radius = q.positive("radius", 1.0);
  } else if (d.shape == "polygon") {
    if (dim != 2) throw ParameterError("shape", "a polygon only in 2D");
    d.vertices = q.vector("vertices");
    if (d.vertices.size() < 6 || d.vertices.size() % 2)
      throw ParameterError("vertices", "at least 3 vertices x0, y0, x1, y1, ...");
  } else {
    throw ParameterError("shape", "interval, box, disc, ball or polygon; not '" +
                                      d.shape + "'");
  }
  q.finish();
  return d;
}

}  // namespace sphconv::reference
