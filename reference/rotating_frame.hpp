// The sign of c(t) = a + p cos ωt + q sin ωt, the plane-wave speed of the
// rotating frame (rotating_frame_exact.cpp): the first t > 0 at which it
// changes sign (∞ if never) and its sign σ just after t = 0 (+1 if c ≡ 0).
#pragma once

#include <utility>

namespace sphconv::reference {

std::pair<double, double> first_sign_change(double a, double p, double q, double omega);

}  // namespace sphconv::reference
