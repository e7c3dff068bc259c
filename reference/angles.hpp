// Angles of arc breaks: every θ + 2πk inside the open interval (a, b).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace sphconv::reference {

inline void push_angle(double theta, double a, double b, std::vector<double>& out) {
  constexpr double tau = 2 * std::numbers::pi;
  for (double k = std::floor((a - theta) / tau); theta + k * tau < b; k += 1.0) {
    const double v = theta + k * tau;
    if (v > a && v < b) out.push_back(v);
  }
}

}  // namespace sphconv::reference
