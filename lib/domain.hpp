// Bounded domains: the local coordinates (x̄, y) of (15) — distance y to ∂Ω,
// projection x̄ and outward normal n(x̄) — and the mirror images of (19) that
// ghost particles are built from.
#pragma once

#include <memory>
#include <vector>

#include "lib/box.hpp"

namespace sphconv {

template <int dim>
struct BoundaryPoint {
  double y = 0.0;          // distance from x to ∂Ω (≥ 0 inside)
  Vec<dim> xbar;           // the projection of x on ∂Ω
  Vec<dim> normal;         // outward unit normal at x̄
};

// A ghost image of a real particle: where it sits, the factor |det DM| that
// multiplies the real weight (20), and the boundary point whose datum it
// carries (39).
template <int dim>
struct MirrorImage {
  Vec<dim> x;
  double jacobian = 1.0;
  Vec<dim> xbar;
};

template <int dim>
class Domain {
 public:
  virtual ~Domain() = default;
  // The box that holds Ω (periodic axes, if any, are periodic for neighbours).
  virtual const PeriodicBox<dim>& bounding_box() const = 0;
  virtual double volume() const = 0;
  // (15) for a point of Ω.
  virtual BoundaryPoint<dim> nearest_boundary(const Vec<dim>& x) const = 0;
  // The images of x within `radius` of Ω (19); none when x is farther than
  // `radius` from ∂Ω.
  virtual void mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const = 0;
  // A point outside Ω (a ghost pair's midpoint) mapped back by M^-1 (39).
  virtual Vec<dim> fold_back(const Vec<dim>& x) const = 0;
};

// A box whose non-periodic faces are walls.  Mirrors are reflections across
// each wall within reach (|det DM| = 1); near an edge or corner the image
// across every combination of the walls within reach is added too, so that
// the reflected lattice fills the corner exactly as it fills the side — the
// extended rule (20) of a lattice is then again a lattice and its quadrature
// defect vanishes.  A corner image carries the datum at the corner point (the
// projection of x on the intersection of those walls).
template <int dim>
class BoxDomain final : public Domain<dim> {
 public:
  explicit BoxDomain(const PeriodicBox<dim>& box) : box_(box) {}
  const PeriodicBox<dim>& bounding_box() const override { return box_; }
  double volume() const override { return box_.volume(); }
  BoundaryPoint<dim> nearest_boundary(const Vec<dim>& x) const override;
  void mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const override;
  Vec<dim> fold_back(const Vec<dim>& x) const override;

 private:
  PeriodicBox<dim> box_;
};

// A disc of radius R about c (2D), a curved wall.  The mirror of (19) is
// M(x) = x̄ + y n = c + (2R − r)(x − c)/r with r = |x − c|; its Jacobian at the
// real particle is |det DM| = (2R − r)/r (the radial factor is 1, the
// tangential one (2R − r)/r), so a ghost's weight is w (2R − r)/r (20).
template <int dim>
class DiscDomain final : public Domain<dim> {
 public:
  DiscDomain(const Vec<dim>& center, double radius);
  const PeriodicBox<dim>& bounding_box() const override { return box_; }
  double volume() const override;
  BoundaryPoint<dim> nearest_boundary(const Vec<dim>& x) const override;
  void mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const override;
  Vec<dim> fold_back(const Vec<dim>& x) const override;
  const Vec<dim>& center() const { return c_; }
  double radius() const { return R_; }

 private:
  Vec<dim> c_;
  double R_;
  PeriodicBox<dim> box_;
};

// A convex polygon (2D), vertices counter-clockwise: the intersection of the
// half-planes n_i·x ≤ c_i of its edges, so y = min_i (c_i − n_i·x) and x̄ is
// the foot on the nearest edge.  Ghosts: each particle within reach of an
// edge line is mirrored across that line (|det DM| = 1), carrying b at its
// foot.  Corners: no further images — for a corner angle other than 90° the
// two reflections do not tile the exterior wedge, so the wedge is left empty
// (a right-angled corner of a box does get its point reflection, see
// BoxDomain).  The extended rule then has a defect near corners, which is
// measured (equilibrium_defect), not assumed zero.
template <int dim>
class PolygonDomain final : public Domain<dim> {
 public:
  // Throws std::invalid_argument unless the vertices form a convex
  // counter-clockwise polygon (and dim == 2).
  explicit PolygonDomain(const std::vector<std::vector<double>>& vertices);
  const PeriodicBox<dim>& bounding_box() const override { return box_; }
  double volume() const override { return area_; }
  BoundaryPoint<dim> nearest_boundary(const Vec<dim>& x) const override;
  void mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const override;
  Vec<dim> fold_back(const Vec<dim>& x) const override;
  // The polygon shrunk by δ (the edges moved inward): K_δ of the Lᵖ_loc norms.
  std::vector<std::vector<double>> offset_vertices(double delta) const;

 private:
  std::vector<Vec<dim>> v_, n_;  // vertices, outward unit normals of edge i = (v_i, v_{i+1})
  std::vector<double> c_;        // n_i·x = c_i on edge i
  double area_ = 0.0;
  PeriodicBox<dim> box_;
};

}  // namespace sphconv
