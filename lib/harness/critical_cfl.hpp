// The critical CFL number of a scene, found by bisection: the largest
// τ / (the bound (46)) at which a run to t_end stays bounded (the maximum
// principle (75 i) kept to round-off: stability_class "bounded") and the
// largest at which it does not blow up (not "blown-up").  Each is bracketed
// by a CFL number that passes and one that fails and bisected geometrically
// until the two agree to `digits` significant digits (docs/cli.md,
// "critical-cfl").  A stability map (regime "map") shows the classes on a
// grid; this gives the boundary between them to two digits per configuration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/harness/scene.hpp"

namespace sphconv {

struct CriticalCfl {
  // pass: the largest CFL number seen to pass; fail: the smallest seen to
  // fail.  Unset when no run in [lo, hi] passed (pass) or failed (fail).
  std::optional<double> pass, fail;
  int runs = 0;
  std::string fail_reason;  // what the failing run did (its class, and the blow-up's step)
};

struct CriticalCflResult {
  CriticalCfl bounded;  // the maximum principle kept
  CriticalCfl stable;   // no blow-up
};

// Bisection of cfl in [lo, hi] (0 < lo < hi) on `scene` (its
// discretization.cfl and tau replaced): runs at lo and hi, then at √(pass ·
// fail) until fail / pass ≤ 1 + 10^(−digits).  The classes are
// monotone in the CFL number by assumption; a scene where they are not gets
// one bracket among several (stated in docs/cli.md).
CriticalCflResult find_critical_cfl(const Scene& scene, double lo, double hi, int digits = 2, int threads = 1);

}  // namespace sphconv
