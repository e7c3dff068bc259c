#include "reference/flux.hpp"

#include <cmath>
#include <numbers>

#include "reference/params.hpp"
#include "reference/polynomial.hpp"

namespace sphconv::reference {
namespace {

// (min, max) of σ sin(u + φ) over [a, b]: sin(u + φ) = 1 at π/2 − φ + 2kπ,
// −1 at −π/2 − φ + 2kπ; elsewhere the extremes are at the ends.
std::pair<double, double> sine_range(double a, double b, double phase, double sigma) {
  constexpr double pi = std::numbers::pi;
  const auto hits = [&](double p) { return p + 2 * pi * std::ceil((a - p) / (2 * pi)) <= b; };
  const double ya = std::sin(a + phase), yb = std::sin(b + phase);
  double lo = hits(-pi / 2 - phase) ? -1.0 : std::min(ya, yb);
  double hi = hits(pi / 2 - phase) ? 1.0 : std::max(ya, yb);
  if (sigma < 0) std::swap(lo, hi), lo = -lo, hi = -hi;
  return {lo, hi};
}

}  // namespace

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
  } else if (flux.kind == "polynomial") {
    const auto c = r.vector("coefficients");
    if (c.empty() || c.size() > 9) throw ParameterError("coefficients", "1 to 9 numbers [c0, c1, ...]");
    const Polynomial p(c), dp = p.derivative(), d2p = dp.derivative();
    out.f = p;
    out.df = dp;
    out.d2f = d2p;
    out.d2f_range = [d2p](double a, double b) { return d2p.range(a, b); };
    out.convex = d2p.degree() < 0 || (d2p.degree() == 0 && d2p(0.0) > 0);
  } else if (flux.kind == "sine") {
    out.f = [](double u) { return std::sin(u); };
    out.df = [](double u) { return std::cos(u); };
    out.d2f = [](double u) { return -std::sin(u); };
    out.d2f_range = [](double a, double b) { return sine_range(a, b, 0.0, -1.0); };
  } else if (flux.kind == "cosine") {
    out.f = [](double u) { return std::cos(u); };
    out.df = [](double u) { return -std::sin(u); };
    out.d2f = [](double u) { return -std::cos(u); };
    out.d2f_range = [](double a, double b) { return sine_range(a, b, std::numbers::pi / 2, -1.0); };
  } else {
    throw ParameterError("flux", "one of linear, burgers, buckley-leverett, cubic, polynomial, sine, cosine; not '" +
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
  if (f.d2f_range)
    out.d2f_range = [r = f.d2f_range, c](double a, double b) {
      const auto [lo, hi] = r(a, b);
      return c >= 0 ? std::pair{c * lo, c * hi} : std::pair{c * hi, c * lo};
    };
  return out;
}

std::vector<CatalogueEntry> flux_catalogue() {
  return {{"linear", {1, 2, 3}, "f(u) = u; F = V f", {}},
          {"burgers", {1, 2, 3}, "f(u) = u²/2; F = V f", {}},
          {"cubic", {1, 2, 3}, "f(u) = u³ (nonconvex); F = V f", {}},
          {"buckley-leverett",
           {1, 2, 3},
           "f(u) = u² / (u² + a (1 − u)²) (nonconvex); F = V f",
           {{"a", "1", "mobility ratio, > 0"}}},
          {"polynomial",
           {1, 2, 3},
           "f(u) = c0 + c1 u + ... + c8 u^8 (any degree ≤ 8); F = V f",
           {{"coefficients", "required", "[c0, c1, ...], 1 to 9 numbers ([model] coefficients in a scene)"}}},
          {"sine", {1, 2, 3}, "f(u) = sin u (nonconvex); F = V f", {}},
          {"cosine", {1, 2, 3}, "f(u) = cos u (nonconvex); F = V f", {}}};
}

}  // namespace sphconv::reference
