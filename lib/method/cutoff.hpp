// The cut-off χ^κ of (25) as a function of the distance y to ∂Ω, κ' = 3κ:
// 0 on [0, κ), a cubic on [κ, 3κ) with matching values and slopes, 1 beyond.
#pragma once

#include "lib/method/fault_injection.hpp"

namespace sphconv {

inline double boundary_cutoff(double y, double kappa_prime) {
  if (kappa_prime <= 0.0) return 1.0;
  if (fault_injection::injected(fault_injection::Fault::cutoff_width_10_percent)) kappa_prime *= 1.1;
  const double kappa = kappa_prime / 3.0;
  if (y < kappa) return 0.0;
  if (y >= 3.0 * kappa) return 1.0;
  const double z = (y - 2.0 * kappa) / kappa;
  return 0.5 + 0.75 * z - 0.25 * z * z * z;
}

}  // namespace sphconv
