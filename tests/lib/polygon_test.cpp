// Convex polygons: lattice cells clipped to the polygon are a quadrature rule
// of exact area; local coordinates; the forces model keeps a uniform state at
// rest to round-off (the cut-off zone covers every clipped cell, and the
// interior neighbourhoods are full lattices); the ghost model's corner defect
// (no wedge images at non-right angles) is measured.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/domain.hpp"
#include "lib/particles.hpp"
#include "lib/solver.hpp"

namespace sphconv {
namespace {

const std::vector<std::vector<double>> kTriangle{{0.0, 0.0}, {1.0, 0.0}, {0.3, 0.9}};
const std::vector<std::vector<double>> kPentagon{{0.0, 0.0}, {1.0, -0.2}, {1.4, 0.6}, {0.7, 1.1}, {-0.1, 0.7}};

double shoelace(const std::vector<std::vector<double>>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += 0.5 * (p[0] * q[1] - q[0] * p[1]);
  }
  return a;
}

TEST(Polygon, ClippedLatticeIsARuleOfExactArea) {
  for (const auto& poly : {kTriangle, kPentagon})
    for (double h : {0.05, 0.013}) {
      const auto p = make_clipped_lattice<2>(poly, h);
      // round-off of N clipped areas summed: a few ulp each
      EXPECT_NEAR(p.total_weight(), shoelace(poly), 4.0 * p.size() * 1.1e-16 * shoelace(poly));
      const PolygonDomain<2> d(poly);
      for (const auto& x : p.x) EXPECT_GE(d.nearest_boundary(x).y, -1e-14);  // centroids lie inside
    }
}

TEST(Polygon, RejectsNonConvexOrClockwise) {
  EXPECT_THROW(PolygonDomain<2>({{0, 0}, {0.3, 0.9}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(PolygonDomain<2>({{0, 0}, {1, 0}, {0.5, 0.1}, {1, 1}, {0, 1}}), std::invalid_argument);
}

TEST(Polygon, LocalCoordinatesAndOffset) {
  const PolygonDomain<2> d(kTriangle);
  const auto b = d.nearest_boundary(Vec<2>(0.5, 0.1));
  EXPECT_NEAR(b.y, 0.1, 1e-15);
  EXPECT_NEAR((b.normal - Vec<2>(0.0, -1.0)).norm(), 0.0, 1e-15);
  // The offset polygon's edges are δ inside: its area is |Ω| − δ P + δ² Σ cot-terms > 0, and each
  // of its vertices is at distance δ from the two edges it joins.
  for (const auto& v : d.offset_vertices(0.05)) EXPECT_NEAR(d.nearest_boundary(Vec<2>(v[0], v[1])).y, 0.05, 1e-14);
}

template <class Model>
double uniform_drift(const std::vector<std::vector<double>>& poly, bool forces, double* defect) {
  auto p = make_clipped_lattice<2>(poly, 0.02);
  std::fill(p.u.begin(), p.u.end(), 0.6);
  SolverConfig<2> c;
  const PolygonDomain<2> shape(poly);
  c.box = shape.bounding_box();
  c.eps = 0.08;
  c.cfl = 0.9;
  c.velocity = std::make_shared<ConstantField<2>>(Vec<2>(1.0, -0.4));
  auto domain = std::make_shared<PolygonDomain<2>>(poly);
  auto b = [](const Vec<2>&, double) { return 0.6; };
  std::shared_ptr<BoundaryModel<2>> model;
  if (forces) model = std::make_shared<BoundaryForces<2>>(domain, Kernel<2>(c.kernel, c.eps), 0.08, b);
  else model = std::make_shared<GhostParticles<2>>(domain, Kernel<2>(c.kernel, c.eps), b);
  c.boundary = model;
  Solver<2> s(c, p, make_flux_kernel({FluxKind::burgers, 1.0, NumericalFluxKind::godunov}));
  *defect = model->equilibrium_defect();
  for (int n = 0; n < 10; ++n) s.step(1e9);
  double drift = 0.0;
  for (double u : s.particles().u) drift = std::max(drift, std::abs(u - 0.6));
  return drift;
}

TEST(Polygon, ForcesKeepAUniformStateAtRest) {
  double defect = 0.0;
  for (const auto& poly : {kTriangle, kPentagon}) {
    EXPECT_LT(uniform_drift<void>(poly, true, &defect), 1e-13);
    EXPECT_LT(defect, 1e-11);
  }
}

TEST(Polygon, GhostCornerDefectIsMeasured) {
  // The mirrored layer does not fill the exterior wedges of non-right
  // corners, and overlaps itself at acute ones: the extended rule (20) has
  // an O(1/ε) defect there and a uniform state drifts.  Recorded, not hidden.
  double defect = 0.0;
  const double drift = uniform_drift<void>(kTriangle, false, &defect);
  EXPECT_GT(defect, 0.1);
  EXPECT_GT(drift, 1e-6);
  RecordProperty("triangle_ghost_defect", std::to_string(defect));
  RecordProperty("triangle_ghost_drift", std::to_string(drift));
}

}  // namespace
}  // namespace sphconv
