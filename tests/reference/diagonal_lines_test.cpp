// The exact kind "diagonal-lax-oleinik" (reference/diagonal_lines.hpp):
// F = (f(u), f(u)) for any data, Lax–Oleinik on each line x − y = c, cells
// integrated in (s, c).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "reference/catalogue.hpp"
#include "reference/diagonal_lines.hpp"
#include "reference/flux.hpp"
#include "reference/quadrature.hpp"
#include "reference/roots.hpp"

namespace sphconv::reference {
namespace {

Problem box_problem(const Spec& initial, bool periodic, const std::string& flux = "burgers") {
  Problem p;
  p.flux = {flux, {}};
  p.velocity = {1.0, 1.0};
  p.initial = initial;
  p.domain = {"box", {{"lo", std::vector<double>{0.0, 0.0}}, {"hi", std::vector<double>{1.0, 1.0}}}};
  p.periodic = periodic;
  p.boundary = {periodic ? "problem" : "exact-trace", {}};
  p.t_end = 0.5;
  return p;
}

const Spec kSineProduct{"sine-product", {{"amplitude", 1.0}, {"offset", 0.5}}};

// Plane-wave data along x (sine, periodic; a square wave) and along y: each
// line carries the 1D data, and the solution must be the plane wave of
// exact kind lax-oleinik (flux (n·V) f = f), in values and cell averages,
// after the shocks formed (t = 0.3 > 1/(2π) for the sine).
TEST(DiagonalLines, EqualsThePlaneWaveOnPlaneData) {
  const double t = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const std::vector<Spec> data = {
      {"sine", {{"amplitude", 1.0}, {"offset", 0.25}}},
      {"sine", {{"amplitude", 0.8}, {"offset", 0.5}, {"wavenumber", std::vector<double>{0.0, 1.0}}}},
      {"square", {{"low", 0.0}, {"high", 1.0}, {"start", 0.2}, {"end", 0.6}}},
  };
  for (const auto& d : data) {
    const auto p = box_problem(d, true);
    const auto u = make_exact<2>({"diagonal-lax-oleinik", {}}, p);
    const auto w = make_exact<2>({"lax-oleinik", {}}, p);
    for (int i = 0; i < 200; ++i) {
      const Point<2> x{U(rng), U(rng)};
      EXPECT_NEAR((*u)(x, t), (*w)(x, t), 1e-12) << d.kind << " at " << x[0] << ", " << x[1];
    }
    for (double x0 : {0.0, 0.3, 0.55, 0.9})
      for (double y0 : {0.1, 0.45, 0.9}) {
        const Box<2> cell{{x0, y0}, {x0 + 0.1, y0 + 0.1}};
        EXPECT_NEAR(cell_average<2>(*u, cell, t), cell_average<2>(*w, cell, t), 1e-12)
            << d.kind << " cell at " << x0 << ", " << y0;
      }
  }
}

}  // namespace
}  // namespace sphconv::reference
