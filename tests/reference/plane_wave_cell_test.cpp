// Box cells of plane waves in 2D and 3D as 1D integrals (plane_wave_cell.hpp)
// against the iterated adaptive path on random cells: smooth parts, cells
// the shock crosses, cells where the level c crosses P, for ∫u and
// ∫|c − u|^p, p = 1, 2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/catalogue.hpp"
#include "reference/plane_wave_cell.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

// u0 = sin 2π(w·x), Burgers with F = (u²/2)(1, …, 1): the plane wave of the
// 1D Lax–Oleinik solution along w·x (the theory-2d-fine study for w = (1, 1)).
template <int dim>
std::unique_ptr<Field<dim>> sine_wave(const std::vector<double>& w) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = std::vector<double>(dim, 1.0);
  p.initial = {"sine", {{"wavenumber", w}}};
  p.domain = {"box", {{"lo", std::vector<double>(dim, 0.0)}, {"hi", std::vector<double>(dim, 1.0)}}};
  p.periodic = true;
  return make_exact<dim>({"lax-oleinik", {}}, p);
}

template <int dim>
double volume(const Box<dim>& b) {
  double v = 1.0;
  for (int i = 0; i < dim; ++i) v *= b.hi[i] - b.lo[i];
  return v;
}

// The adaptive path's own accuracy is kCellTolerance |B| (absolute); beyond
// it the paths must agree to 1e-10 relative.
template <int dim>
double tolerance(double v, const Box<dim>& b) {
  return 1e-10 * std::abs(v) + 10 * kCellTolerance * volume(b);
}

// Cells of widths h/2..3h/2 at random positions; some straddle the shock
// (counted in *shocked, the caller checks that some did).
template <int dim>
void compare(const Field<dim>& u, double t, double h, int cells, unsigned seed, double* shocked) {
  ASSERT_NE(PlaneWaveCells<dim>::of(u), nullptr);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 1.0), frac(0.0, 1.0);
  int near_shock = 0;
  for (int k = 0; k < cells; ++k) {
    Box<dim> b;
    for (int i = 0; i < dim; ++i) {
      b.lo[i] = pos(rng);
      b.hi[i] = b.lo[i] + h * (0.5 + frac(rng));
    }
    const double vol = volume(b);
    const double I = cell_integral<dim>(u, b, t), Ia = cell_integral_adaptive<dim>(u, b, t);
    EXPECT_NEAR(I, Ia, tolerance(Ia, b)) << "cell " << k;
    // c = the cell's average (P crosses it inside), the value at a corner,
    // and a value outside the cell's range.
    Point<dim> corner = b.lo;
    for (double c : {Ia / vol, u(corner, t), 2.0}) {
      const auto d = cell_deviations<dim>(u, b, t, c, {1.0, 2.0});
      for (int j = 0; j < 2; ++j) {
        const double a = cell_deviation_adaptive<dim>(u, b, t, c, j + 1.0);
        EXPECT_NEAR(d[j], a, tolerance(a, b)) << "cell " << k << " c " << c << " p " << j + 1;
      }
    }
    // A jump across the cell: the states at its lowest and highest corner
    // differ by more than the smooth variation over a cell.
    Point<dim> top = b.hi;
    if (std::abs(u(top, t) - u(corner, t)) > 0.3) ++near_shock;
  }
  *shocked = near_shock;
}

TEST(PlaneWaveCells, LaxOleinikSine2DMatchesAdaptivePath) {
  const auto u = sine_wave<2>({1.0, 1.0});
  double shocked = 0;
  compare<2>(*u, 0.5, 0.02, 30, 1, &shocked);
  compare<2>(*u, 0.0, 0.05, 20, 2, &shocked);
  // An oblique direction (kinks of L not symmetric).
  const auto v = sine_wave<2>({1.0, 2.0});
  compare<2>(*v, 0.3, 0.03, 40, 3, &shocked);
  // A negative component (the cell's lowest ξ at its upper corner on axis 1).
  const auto n = sine_wave<2>({2.0, -1.0});
  compare<2>(*n, 0.3, 0.03, 20, 7, &shocked);
  EXPECT_GT(shocked, 0);  // the random cells did meet the shock
}

TEST(PlaneWaveCells, LaxOleinikSine3DMatchesAdaptivePath) {
  const auto u = sine_wave<3>({1.0, 1.0, 1.0});
  double shocked = 0;
  compare<3>(*u, 0.5, 0.05, 2, 4, &shocked);
  const auto v = sine_wave<3>({1.0, 0.0, 2.0});  // one axis along which u is constant
  compare<3>(*v, 0.3, 0.05, 2, 5, &shocked);
}

// A Riemann plane wave: constant states each side of one jump, so c equal
// to a state gives ∫|c − u|^p over the other side only (c ≡ P on a piece).
TEST(PlaneWaveCells, RiemannPlaneWaveMatchesAdaptivePath) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0, 1.0};
  p.initial = {"riemann", {{"u_left", 1.0}, {"u_right", 0.0}, {"position", 0.4},
                           {"normal", std::vector<double>{0.6, 0.8}}}};
  const auto u = make_exact<2>({"riemann", {}}, p);
  double shocked = 0;
  compare<2>(*u, 0.2, 0.1, 40, 6, &shocked);
  const Box<2> b{{0.3, 0.3}, {0.5, 0.5}};
  for (double c : {0.0, 1.0}) {
    const auto d = cell_deviations<2>(*u, b, 0.2, c, {1.0, 2.0});
    EXPECT_NEAR(d[0], cell_deviation_adaptive<2>(*u, b, 0.2, c, 1.0), 1e-15);
  }
}

}  // namespace
}  // namespace sphconv::reference
