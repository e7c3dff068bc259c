// The catalogue of exact solutions printed by `sphconv list`.
#include "reference/catalogue.hpp"

namespace sphconv::reference {

std::vector<CatalogueEntry> exact_catalogue() {
  return {
      {"linear-advection",
       {1, 2, 3},
       "u(x, t) = u0(x − V t) for flux \"linear\" (F = V u, V = [model] "
       "velocity, default all ones); wrapped into [domain] lo..hi when "
       "periodic; any [initial] kind",
       {}},
  };
}

}  // namespace sphconv::reference
