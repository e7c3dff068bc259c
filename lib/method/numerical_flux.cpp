#include "lib/method/numerical_flux.hpp"

#include <stdexcept>

namespace sphconv {

namespace {
struct Named {
  NumericalFluxKind kind;
  const char* name;
};
constexpr Named kNames[] = {
    {NumericalFluxKind::godunov, "godunov"},
    {NumericalFluxKind::rusanov, "rusanov"},
    {NumericalFluxKind::lax_friedrichs, "lax-friedrichs"},
    {NumericalFluxKind::engquist_osher, "engquist-osher"},
};
}  // namespace

NumericalFluxKind numerical_flux_from_name(const std::string& name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.kind;
  throw std::invalid_argument("unknown numerical flux '" + name + "'");
}

std::string numerical_flux_name(NumericalFluxKind kind) {
  for (const auto& n : kNames)
    if (kind == n.kind) return n.name;
  return "?";
}

std::vector<std::string> numerical_flux_names() {
  std::vector<std::string> v;
  for (const auto& n : kNames) v.emplace_back(n.name);
  return v;
}

}  // namespace sphconv
