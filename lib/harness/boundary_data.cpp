#include "lib/harness/boundary_data.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lib/harness/cell_quadrature.hpp"

namespace sphconv {

namespace {

double param(const reference::Params& p, const std::string& key) {
  const auto it = p.find(key);
  if (it == p.end()) return std::numeric_limits<double>::quiet_NaN();
  return std::get<double>(it->second);
}

template <int dim>
BoundaryData<dim> ends(const Scene& s, double b_left, double b_right) {
  const double lo = s.domain.lo[0], hi = s.domain.hi[0];
  return [=](const Vec<dim>& xbar, double) {
    // Which end x̄ is at; NaN (no datum) makes the run's bounds and flux NaN and is caught as a blow-up.
    return std::abs(xbar[0] - lo) <= std::abs(xbar[0] - hi) ? b_left : b_right;
  };
}

}  // namespace

template <int dim>
BoundaryData<dim> make_boundary_data(const Scene& s, std::shared_ptr<const reference::Field<dim>> exact) {
  const auto& d = s.boundary.data;
  if (d.kind == "constant") {
    const double v = param(d.params, "value");
    return [v](const Vec<dim>&, double) { return v; };
  }
  if (d.kind == "ends") return ends<dim>(s, param(d.params, "b_left"), param(d.params, "b_right"));
  if (d.kind == "problem" && s.exact && s.exact->kind == "boundary-riemann") {
    const double bl = param(s.exact->params, "b_left"), br = param(s.exact->params, "b_right");
    if (std::isnan(bl) || std::isnan(br))
      throw SceneError(s.file + ": [boundary] data: the boundary-riemann problem gives a datum at one end only; "
                                "give both (b_left and b_right in [exact]) or use data = \"ends\"");
    return ends<dim>(s, bl, br);
  }
  if (!exact) throw SceneError(s.file + ": [boundary] data: \"" + d.kind + "\" needs an [exact] solution");
  return [exact](const Vec<dim>& xbar, double t) { return (*exact)(to_reference_point(xbar), t); };
}

template BoundaryData<1> make_boundary_data(const Scene&, std::shared_ptr<const reference::Field<1>>);
template BoundaryData<2> make_boundary_data(const Scene&, std::shared_ptr<const reference::Field<2>>);
template BoundaryData<3> make_boundary_data(const Scene&, std::shared_ptr<const reference::Field<3>>);

}  // namespace sphconv
