// Bounded domains: the local coordinates (x̄, y) of (15) — distance y to ∂Ω,
// projection x̄ and outward normal n(x̄) — and the mirror images of (19) that
// ghost particles are built from.
#pragma once

#include <memory>
#include <vector>

#include "lib/method/box.hpp"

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

// A disc of radius R about c (2D), or a ball (3D): a curved wall.  The
// mirror of (19) is M(x) = x̄ + y n = c + (2R − r)(x − c)/r with r = |x − c|;
// its Jacobian at the real particle is |det DM| = ((2R − r)/r)^(d−1) (the
// radial factor is 1, each of the d − 1 tangential ones (2R − r)/r), so a
// ghost's weight is w (2R − r)/r in 2D and w ((2R − r)/r)² in 3D (20).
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
// the foot on the nearest edge.
//
// Ghosts, the map M of (19) made piecewise: each particle within reach of an
// edge line is mirrored across that line (|det DM| = 1, so w̃ = w in (20)),
// carrying b at its foot on the edge.
//
// Corners.  At a vertex V whose interior angle is α = π/m for an integer
// m ≥ 2 (to 1e-9 relative), the two edge reflections R_1, R_2 generate the
// dihedral group D_m of order 2m, and the images g(W) of the corner's wedge W
// under its 2m elements tile the plane without overlap.  A particle x near V
// then gets every non-identity image g(x): R_1(x), R_2(x) are the edge mirrors
// above; the other 2m − 3 (m − 1 rotations about V by 2kα, m − 2 reflections
// across the lines through V at angles kα from an edge, k = 2..m−1) are the
// corner images.  Each is an isometry (|det DM| = 1, w̃ = w in (20)) and
// carries the datum at the corner, b(V) (the box's convention: the projection
// on the intersection of the walls), and only those within `radius` of Ω are
// kept.  For m = 2 this is the box's point reflection.  The extended rule (20)
// then fills the corner as the edge mirrors fill the side.  At any other angle
// the reflections do not tile the exterior wedge (they overlap at acute
// corners and leave a gap at obtuse ones): such corners keep the edge mirrors
// only, and the extended rule has an O(1/ε) defect there, measured
// (equilibrium_defect), not assumed zero.  No image is produced twice: the
// corner images are distinct group elements other than R_1, R_2, and an image
// that coincides with one from another vertex or a non-adjacent edge (possible
// only when two vertices are within reach of the same particle) is dropped.
//
// `corners = edge_mirrors_only` switches the corner images off everywhere
// (the treatment before them, kept to measure what they change).
enum class PolygonCorners { dihedral, edge_mirrors_only };

template <int dim>
class PolygonDomain final : public Domain<dim> {
 public:
  // Throws std::invalid_argument unless the vertices form a convex
  // counter-clockwise polygon (and dim == 2).
  explicit PolygonDomain(const std::vector<std::vector<double>>& vertices,
                         PolygonCorners corners = PolygonCorners::dihedral);
  const PeriodicBox<dim>& bounding_box() const override { return box_; }
  double volume() const override { return area_; }
  BoundaryPoint<dim> nearest_boundary(const Vec<dim>& x) const override;
  void mirror_images(const Vec<dim>& x, double radius, std::vector<MirrorImage<dim>>& out) const override;
  // Folds x into Ω by reflecting it, repeatedly, across the edge line it lies
  // farthest beyond: at a π/m corner this is g⁻¹ for the sector g(W) that
  // holds x (39); a point that has not landed in Ω after that goes to the
  // nearest point of ∂Ω.
  Vec<dim> fold_back(const Vec<dim>& x) const override;
  // The polygon shrunk by δ (the edges moved inward): K_δ of the Lᵖ_loc norms.
  std::vector<std::vector<double>> offset_vertices(double delta) const;
  // m if the interior angle at vertex i (where edges i−1 and i meet) is π/m,
  // m ≥ 2 (the corner gets the dihedral images, unless switched off), otherwise 0.
  int corner_order(std::size_t i) const { return corners_[i].m; }
  // x ∈ Ω (closed): n_i·x ≤ c_i for every edge.
  bool contains(const Vec<dim>& x) const;
  // The distance from x to Ω (0 inside).
  double distance(const Vec<dim>& x) const;

 private:
  struct Corner {
    int m = 0;                                          // α = π/m, or 0
    double sin_alpha = 0.0;
    std::vector<Eigen::Matrix<double, dim, dim>> maps;  // the 2m − 3 corner images, linear part about V
  };
  Vec<dim> nearest_on_edge(std::size_t i, const Vec<dim>& x) const;  // on the segment (v_i, v_{i+1})
  Vec<dim> nearest_on_boundary(const Vec<dim>& x) const;            // on ∂Ω
  std::vector<Vec<dim>> v_, n_;  // vertices, outward unit normals of edge i = (v_i, v_{i+1})
  std::vector<double> c_;        // n_i·x = c_i on edge i
  std::vector<Corner> corners_;  // at vertex i
  double area_ = 0.0;
  PeriodicBox<dim> box_;
};

}  // namespace sphconv
