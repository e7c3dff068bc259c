#include "lib/method/slope_limiter.hpp"

#include <stdexcept>

namespace sphconv {

SlopeLimiter slope_limiter_from_name(const std::string& name) {
  if (name == "minmod") return SlopeLimiter::minmod;
  if (name == "mc") return SlopeLimiter::mc;
  throw std::invalid_argument("unknown slope limiter '" + name + "'");
}

std::string slope_limiter_name(SlopeLimiter limiter) { return limiter == SlopeLimiter::minmod ? "minmod" : "mc"; }

std::vector<std::string> slope_limiter_names() { return {"minmod", "mc"}; }

}  // namespace sphconv
