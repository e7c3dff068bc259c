// The budget of a loop over the periods k0, k0 + 1, ..., k1 that one interval
// of quadrature covers (periodic data, periodic images, periodic exact
// solutions).  Past 2^52 the counter stops advancing (k + 1 == k) and the
// loop never ends; past kMaxPeriods the list of breaks alone is the hang.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sphconv::reference {

inline constexpr double kMaxPeriods = 1e6;

// Throws std::length_error naming what() when [k0, k1] is past the budget
// (the message made only then: some loops run per line or per cell).
template <class What>
  requires std::is_invocable_r_v<std::string, What>
inline void check_period_budget(double k0, double k1, const What& what) {
  if (!(std::abs(k0) < 0x1p52 && std::abs(k1) < 0x1p52 && k1 - k0 <= kMaxPeriods))
    throw std::length_error("more than 1e6 periods of " + what() + " in one interval of quadrature");
}

inline void check_period_budget(double k0, double k1, const std::string& what) {
  check_period_budget(k0, k1, [&] { return what; });
}

}  // namespace sphconv::reference
