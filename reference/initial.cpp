// The named initial data u0 (3) and their catalogue entries.
#include "reference/initial.hpp"

#include <cmath>
#include <numbers>

#include "reference/initial_fields.hpp"
#include "reference/params.hpp"
#include "reference/quadrants.hpp"
#include "reference/slotted_disc.hpp"

namespace sphconv::reference {
namespace {

template <int dim>
Point<dim> unit0() {
  Point<dim> e{};
  e[0] = 1.0;
  return e;
}

template <int dim>
std::shared_ptr<const PlaneWave<dim>> sine(const ParamReader& r) {
  const double A = r.number("amplitude", 1.0), c = r.number("offset", 0.0);
  std::vector<double> k0(dim, 0.0), ones(dim, 1.0), zeros(dim, 0.0);
  k0[0] = 1.0;
  const auto k = r.vector("wavenumber", dim, k0);
  const auto L = r.vector("period", dim, ones);
  const auto lo = r.vector("lo", dim, zeros);
  // ξ = Σ_i k_i (x_i − lo_i) / L_i, u0 = offset + amplitude sin(2π ξ).
  Point<dim> w{};
  double shift = 0.0;
  for (int i = 0; i < dim; ++i) {
    if (!(L[i] > 0)) throw ParameterError("period", "numbers > 0");
    w[i] = k[i] / L[i];
    shift += w[i] * lo[i];
  }
  return std::make_shared<PlaneWave<dim>>(std::make_shared<SineProfile>(A, c),
                                          w, shift);
}

template <int dim>
std::shared_ptr<const PlaneWave<dim>> riemann(const ParamReader& r) {
  const double ul = r.number("u_left"), ur = r.number("u_right");
  const double x0 = r.number("position", 0.0);
  const Point<dim> n = dim == 1 ? unit0<dim>() : r.direction<dim>("normal");
  return std::make_shared<PlaneWave<dim>>(
      std::make_shared<StepProfile>(ul, ur), n, x0);
}

template <int dim>
std::shared_ptr<const PlaneWave<dim>> square(const ParamReader& r) {
  const double low = r.number("low", 0.0), high = r.number("high", 1.0);
  const double s = r.number("start", 0.25), e = r.number("end", 0.75);
  const double L = r.positive("period", 1.0);
  if (!(e > s && e - s <= L))
    throw ParameterError("end", "start < end <= start + period");
  const Point<dim> n = dim == 1 ? unit0<dim>() : r.direction<dim>("direction");
  auto base = std::make_shared<IndicatorProfile>(s, e, low, high);
  return std::make_shared<PlaneWave<dim>>(
      std::make_shared<PeriodicProfile>(base, s, L), n, 0.0);
}

template <int dim>
std::shared_ptr<const PlaneWave<dim>> piecewise(const ParamReader& r) {
  const auto x = r.vector("points");
  const auto v = r.vector("values");
  if (v.size() != x.size() + 1) throw ParameterError("values", "one more entry than points");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) throw ParameterError("points", "increasing numbers");
  const Point<dim> n = dim == 1 ? unit0<dim>() : r.direction<dim>("normal");
  return std::make_shared<PlaneWave<dim>>(std::make_shared<PiecewiseConstantProfile>(x, v), n, 0.0);
}

}  // namespace

template <int dim>
std::shared_ptr<const PlaneWave<dim>> make_plane_initial(const Spec& initial) {
  ParamReader r(initial.params);
  std::shared_ptr<const PlaneWave<dim>> out;
  if (initial.kind == "sine")
    out = sine<dim>(r);
  else if (initial.kind == "riemann")
    out = riemann<dim>(r);
  else if (initial.kind == "square")
    out = square<dim>(r);
  else if (initial.kind == "piecewise-constant")
    out = piecewise<dim>(r);
  else if (initial.kind == "constant")
    out = std::make_shared<PlaneWave<dim>>(
        std::make_shared<StepProfile>(r.number("value"), r.number("value")),
        Point<dim>{}, 0.0);
  else
    return nullptr;
  r.finish();
  return out;
}

template <int dim>
std::unique_ptr<Field<dim>> make_initial(const Spec& initial) {
  if (initial.kind == "constant") {
    ParamReader r(initial.params);
    auto f = std::make_unique<ConstantField<dim>>(r.number("value"));
    r.finish();
    return f;
  }
  if (auto p = make_plane_initial<dim>(initial))
    return std::make_unique<PlaneWave<dim>>(*p);
  ParamReader r(initial.params);
  std::unique_ptr<Field<dim>> out;
  if (initial.kind == "gaussian") {
    out = std::make_unique<GaussianField<dim>>(
        r.point<dim>("center", Point<dim>{}), r.positive("width", 0.1),
        r.number("amplitude", 1.0), r.number("base", 0.0));
  } else if (initial.kind == "affine") {
    Point<dim> e{};
    e[0] = 1.0;
    out = std::make_unique<AffineField<dim>>(r.point<dim>("slope", e),
                                             r.point<dim>("origin", Point<dim>{}),
                                             r.number("intercept", 0.0));
  } else if (initial.kind == "sine-product") {
    Point<dim> ones, zeros{};
    ones.fill(1.0);
    const Point<dim> L = r.point<dim>("period", ones);
    for (int i = 0; i < dim; ++i)
      if (!(L[i] > 0)) throw ParameterError("period", "numbers > 0");
    out = std::make_unique<SineProductField<dim>>(r.number("amplitude", 1.0), r.number("offset", 0.0),
                                                  r.point<dim>("wavenumber", ones), L,
                                                  r.point<dim>("lo", zeros));
  } else if (initial.kind == "slotted-disc") {
    if constexpr (dim == 2) {
      out = make_slotted_disc(r);
    } else {
      throw ParameterError("kind", "slotted-disc only in 2D");
    }
  } else if (initial.kind == "quadrants") {
    if constexpr (dim == 2) {
      out = std::make_unique<QuadrantsField>(read_quadrants(r));
    } else {
      throw ParameterError("kind", "quadrants only in 2D");
    }
  } else {
    throw ParameterError("kind", "one of the initial data of `sphconv list`, not '" +
                                     initial.kind + "'");
  }
  r.finish();
  return out;
}

