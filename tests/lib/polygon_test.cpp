// Convex polygons: lattice cells clipped to the polygon are a quadrature rule
// of exact area; local coordinates; the forces model keeps a uniform state at
// rest to round-off (the cut-off zone covers every clipped cell, and the
// interior neighbourhoods are full lattices); the ghost model's corner images
// (19)/(20): the dihedral orbit at π/m corners, the quadrature defect of the
// extended rule with and without them, and a manufactured problem that
// converges for both models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lib/method/domain.hpp"
#include "lib/method/particles.hpp"
#include "lib/harness/run.hpp"
#include "lib/harness/scene.hpp"
#include "lib/method/solver.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

const std::vector<std::vector<double>> kTriangle{{0.0, 0.0}, {1.0, 0.0}, {0.3, 0.9}};
// Corner angles 90°, 45°, 45°: every corner is π/m (m = 2, 4, 4).
const std::vector<std::vector<double>> kRightIsosceles{{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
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

// A uniform state u = b = 0.6 under Burgers with V = (1, −0.4): the largest
// change after ten steps at cfl 0.9, and the model's equilibrium defect.
double uniform_drift(const std::vector<std::vector<double>>& poly, bool forces, double* defect, double h = 0.02,
                     double eps = 0.08, PolygonCorners corners = PolygonCorners::dihedral) {
  auto p = make_clipped_lattice<2>(poly, h);
  std::fill(p.u.begin(), p.u.end(), 0.6);
  SolverConfig<2> c;
  const PolygonDomain<2> shape(poly);
  c.box = shape.bounding_box();
  c.eps = eps;
  c.cfl = 0.9;
  c.velocity = std::make_shared<ConstantField<2>>(Vec<2>(1.0, -0.4));
  auto domain = std::make_shared<PolygonDomain<2>>(poly, corners);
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
    EXPECT_LT(uniform_drift(poly, true, &defect), 1e-13);
    EXPECT_LT(defect, 1e-11);
  }
}

TEST(Polygon, GhostCornerDefectIsMeasured) {
  // The triangle's angles (71.6°, 52.1°, 56.3°) are not π/m: its corners
  // keep the edge mirrors only, which do not fill the exterior wedges and
  // overlap at these acute corners; the extended rule (20) has an O(1/ε)
  // defect there and a uniform state drifts.  Recorded, not hidden.
  double defect = 0.0;
  const double drift = uniform_drift(kTriangle, false, &defect);
  EXPECT_GT(defect, 0.1);
  EXPECT_GT(drift, 1e-6);
  RecordProperty("triangle_ghost_defect", std::to_string(defect));
  RecordProperty("triangle_ghost_drift", std::to_string(drift));
}

// x reflected across the line through a and b, by the foot of the
// perpendicular (independent of the matrices PolygonDomain composes).
Vec<2> reflect(const Vec<2>& x, const Vec<2>& a, const Vec<2>& b) {
  const Vec<2> d = (b - a).normalized();
  return 2.0 * (a + (x - a).dot(d) * d) - x;
}

Vec<2> vertex(const std::vector<std::vector<double>>& poly, std::size_t i) {
  return Vec<2>(poly[i % poly.size()][0], poly[i % poly.size()][1]);
}

// dist(x, Ω) by brute force: 0 if x is left of every edge, else the nearest edge segment.
double distance_to(const std::vector<std::vector<double>>& poly, const Vec<2>& x) {
  bool inside = true;
  double d = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec<2> a = vertex(poly, i), b = vertex(poly, i + 1);
    inside = inside && (b[0] - a[0]) * (x[1] - a[1]) - (b[1] - a[1]) * (x[0] - a[0]) >= 0.0;
    const double s = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    d = std::min(d, (x - a - s * (b - a)).norm());
  }
  return inside ? 0.0 : d;
}

// The orbit of x under the group generated by the reflections across the two
// edge lines through vertex i: x closed under both reflections (points equal
// to 1e-12), by breadth-first search.
std::vector<Vec<2>> dihedral_orbit(const std::vector<std::vector<double>>& poly, std::size_t i, const Vec<2>& x) {
  const std::size_t m = poly.size();
  const Vec<2> V = vertex(poly, i), next = vertex(poly, i + 1), prev = vertex(poly, i + m - 1);
  std::vector<Vec<2>> orbit{x};
  for (std::size_t j = 0; j < orbit.size() && orbit.size() < 100; ++j)
    for (const Vec<2>& z : {reflect(orbit[j], V, next), reflect(orbit[j], V, prev)}) {
      bool known = false;
      for (const auto& o : orbit) known = known || (o - z).norm() < 1e-12;
      if (!known) orbit.push_back(z);
    }
  return orbit;
}

