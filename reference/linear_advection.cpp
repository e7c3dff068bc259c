// Exact kind "linear-advection": u(x, t) = u0(x − V t) for F = V u (flux
// "linear"), on the line or wrapped into the periodic box of the domain.
#include <algorithm>
#include <cmath>
#include <optional>

#include "reference/domain.hpp"
#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"
#include "reference/initial.hpp"
#include "reference/initial_fields.hpp"
#include "reference/translated.hpp"

namespace sphconv::reference {
namespace {

// P(ξ − s t, 0): a profile carried at the speed s.  A plane wave
// P(w·x − c) translated by V t is the plane wave of this profile with
// s = w·V; built as one, its box cells take the 1D rule of
// plane_wave_cell.hpp (their integrals along ξ) instead of the nested
// adaptive path, which has to search each cell for the front.
class CarriedProfile final : public Profile {
 public:
  CarriedProfile(std::shared_ptr<const Profile> p, double speed) : p_(std::move(p)), s_(speed) {}
  double value(double xi, double t) const override { return p_->value(xi - s_ * t, 0.0); }
  std::vector<double> breaks(double a, double b, double t) const override {
    const double d = s_ * t;
    auto out = p_->breaks(a - d, b - d, 0.0);
    for (double& v : out) v += d;
    return clip_sorted(out, a, b);
  }

 private:
  std::shared_ptr<const Profile> p_;
  double s_;
};

// The period of a profile in ξ (sine data: 1; periodic profiles: theirs),
// or 0 where it has none this code knows.
double profile_period(const Profile& p) {
  if (dynamic_cast<const SineProfile*>(&p)) return 1.0;
  if (const auto* q = dynamic_cast<const PeriodicProfile*>(&p)) return q->period();
  return 0.0;
}

// Whether the plane wave P(w·x − c) has the periods of the box: w_i L_i a
// whole multiple of P's period on every axis (to 1e-12), so that wrapping
// x − V t into the box changes nothing but round-off.
template <int dim>
bool box_periodic(const PlaneWave<dim>& u, const Box<dim>& box) {
  const double T = profile_period(u.profile());
  for (int i = 0; i < dim; ++i) {
    const double wl = u.w()[i] * (box.hi[i] - box.lo[i]);
    if (wl == 0.0) continue;
    if (!(T > 0.0)) return false;
    const double q = wl / T;
    if (!(std::abs(q - std::round(q)) <= 1e-12 * std::max(1.0, std::abs(q)))) return false;
  }
  return true;
}

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_linear_advection(const ParamReader&,
                                                  const Problem& problem) {
  if (problem.flux.kind != "linear")
    throw ParameterError("flux", "\"linear\" for exact kind linear-advection");
  (void)make_flux(problem.flux);  // validates its (absent) parameters
  const auto V = flux_velocity<dim>(problem);
  std::optional<Box<dim>> box;
  if (problem.periodic) {
    const auto d = read_domain(problem.domain, dim);
    if (d.shape != "interval" && d.shape != "box")
      throw ParameterError("periodic", "an interval or a box");
    box = domain_box<dim>(d);
  }
  // Plane-wave data in 2D and 3D, on the line or with the periods of the
  // box (which wrapping would otherwise cut at its seams): the wave carried
  // along.
  if constexpr (dim >= 2)
    if (const auto plane = make_plane_initial<dim>(problem.initial))
      if (!box || box_periodic(*plane, *box)) {
        double speed = 0.0;
        for (int i = 0; i < dim; ++i) speed += plane->w()[i] * V[i];
        return std::make_unique<PlaneWave<dim>>(std::make_shared<CarriedProfile>(plane->profile_ptr(), speed),
                                                plane->w(), plane->shift());
      }
  std::shared_ptr<const Field<dim>> u0 = make_initial<dim>(problem.initial);
  return std::make_unique<Translated<dim>>(u0, V, box);
}

SPHCONV_INSTANTIATE_MAKER(make_linear_advection)

}  // namespace sphconv::reference
