// The breaks a circle (centre q, radius rho) adds to a 2D field that jumps
// or has a kink across it, in the forms Field asks for: along axis lines,
// along any line, the tangencies of the sections x_0 = const, along arcs
// about another centre, and the radii about another centre where an arc is
// tangent to it.  Each appends to `out`; callers sort and clip.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

struct CircleFront {
  Point<2> q{};
  double rho = 0.0;

  // s in (a, b) with |p + s d − q| = rho, |d| = 1.
  void line(const Point<2>& p, const Point<2>& d, double a, double b, std::vector<double>& out) const {
    const double px = p[0] - q[0], py = p[1] - q[1];
    const double B = px * d[0] + py * d[1], C = px * px + py * py - rho * rho;
    const double disc = B * B - C;
    if (disc > 0) {
      const double r = std::sqrt(disc);
      for (double s : {-B - r, -B + r})
        if (s > a && s < b) out.push_back(s);
    }
  }
  // The coordinate x_axis in (a, b) on the line through x0 along e_axis.
  void axis_line(const Point<2>& x0, int axis, double a, double b, std::vector<double>& out) const {
    Point<2> p = x0, d{};
    p[axis] = 0.0, d[axis] = 1.0;
    line(p, d, a, b, out);
  }
  // The sections x_0 = const tangent to the circle (the outer splits of a
  // box cell integrated over x_1 inside, x_0 outside).
  void tangencies(int axis, double lo, double hi, std::vector<double>& out) const {
    if (axis != 0) return;
    for (double v : {q[0] - rho, q[0] + rho})
      if (v > lo && v < hi) out.push_back(v);
  }
  // θ in (a, b) where c + r (cos θ, sin θ) crosses the circle.
  void arc(const Point<2>& c, double r, double a, double b, std::vector<double>& out) const {
    const double dx = q[0] - c[0], dy = q[1] - c[1], D = std::hypot(dx, dy);
    if (!(D > 0)) return;  // concentric: no crossing (radial() lists r = rho)
    const double cosv = (r * r + D * D - rho * rho) / (2 * r * D);
    if (!(cosv > -1 && cosv < 1)) return;
    const double phi = std::atan2(dy, dx), w = std::acos(cosv), two_pi = 2 * std::numbers::pi;
    for (double th : {phi - w, phi + w})
      for (double m = -2; m <= 2; m += 1)
        if (th + m * two_pi > a && th + m * two_pi < b) out.push_back(th + m * two_pi);
  }
  // Radii in (r0, r1) of the circles about c tangent to this one.
  void radial(const Point<2>& c, double r0, double r1, std::vector<double>& out) const {
    const double D = std::hypot(q[0] - c[0], q[1] - c[1]);
    for (double v : {std::abs(D - rho), D + rho})
      if (v > r0 && v < r1) out.push_back(v);
  }
};

}  // namespace sphconv::reference