TEST(Polygon, CornerOrderIsPiOverM) {
  const PolygonDomain<2> r(kRightIsosceles);
  EXPECT_EQ(r.corner_order(0), 2);
  EXPECT_EQ(r.corner_order(1), 4);
  EXPECT_EQ(r.corner_order(2), 4);
  const PolygonDomain<2> equilateral({{0.0, 0.0}, {1.0, 0.0}, {0.5, std::sqrt(3.0) / 2.0}});
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(equilateral.corner_order(i), 3);
  const PolygonDomain<2> general(kTriangle);  // 71.6°, 52.1°, 56.3°
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(general.corner_order(i), 0);
  // Moving (0, 1) to (0, 1 + 1e-6) turns the 45° corner at (1, 0) by 5e-7 rad,
  // 6e-7 relative: beyond the 1e-9 tolerance.  The right angle stays.
  const PolygonDomain<2> near({{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0 + 1e-6}});
  EXPECT_EQ(near.corner_order(0), 2);
  EXPECT_EQ(near.corner_order(1), 0);
  EXPECT_EQ(near.corner_order(2), 0);
  EXPECT_THROW(PolygonDomain<2>({{0.0, 0.0}, {1.0}, {0.0, 1.0}}), std::invalid_argument);
}

// The ghost images of one particle, matched against the brute-force orbit:
// each image is a distinct orbit point other than x, an isometric copy
// (|det DM| = 1, w̃ = w in (20)), and carries b at the corner unless it is
// one of the two edge mirrors.
void expect_images_are(const std::vector<MirrorImage<2>>& images, const std::vector<Vec<2>>& expected,
                       const Vec<2>& corner, const std::string& what) {
  ASSERT_EQ(images.size(), expected.size()) << what;
  std::vector<int> hits(expected.size(), 0);
  std::size_t at_corner = 0;
  for (const auto& im : images) {
    EXPECT_EQ(im.jacobian, 1.0) << what;
    for (std::size_t j = 0; j < expected.size(); ++j) hits[j] += (im.x - expected[j]).norm() < 1e-12;
    at_corner += (im.xbar - corner).norm() == 0.0;
  }
  for (std::size_t j = 0; j < expected.size(); ++j)
    EXPECT_EQ(hits[j], 1) << what << ": orbit point " << expected[j].transpose();
  EXPECT_GE(at_corner + 2, images.size()) << what;  // all but the (at most two) edge mirrors
}

TEST(Polygon, CornerImagesAreTheDihedralOrbit) {
  const PolygonDomain<2> d(kRightIsosceles);
  const PolygonDomain<2> edges_only(kRightIsosceles, PolygonCorners::edge_mirrors_only);
  const double pi = 3.14159265358979323846, radius = 0.3;
  // Particles 0.05 from each corner, at an angle inside its wedge that lies
  // on no mirror line: the whole orbit (2m points) is within reach, so the
  // images are its 2m − 1 points other than x: 3 at the right angle (the two
  // compositions R_1R_2 = R_2R_1 give one point), 7 at 45°.
  const double angle[3] = {50.0, 160.0, 290.0};  // degrees, inside the wedges at (0,0), (1,0), (0,1)
  const std::size_t count[3] = {3, 7, 7};
  std::vector<MirrorImage<2>> images;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec<2> V = vertex(kRightIsosceles, i);
    const Vec<2> x = V + 0.05 * Vec<2>(std::cos(angle[i] * pi / 180.0), std::sin(angle[i] * pi / 180.0));
    ASSERT_EQ(distance_to(kRightIsosceles, x), 0.0);
    std::vector<Vec<2>> orbit = dihedral_orbit(kRightIsosceles, i, x);
    ASSERT_EQ(orbit.size(), count[i] + 1);
    orbit.erase(orbit.begin());
    images.clear();
    d.mirror_images(x, radius, images);
    expect_images_are(images, orbit, V, "corner " + std::to_string(i));
    images.clear();
    edges_only.mirror_images(x, radius, images);
    EXPECT_EQ(images.size(), 2u) << "edge mirrors only, corner " << i;
  }
  // Farther out (0.3 from the 45° corner, radius 0.25) only the orbit points
  // within reach of Ω are images: a proper subset, more than the edge mirrors.
  {
    const Vec<2> V = vertex(kRightIsosceles, 1);
    const Vec<2> x = V + 0.3 * Vec<2>(std::cos(170.0 * pi / 180.0), std::sin(170.0 * pi / 180.0));
    std::vector<Vec<2>> within;
    for (const auto& z : dihedral_orbit(kRightIsosceles, 1, x))
      if ((z - x).norm() > 1e-12 && distance_to(kRightIsosceles, z) < 0.25) within.push_back(z);
    EXPECT_GT(within.size(), 2u);
    EXPECT_LT(within.size(), 7u);
    images.clear();
    d.mirror_images(x, 0.25, images);
    expect_images_are(images, within, V, "0.3 from the 45° corner");
  }
  // A corner of the general triangle keeps its two edge mirrors only.
  {
    const PolygonDomain<2> g(kTriangle);
    images.clear();
    g.mirror_images(Vec<2>(0.03, 0.02), radius, images);
    EXPECT_EQ(images.size(), 2u);
  }
}

