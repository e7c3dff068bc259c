// The Riemann problem u_t + f(u)_x = 0, u(x, 0) = u_left (x < 0), u_right
// (x > 0), for ANY smooth flux f, convex or not, by Osher's formula: the
// solution is the derivative-inverse of the lower convex envelope of f on
// [u_left, u_right] when u_left < u_right, of the upper concave envelope on
// [u_right, u_left] otherwise.  The output is the wave structure (states,
// shock speeds, fans), from which the self-similar value u(x/t) follows.
#pragma once

#include <vector>

#include "reference/flux.hpp"

namespace sphconv::reference {

struct Wave {
  enum class Kind { shock, fan };
  Kind kind;
  double u_minus, u_plus;          // states on the left and the right of it
  double speed_minus, speed_plus;  // equal (the shock speed) for a shock
};

class RiemannSolution {
 public:
  RiemannSolution(ScalarFlux f, double u_left, double u_right,
                  std::vector<Wave> waves);

  double u_left() const { return ul_; }
  double u_right() const { return ur_; }
  // Waves in order of nondecreasing speed; consecutive ones share a state.
  const std::vector<Wave>& waves() const { return waves_; }
  // u(ξ) for ξ = x/t; on a shock (ξ == its speed) the right state.
  double value(double xi) const;
  // The points ξ where u(ξ) jumps (shocks) or has a kink (fan edges), sorted.
  std::vector<double> breaks() const;
  const ScalarFlux& flux() const { return f_; }

 private:
  ScalarFlux f_;
  double ul_, ur_;
  std::vector<Wave> waves_;
};

// Osher's solution.  The envelope is seeded by the lower hull of f sampled on
// `samples` points; its tangent points and bitangents are then refined by
// TOMS 748 to full precision (a sampled hull only seeds them).
RiemannSolution solve_riemann(const ScalarFlux& f, double u_left,
                              double u_right, int samples = 2048);

}  // namespace sphconv::reference
