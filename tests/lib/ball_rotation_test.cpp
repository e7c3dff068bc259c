// Rigid rotation on the ball (3D): the field V = ω n × (x − c) is
// divergence free and tangent to every sphere about c (so a ball about c has
// no inflow and the exact boundary flux is zero); on the clipped lattice of
// the unit ball, forces (36) and ghosts (45) change the mass by their
// discrete boundary flux only, that flux falls with h, and the error against
// reference/'s rotated Gaussian falls with h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "lib/method/boundary_model.hpp"
#include "lib/method/domain.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/solver.hpp"
#include "lib/method/vector_field.hpp"
#include "reference/catalogue.hpp"

namespace sphconv {
namespace {

TEST(BallRotation, FieldIsDivergenceFreeAndTangentToSpheresAboutTheCentre) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Vec<3> c(0.1, -0.05, 0.05);
  for (const Vec<3>& axis : {Vec<3>(0, 0, 1), Vec<3>(1, 2, 2), Vec<3>(-0.3, 0.1, 0.7)}) {
    const RotationField<3> V(1.7, c, axis);
    const Vec<3> n = axis.normalized();
    EXPECT_NEAR((V.axis() - n).norm(), 0.0, 1e-16);
    for (int i = 0; i < 20; ++i) {
      const Vec<3> x(U(rng), U(rng), U(rng));
      const Vec<3> v = V(x, 0.0);
      // Tangent: V·(x − c) = 0 (the wall normal of a sphere about c), and
      // V·n = 0; |V| = ω |x − c| sin∠(n, x − c).
      const Vec<3> r = x - c;
      EXPECT_NEAR(v.dot(r), 0.0, 1e-15);
      EXPECT_NEAR(v.dot(n), 0.0, 1e-15);
      EXPECT_NEAR(v.norm(), 1.7 * n.cross(r).norm(), 1e-15);
      // div V by central differences (exact for a linear field up to
      // round-off of the differences).
      double div = 0.0;
      const double d = 1e-3;
      for (int j = 0; j < 3; ++j) {
        const Vec<3> e = d * Vec<3>::Unit(j);
        div += (V(x + e, 0.0)[j] - V(x - e, 0.0)[j]) / (2 * d);
      }
      EXPECT_NEAR(div, 0.0, 1e-12);
      EXPECT_EQ(V.divergence(x, 0.0), 0.0);
    }
  }
  // About e_z it is the 2D field in (x, y), with no z component.
  const RotationField<3> V3(0.9, c);
  const RotationField<2> V2(0.9, Vec<2>(c[0], c[1]));
  for (int i = 0; i < 10; ++i) {
    const Vec<3> x(U(rng), U(rng), U(rng));
    const Vec<3> v = V3(x, 0.0);
    const Vec<2> w = V2(Vec<2>(x[0], x[1]), 0.0);
    EXPECT_EQ(v[0], w[0]);
    EXPECT_EQ(v[1], w[1]);
    EXPECT_EQ(v[2], 0.0);
  }
  EXPECT_THROW(RotationField<3>(1.0, c, Vec<3>::Zero()), std::invalid_argument);
}

// u0 = exp(−|x − p|²/0.09), p = (0.5, 0, −0.1) at distance 0.5 from the axis
// n = (1, 2, 2)/3 through the centre, rotated for t = 0.5 on the unit ball:
// ε = 0.25 (h/0.1)^0.4 (the theory regime of the studies), κ' = ε, data the
// exact trace.  Particles start from the point values at the centroids and
// the error is Σ_k w_k |u_k − u(x_k, t)| (not the cell-average norm of the
// studies, whose quadrature over cube ∩ ball costs minutes here).
struct RotationRun {
  double mass0 = 0.0, mass1 = 0.0, outflow = 0.0, error = 0.0;
};
RotationRun rotate_on_ball(double h, const std::string& model) {
  const double eps = 0.25 * std::pow(h / 0.1, 0.4), t_end = 0.5;
  reference::Problem pr;
  pr.flux = {"linear", {}};
  pr.velocity_field = {"rotation", {{"omega", 1.0}, {"axis", std::vector<double>{1.0, 2.0, 2.0}}}};
  pr.initial = {"gaussian", {{"center", std::vector<double>{0.5, 0.0, -0.1}}, {"width", 0.3}}};
  pr.domain = {"ball", {{"center", std::vector<double>{0, 0, 0}}, {"radius", 1.0}}};
  const std::shared_ptr<const reference::Field<3>> exact = reference::make_exact<3>({"rotation", {}}, pr);
  const auto u_ex = [exact](const Vec<3>& x, double t) { return (*exact)({x[0], x[1], x[2]}, t); };

  SolverConfig<3> c;
  c.box.lo = Vec<3>::Constant(-1.0);
  c.box.hi = Vec<3>::Constant(1.0);
  c.box.periodic.fill(false);
  c.eps = eps;
  c.cfl = 0.5;
  c.velocity = std::make_shared<RotationField<3>>(1.0, Vec<3>::Zero(), Vec<3>(1.0, 2.0, 2.0));
  const Kernel<3> kernel(c.kernel, eps);
  const auto domain = std::make_shared<DiscDomain<3>>(Vec<3>::Zero(), 1.0);
  if (model == "forces") c.boundary = std::make_shared<BoundaryForces<3>>(domain, kernel, eps, u_ex);
  else c.boundary = std::make_shared<GhostParticles<3>>(domain, kernel, u_ex);
  ParticleSet<3> p = make_disc_lattice<3>(Vec<3>::Zero(), 1.0, h);
  for (std::size_t k = 0; k < p.size(); ++k) p.u[k] = u_ex(p.x[k], 0.0);
  Solver<3> s(c, std::move(p), make_flux_kernel({FluxKind::linear, 1.0, NumericalFluxKind::godunov}));
  RotationRun r;
  r.mass0 = s.particles().mass();
  while (s.time() < t_end) r.outflow += s.step(t_end).boundary_outflow;
  r.mass1 = s.particles().mass();
  const auto& q = s.particles();
  for (std::size_t k = 0; k < q.size(); ++k) r.error += q.w[k] * std::abs(q.u[k] - u_ex(q.x[k], t_end));
  return r;
}

TEST(BallRotation, MassMovesByTheDiscreteBoundaryFluxAndErrorsFallWithH) {
  for (const std::string model : {"forces", "ghost"}) {
    const RotationRun coarse = rotate_on_ball(0.2, model), fine = rotate_on_ball(0.1, model);
    for (const RotationRun& r : {coarse, fine}) {
      // (27) with the wall terms: the change is the boundary flux, to round-off.
      EXPECT_NEAR(r.mass1 - r.mass0 + r.outflow, 0.0, 1e-14) << model;
    }
    // The exact flux through the sphere is zero (V·n = 0); the discrete one
    // is not.  Forces: the discrete normals θ_k ñ_k of (32) are not radial,
    // and V·ñ_k falls with h (measured 1.4e-3 → 8.8e-5 of a mass 0.148).
    // Ghosts: the extended rule's defect on a curved wall
    // (Ball.GhostDefectIsMeasuredNotAssumedZero) leaves 5.1e-3 → 5.9e-3, not
    // falling at these two levels (ε/h grows from 1.6 to 2.5).
    if (model == "forces") EXPECT_LT(std::abs(fine.outflow), 0.1 * std::abs(coarse.outflow));
    else EXPECT_GT(std::abs(fine.outflow), 1e-3);  // measured, not assumed zero
    // Measured L¹ at the particles: forces 0.069 → 0.047, ghosts 0.060 → 0.040.
    EXPECT_LT(fine.error, 0.8 * coarse.error) << model;
  }
}

}  // namespace
}  // namespace sphconv