// The ghost quadrature defect of the extended rule (20),
// max_k |Σ_{l∈K∪G} w̃_l ∇ζ^ε(x_k − x_l)|, at the theory-regime points of the
// defect studies, ε = 0.16 (h/0.04)^0.4.  Measured (Release, wendland-c2):
//
//                          h = 0.04   h = 0.02
//   right isosceles, edge mirrors only   8.64     11.9     O(1/ε): the 45° wedges overlap
//   right isosceles, dihedral corners    0.204    0.094
//   general triangle (no π/m corner)     8.27     11.8     either treatment
//
// What the dihedral corners leave is the defect of the half cells clipped
// along the hypotenuse (their centroids and mirrors are not lattice points),
// O(h³/ε⁴), the same size away from the corners (0.18 at h = 0.04).
TEST(Polygon, DihedralCornersRemoveTheGhostCornerDefect) {
  double previous_with = 0.0, previous_without = 0.0;
  for (double h : {0.04, 0.02}) {
    const double eps = 0.16 * std::pow(h / 0.04, 0.4);
    double with = 0.0, without = 0.0, general_with = 0.0, general_without = 0.0;
    const double drift_with = uniform_drift(kRightIsosceles, false, &with, h, eps, PolygonCorners::dihedral);
    const double drift_without =
        uniform_drift(kRightIsosceles, false, &without, h, eps, PolygonCorners::edge_mirrors_only);
    uniform_drift(kTriangle, false, &general_with, h, eps, PolygonCorners::dihedral);
    uniform_drift(kTriangle, false, &general_without, h, eps, PolygonCorners::edge_mirrors_only);
    const std::string at = "h = " + std::to_string(h);
    // No π/m corner: the corner images must change nothing, to the bit.
    EXPECT_EQ(general_with, general_without) << at;
    // Both corner defects without the images are O(1/ε) (measured ratio 0.96, 0.99).
    EXPECT_GT(general_with, 0.5 * without) << at;
    // Measured ratio 0.024 (h = 0.04) and 0.008 (h = 0.02); 0.05 is twice the
    // larger.  One missing image next to a corner particle already leaves
    // w |∇ζ^ε| ≈ h² · 1.7 σ/ε³ ≈ 1.5 at h = 0.04: well above 0.05 × 8.6.
    EXPECT_LT(with, 0.05 * without) << at;
    // The drift of a uniform state follows the defect (for u = b it is
    // τ f(u) V·Σ 2 w̃ A, linear in it).
    // Measured ratio 0.009 and 0.0023; 0.02 is about twice the larger.
    EXPECT_LT(drift_with, 0.02 * drift_without) << at;
    if (previous_with > 0.0) {
      // The remaining O(h³/ε⁴) defect falls (predicted ratio 0.38, measured
      // 0.46); the O(1/ε) one grows as ε → 0.
      EXPECT_LT(with, 0.7 * previous_with);
      EXPECT_GT(without, previous_without);
    }
    previous_with = with, previous_without = without;
    RecordProperty("defect_dihedral_h" + std::to_string(h), std::to_string(with));
    RecordProperty("defect_edges_only_h" + std::to_string(h), std::to_string(without));
    RecordProperty("defect_general_h" + std::to_string(h), std::to_string(general_with));
    RecordProperty("drift_dihedral_h" + std::to_string(h), std::to_string(drift_with));
    RecordProperty("drift_edges_only_h" + std::to_string(h), std::to_string(drift_without));
    std::printf("h = %g eps = %.4f: defect dihedral %.4g, edge mirrors only %.4g, general %.4g; drift %.3g vs %.3g\n",
                h, eps, with, without, general_with, drift_with, drift_without);
  }
}

