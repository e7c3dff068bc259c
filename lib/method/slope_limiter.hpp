// Slope limiters of the MUSCL reconstruction (lib/method/finite_volume.hpp): the
// slope σ_k of cell k along an axis from its one-sided differences
// a = u_k − u_{k−1} and b = u_{k+1} − u_k (per cell width):
//   minmod  σ = minmod(a, b)
//   mc      σ = minmod(2a, (a + b)/2, 2b)   (monotonized central, van Leer)
// with minmod the argument of least magnitude if all have one sign, else 0.
// Both give σ = 0 at an extremum (a b ≤ 0) and |σ| ≤ 2 min(|a|, |b|), so the
// face states u_k ± σ_k/2 stay between the neighbouring averages: the bound
// behind the maximum principle of the order-2 scheme (finite_volume.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sphconv {

enum class SlopeLimiter { minmod, mc };

SlopeLimiter slope_limiter_from_name(const std::string& name);  // throws std::invalid_argument
std::string slope_limiter_name(SlopeLimiter limiter);
std::vector<std::string> slope_limiter_names();

inline double limited_slope(SlopeLimiter limiter, double a, double b) {
  if (!(a * b > 0.0)) return 0.0;
  const double sign = a > 0.0 ? 1.0 : -1.0;
  const double m = std::min(std::abs(a), std::abs(b));
  if (limiter == SlopeLimiter::minmod) return sign * m;
  return sign * std::min(2.0 * m, 0.5 * std::abs(a + b));
}

}  // namespace sphconv
