// Exact kind "diagonal-lax-oleinik": F = (f(u), f(u)) for any [initial] data
// and f convex on the data's range, by Lax–Oleinik on each line x − y = c
// (diagonal_lines.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "reference/diagonal_lines.hpp"
#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial_fields.hpp"
#include "reference/quadrants.hpp"

namespace sphconv::reference {
namespace {

constexpr const char* kName = "exact kind diagonal-lax-oleinik";

// F = (f, f): one term with velocity [1, 1], or two terms with the same flux
// and velocities [1, 0] and [0, 1] (in either order).  Returns f's spec.
Spec diagonal_flux(const Problem& problem) {
  if (problem.terms.empty()) {
    const auto V = flux_velocity<2>(problem);
    if (V[0] != 1.0 || V[1] != 1.0)
      throw ParameterError("kind", std::string("[model] velocity = [1, 1] (F = (f(u), f(u))) for ") + kName);
    return problem.flux;
  }
  const auto& t = problem.terms;
  const auto constant = [](const Problem::Term& q) {
    return q.velocity_field.kind.empty() || q.velocity_field.kind == "none";
  };
  const auto is = [](const Problem::Term& q, double a, double b) {
    return q.velocity.size() == 2 && q.velocity[0] == a && q.velocity[1] == b;
  };
  if (t.size() != 2 || !constant(t[0]) || !constant(t[1]) || t[0].flux.kind != t[1].flux.kind ||
      t[0].flux.params != t[1].flux.params ||
      !((is(t[0], 1, 0) && is(t[1], 0, 1)) || (is(t[0], 0, 1) && is(t[1], 1, 0))))
    throw ParameterError("kind", std::string("two [[model.terms]] with one flux and velocities [1, 0] and [0, 1] "
                                             "(F = (f(u), f(u))) for ") + kName);
  return t[0].flux;
}

// [umin, umax] over the points that can matter: exact for the smooth kinds
// whose range is known in closed form, else sampled on a 257² grid over
// `region` (the other kinds the catalogue has are piecewise constant, so
// the samples hit their states exactly).
std::pair<double, double> data_range(const Spec& initial, const Field<2>& u0, const Box<2>& region) {
  ParamReader r(initial.params);
  if (initial.kind == "sine-product" || initial.kind == "sine") {
    const double c = r.number("offset", 0.0), A = std::abs(r.number("amplitude", 1.0));
    return {c - A, c + A};
  }
  if (initial.kind == "gaussian") {
    const double b = r.number("base", 0.0), A = r.number("amplitude", 1.0);
    return {std::min(b, b + A), std::max(b, b + A)};
  }
  if (initial.kind == "quadrants") {
    const auto q = read_quadrants(r);
    return {std::min({q.ne, q.nw, q.sw, q.se}), std::max({q.ne, q.nw, q.sw, q.se})};
  }
  double a = std::numeric_limits<double>::infinity(), b = -a;
  constexpr int n = 256;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double v = u0({region.lo[0] + (region.hi[0] - region.lo[0]) * i / n,
                           region.lo[1] + (region.hi[1] - region.lo[1]) * j / n},
                          0.0);
      a = std::min(a, v), b = std::max(b, v);
    }
  return {a, b};
}

// Whether u0 itself has period L in x and y (then the box's seams are no
// breaks): constant data, and sine, sine-product and square waves whose
// wavenumbers fit the box; every other kind is read wrapped, seams listed.
bool periodic_on_box(const Spec& initial, double L) {
  const auto whole = [](double v) { return std::abs(v - std::round(v)) <= 1e-12 * std::max(1.0, std::abs(v)); };
  ParamReader r(initial.params);
  if (initial.kind == "constant") return true;
  if (initial.kind == "sine" || initial.kind == "sine-product") {
    const auto k = r.vector("wavenumber", 2, initial.kind == "sine" ? std::vector<double>{1.0, 0.0}
                                                                     : std::vector<double>{1.0, 1.0});
    const auto P = r.vector("period", 2, {1.0, 1.0});
    return whole(k[0] * L / P[0]) && whole(k[1] * L / P[1]);
  }
  if (initial.kind == "square") {
    const auto n = r.direction<2>("direction");
    const double P = r.positive("period", 1.0);
    return whole(n[0] * L / P) && whole(n[1] * L / P);
  }
  return false;
}

// −(A/2) cos(α (2s − s0)): the common profile of sine-product lines.
class HalfCosineProfile final : public Profile {
 public:
  HalfCosineProfile(double amplitude, double alpha, double s0) : A_(amplitude), alpha_(alpha), s0_(s0) {}
  double value(double s, double) const override { return -0.5 * A_ * std::cos(alpha_ * (2.0 * s - s0_)); }

