// The self-similar solution of a Riemann problem as a profile in ξ = n·x − x0:
// P(ξ, t) = R(ξ / t), and the step itself at t = 0.
#pragma once

#include "reference/profile.hpp"
#include "reference/riemann.hpp"

namespace sphconv::reference {

class RiemannProfile final : public Profile {
 public:
  explicit RiemannProfile(RiemannSolution s) : s_(std::move(s)) {}
  double value(double xi, double t) const override {
    if (t <= 0.0) return xi < 0.0 ? s_.u_left() : s_.u_right();
    return s_.value(xi / t);
  }
  std::vector<double> breaks(double a, double b, double t) const override {
    if (t <= 0.0) return clip_sorted({0.0}, a, b);
    std::vector<double> out;
    for (double s : s_.breaks()) out.push_back(s * t);
    return clip_sorted(out, a, b);
  }
  const RiemannSolution& solution() const { return s_; }

 private:
  RiemannSolution s_;
};

}  // namespace sphconv::reference