// A manufactured problem (reference/'s manufactured: u = 0.5 + 0.25
// sin(2π(x − t)) cos(πy), Burgers with V = sin(2πx) e_0 and the source that
// makes u exact, b = u on ∂Ω) on the right isosceles triangle, theory regime
// ε = 0.16 (h/0.04)^0.4, κ' = ε.  The coarse pair h = 0.08, 0.04 keeps the run
// short: the clipped-cell quadrature of the initial values and norms costs
// ~100× a box cell (h = 0.02 takes over a minute; the studies
// polygon-manufactured-{forces,ghost} go further).
TEST(Polygon, ManufacturedTriangleProblemConvergesForBothModels) {
  for (const std::string method : {"forces", "ghost"}) {
    double previous = 0.0, previous_loc = 0.0;
    for (double h : {0.08, 0.04}) {
      const RunResult r =
          test_scenes::run_manufactured("shape = \"polygon\"\nvertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]", method, h);
      ASSERT_TRUE(r.errors);
      std::printf("%s h = %g: L1 %.4g, L1_loc %.4g\n", method.c_str(), h, r.errors->l1, r.errors->l1_loc);
      RecordProperty(method + "_l1_h" + std::to_string(h), std::to_string(r.errors->l1));
      // From h = 0.08 to 0.04 ε shrinks by 2^-0.4 = 0.758; a factor 0.9 asks
      // for an L¹ rate in ε above 0.38 (measured ratios: forces 0.81 on Ω,
      // 0.53 on K_0.1; ghosts 0.73 and 0.64; the studies' rates in ε are
      // 0.78 and 1.0 on Ω).
      if (previous > 0.0) {
        EXPECT_LT(r.errors->l1, 0.9 * previous) << method;
        EXPECT_LT(r.errors->l1_loc, 0.9 * previous_loc) << method;
      }
      previous = r.errors->l1, previous_loc = r.errors->l1_loc;
    }
  }
}

TEST(Polygon, SceneSelectsTheCornerImagesAndRejectsTheKeyElsewhere) {
  // [boundary] corners: the scene-level switch between the dihedral corner
  // images and the edge-mirrors-only variant; the run's equilibrium defect
  // is the measured difference (0.20 vs 8.6 at h = 0.04 on this triangle).
  const std::string scene = R"(dimension = 2
t_end = 0.01
[domain]
shape = "polygon"
vertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
[model]
flux = "linear"
velocity = [1.0, 0.5]
[initial]
kind = "constant"
value = 1.0
[boundary]
method = "ghost"
data = "constant"
value = 1.0
[discretization]
h = 0.04
eps = 0.16
)";
  double defect[2];
  for (int i = 0; i < 2; ++i)
    defect[i] = test_scenes::run_scene_text(scene, i == 1 ? std::vector<std::string>{"boundary.corners=\"edge-mirrors\""}
                                                      : std::vector<std::string>{}, "<corners>")
                    .equilibrium_defect;
  EXPECT_LT(defect[0], 0.05 * defect[1]);  // measured ratio 0.024
  EXPECT_GT(defect[1], 1.0);
  for (const std::string bad : {"boundary.corners=\"both\"", "boundary.method=\"forces\""}) {
    toml::table t = toml::parse(scene);
    apply_override(t, "boundary.corners=\"edge-mirrors\"", "<corners>");
    apply_override(t, bad, "<corners>");
    try {
      parse_scene(std::move(t), "<corners>");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("corners"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sphconv