 private:
  double A_, alpha_, s0_;
};

// Sine-product data with one wavenumber k/P on both axes, on the periodic
// box, with Burgers' flux: the lines are a(c) + g(s) (GalileanLines).
std::optional<GalileanLines> galilean_lines(const Spec& initial, const ScalarFlux& f, bool periodic_data) {
  if (initial.kind != "sine-product" || f.name != "burgers" || !periodic_data) return std::nullopt;
  ParamReader r(initial.params);
  const double A = r.number("amplitude", 1.0), offset = r.number("offset", 0.0);
  const auto k = r.vector("wavenumber", 2, {1.0, 1.0});
  const auto P = r.vector("period", 2, {1.0, 1.0});
  const auto lo = r.vector("lo", 2, {0.0, 0.0});
  if (A == 0.0 || k[0] * P[1] != k[1] * P[0]) return std::nullopt;
  const double alpha = 2.0 * std::numbers::pi * k[0] / P[0], dlo = lo[0] - lo[1];
  const double s0 = lo[0] + lo[1];
  // g(y) = v: cos θ = −2v/A with θ = α (2y − s0), θ = ±acos(−2v/A) + 2πn.
  const auto level_feet = [=](double v, double a, double b) {
    std::vector<double> out;
    const double q = -2.0 * v / A;
    if (!(std::abs(q) < 1.0)) return out;  // no crossing (a tangency is no kink)
    const double r = std::acos(q), two_pi = 2.0 * std::numbers::pi;
    const double ta = alpha * (2.0 * a - s0), tb = alpha * (2.0 * b - s0);
    for (double base : {r, -r})
      for (double n = std::ceil((ta - base) / two_pi); base + n * two_pi <= tb; n += 1.0) {
        const double y = 0.5 * ((base + n * two_pi) / alpha + s0);
        if (y > a && y < b) out.push_back(y);
      }
    std::sort(out.begin(), out.end());
    return out;
  };
  // G = ∫ g = −(A/2) sin θ / (2α); Q = ∫ g² = (A²/4) (y/2 + sin 2θ / (8α)).
  const auto integral = [=](double y) { return -0.25 * A * std::sin(alpha * (2.0 * y - s0)) / alpha; };
  const auto square_integral = [=](double y) {
    return 0.25 * A * A * (0.5 * y + std::sin(2.0 * alpha * (2.0 * y - s0)) / (8.0 * alpha));
  };
  return GalileanLines{[=](double c) { return offset + 0.5 * A * std::cos(alpha * (c - dlo)); },
                       std::make_shared<HalfCosineProfile>(A, alpha, s0),
                       -0.5 * std::abs(A),
                       0.5 * std::abs(A),
                       integral,
                       square_integral,
                       level_feet};
}

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_diagonal_lax_oleinik_exact(const ParamReader&, const Problem& problem) {
  if constexpr (dim != 2) {
    (void)problem;
    throw ParameterError("kind", std::string("a 2D scene for ") + kName);
  } else {
    const auto flux_spec = diagonal_flux(problem);
    if (!problem.domain.kind.empty() && problem.domain.kind != "box")
      throw ParameterError("kind", std::string("a box [domain] for ") + kName + " (box cells only)");
    const auto dom = read_domain(problem.domain, 2);
    const Box<2> box{{dom.lo[0], dom.lo[1]}, {dom.hi[0], dom.hi[1]}};
    const double L = box.hi[0] - box.lo[0];
    if (problem.periodic && L != box.hi[1] - box.lo[1])
      throw ParameterError("kind", std::string("a square periodic box for ") + kName +
                                       " (the line x − y = c closes on itself only there)");
    if (!problem.periodic && problem.boundary.kind != "exact-trace")
      throw ParameterError("kind", std::string("a periodic box, or [boundary] data = \"exact-trace\", for ") + kName +
                                       " (the solution is the whole plane's; the box holds it only with its own trace as data)");
    if (problem.initial.kind == "quadrants" && problem.periodic)
      throw ParameterError("kind", std::string("a box that is not periodic for quadrants data with ") + kName);
    std::shared_ptr<const Field<2>> u0 = make_initial<2>(problem.initial);
    const auto f = make_flux(flux_spec);
    // Feet lie within t max|f'| of their point along (1, 1) in both
    // coordinates: on the plane the range is taken over the box widened by
    // that (twice, the range fixing max|f'|).
    Box<2> region = box;
    auto range = data_range(problem.initial, *u0, region);
    if (!problem.periodic)
      for (int pass = 0; pass < 2; ++pass) {
        const double m = problem.t_end * std::max(std::abs(f.df(range.first)), std::abs(f.df(range.second)));
        if (!std::isfinite(m)) break;
        for (int i = 0; i < 2; ++i) region.lo[i] = box.lo[i] - m, region.hi[i] = box.hi[i] + m;
        range = data_range(problem.initial, *u0, region);
      }
    try {
      const bool periodic_data = problem.periodic && periodic_on_box(problem.initial, L);
      return std::make_unique<DiagonalLines>(u0, f, range.first, range.second, box.lo,
                                             problem.periodic ? L : 0.0, periodic_data,
                                             galilean_lines(problem.initial, f, periodic_data));
    } catch (const std::invalid_argument&) {
      throw ParameterError("flux", "a flux strictly convex on the data's range [" + std::to_string(range.first) +
                                       ", " + std::to_string(range.second) + "] for " + kName +
                                       " (burgers; cubic for data in u > 0; a polynomial or sine/cosine with f'' > 0 there)");
    }
  }
}

SPHCONV_INSTANTIATE_MAKER(make_diagonal_lax_oleinik_exact)

}  // namespace sphconv::reference
