// Exact kind "burgers-linear-profile" (1D): Burgers u_t + (V u²/2)_x = 0 with
// affine data u0 = slope x + intercept ([initial] kind "affine") has the
// smooth solution u = (slope x + intercept) / (1 + slope V t) for
// 1 + slope V t > 0.  On [0, 1] with slope 1, intercept α this is the issue's
// u = (x + α)/(1 + t), b(0) = α/(1 + t) (attained: inflow for α > 0), and an
// outflow end at x = 1 whose datum BLN ignores.
#include <stdexcept>

#include "reference/exact_kinds.hpp"
#include "reference/flux.hpp"

namespace sphconv::reference {
namespace {

class BurgersAffine final : public Field<1> {
 public:
  BurgersAffine(double slope, double intercept, double V)
      : s_(slope), c_(intercept), V_(V) {}
  double operator()(const Point<1>& x, double t) const override {
    const double d = 1 + s_ * V_ * t;
    if (!(d > 0)) throw std::domain_error("burgers-linear-profile: past the blow-up time");
    return (s_ * x[0] + c_) / d;
  }

 private:
  double s_, c_, V_;
};

}  // namespace

template <int dim>
std::unique_ptr<Field<dim>> make_burgers_linear_profile(const ParamReader&,
                                                        const Problem& problem) {
  if constexpr (dim != 1) {
    throw ParameterError("kind", "burgers-linear-profile is 1D only");
  } else {
    if (problem.flux.kind != "burgers")
      throw ParameterError("flux", "\"burgers\" for burgers-linear-profile");
    if (problem.initial.kind != "affine")
      throw ParameterError("kind", "[initial] kind = \"affine\" for burgers-linear-profile");
    ParamReader ir(problem.initial.params);
    const double s = ir.vector("slope", 1, {1.0})[0];
    const double o = ir.vector("origin", 1, {0.0})[0];
    const double c = ir.number("intercept", 0.0) - s * o;  // u0 = s x + c
    ir.finish();
    return std::make_unique<BurgersAffine>(s, c, flux_velocity<1>(problem)[0]);
  }
}

SPHCONV_INSTANTIATE_MAKER(make_burgers_linear_profile)

}  // namespace sphconv::reference
