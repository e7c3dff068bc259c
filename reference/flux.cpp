#include "reference/flux.hpp"

#include "reference/params.hpp"

namespace sphconv::reference {

ScalarFlux make_flux(const Spec& flux) {
  ParamReader r(flux.params);
  ScalarFlux out;
  out.name = flux.kind;
  if (flux.kind == "linear") {
    out.f = [](double u) { return u; };
    out.df = [](double) { return 1.0; };
    out.d2f = [](double) { return 0.0; };
    out.convex = true;
  } else if (flux.kind == "burgers") {
    out.f = [](double u) { return 0.5 * u * u; };
    out.df = [](double u) { return u; };
    out.d2f = [](double) { return 1.0; };
    out.convex = true;
  } else if (flux.kind == "cubic") {
    out.f = [](double u) { return u * u * u; };
    out.df = [](double u) { return 3 * u * u; };
    out.d2f = [](double u) { return 6 * u; };
  } else if (flux.kind == "buckley-leverett") {
    const double a = r.positive("a", 1.0);
    // f = u²/D, D = u² + a(1 − u)² > 0 for a > 0.
    out.f = [a](double u) { return u * u / (u * u + a * (1 - u) * (1 - u)); };
    out.df = [a](double u) {
      const double D = u * u + a * (1 - u) * (1 - u);
      return 2 * a * u * (1 - u) / (D * D);
    };
    out.d2f = [a](double u) {
      const double D = u * u + a * (1 - u) * (1 - u);
      const double N = 2 * a * u * (1 - u);
      const double dN = 2 * a * (1 - 2 * u);
      const double dD = 2 * u - 2 * a * (1 - u);
      return (dN * D - 2 * N * dD) / (D * D * D);
    };
  } else {
    throw ParameterError("flux", "one of linear, burgers, buckley-leverett, cubic; not '" +
                                     flux.kind + "'");
  }
  r.finish();
  return out;
}

ScalarFlux scaled(const ScalarFlux& f, double c) {
  ScalarFlux out;
  out.name = f.name;
  out.f = [g = f.f, c](double u) { return c * g(u); };
  out.df = [g = f.df, c](double u) { return c * g(u); };
  out.d2f = [g = f.d2f, c](double u) { return c * g(u); };
  out.convex = f.convex && c >= 0;
  return out;
}

std::vector<CatalogueEntry> flux_catalogue() {
  return {{"linear", {1, 2, 3}, "f(u) = u; F = V f", {}},
          {"burgers", {1, 2, 3}, "f(u) = u²/2; F = V f", {}},
          {"cubic", {1, 2, 3}, "f(u) = u³ (nonconvex); F = V f", {}},
          {"buckley-leverett",
           {1, 2, 3},
           "f(u) = u² / (u² + a (1 − u)²) (nonconvex); F = V f",
           {{"a", "1", "mobility ratio, > 0"}}}};
}

}  // namespace sphconv::reference