std::vector<CatalogueEntry> initial_catalogue() {
  return {
      {"constant", {1, 2, 3}, "u0 = value", {{"value", "", "the constant"}}},
      {"sine",
       {1, 2, 3},
       "u0 = offset + amplitude sin(2π Σ_i wavenumber_i (x_i − lo_i) / "
       "period_i); in 1D with the defaults, sin(2π x)",
       {{"amplitude", "1", ""},
        {"offset", "0", ""},
        {"wavenumber", "[1, 0, ...]", "number (1D) or vector of dim numbers"},
        {"period", "[1, ...]", "period length per axis, > 0"},
        {"lo", "[0, ...]", "phase origin"}}},
      {"riemann",
       {1, 2, 3},
       "u0 = u_left where normal·x < position, u_right elsewhere",
       {{"u_left", "", ""},
        {"u_right", "", ""},
        {"position", "0", "position of the jump along normal"},
        {"normal", "[1, 0, ...]", "2D/3D only; normalised"}}},
      {"square",
       {1, 2, 3},
       "periodic square wave along direction: high on [start, end) + k period, "
       "low elsewhere",
       {{"low", "0", ""},
        {"high", "1", ""},
        {"start", "0.25", ""},
        {"end", "0.75", "start < end <= start + period"},
        {"period", "1", "> 0"},
        {"direction", "[1, 0, ...]", "2D/3D only; normalised"}}},
      {"piecewise-constant",
       {1, 2, 3},
       "u0 = values[i] between points[i−1] and points[i] along normal (values has one "
       "entry more than points)",
       {{"points", "", "increasing positions of the jumps"},
        {"values", "", "the states, left to right"},
        {"normal", "[1, 0, ...]", "2D/3D only; normalised"}}},
      {"sine-product",
       {1, 2, 3},
       "u0 = offset + amplitude Π_i sin(2π wavenumber_i (x_i − lo_i) / period_i): smooth, periodic, "
       "not a plane wave (in 2D with the defaults, sin(2π x) sin(2π y))",
       {{"amplitude", "1", ""},
        {"offset", "0", ""},
        {"wavenumber", "[1, ...]", "dim numbers"},
        {"period", "[1, ...]", "period length per axis, > 0"},
        {"lo", "[0, ...]", "phase origin"}}},
      {"gaussian",
       {1, 2, 3},
       "u0 = base + amplitude exp(−|x − center|² / width²)",
       {{"center", "[0, ...]", ""},
        {"width", "0.1", "> 0"},
        {"amplitude", "1", ""},
        {"base", "0", ""}}},
      {"affine",
       {1, 2, 3},
       "u0 = intercept + slope·(x − origin)",
       {{"intercept", "0", ""},
        {"slope", "[1, 0, ...]", "number (1D) or vector"},
        {"origin", "[0, ...]", ""}}},
      {"slotted-disc",
       {2},
       "Zalesak's slotted disc: inside on the disc |x − center| < radius minus "
       "the slot |x_0 − center_0| < slot_width/2, x_1 < center_1 − radius + "
       "slot_depth; outside elsewhere",
       {{"center", "[0, 0.5]", ""},
        {"radius", "0.3", "> 0"},
        {"slot_width", "0.1", "> 0, < 2 radius"},
        {"slot_depth", "0.5", "> 0, < 2 radius (measured from the disc's bottom)"},
        {"inside", "1", ""},
        {"outside", "0", ""}}},
      {"quadrants",
       {2},
       "a 2D Riemann problem: u0 = ne where x ≥ cx and y ≥ cy, nw where x < cx and y ≥ cy, "
       "sw where x < cx and y < cy, se where x ≥ cx and y < cy",
       {{"ne", "", ""},
        {"nw", "", ""},
        {"sw", "", ""},
        {"se", "", ""},
        {"center", "", "[cx, cy], where the four states meet (a scene without it gets the domain's centre)"}}},
  };
}

#define SPHCONV_INSTANTIATE(d)                                             \
  template std::shared_ptr<const PlaneWave<d>> make_plane_initial<d>(      \
      const Spec&);                                                        \
  template std::unique_ptr<Field<d>> make_initial<d>(const Spec&);
SPHCONV_INSTANTIATE(1)
SPHCONV_INSTANTIATE(2)
SPHCONV_INSTANTIATE(3)
#undef SPHCONV_INSTANTIATE

}  // namespace sphconv::reference
