// A Gaussian whose centre, width, amplitude and base move with t:
//   u(x, t) = b(t) + A(t) exp(−|x − c(t)|² / w(t)²).
// A rigid rotation carries an isotropic Gaussian to one about the rotated
// centre, and the radial-linear outflow to one about a receding centre,
// wider and fainter (rotation_exact.cpp, radial_exact.cpp).  Evaluated as
// that Gaussian, such a solution costs one exp a point, not a rotation (two
// trigonometric values) or a foot (two exps) before the data's own exp, and
// its box cells take GaussianField's closed-form ∫u.  The parameters at t
// are computed once per thread and time.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>

#include "reference/box_integral.hpp"
#include "reference/initial_fields.hpp"

namespace sphconv::reference {

template <int dim>
class MovingGaussian final : public Field<dim>, public BoxIntegral<dim> {
 public:
  struct Parameters {
    Point<dim> center{};
    double width = 1.0, amplitude = 0.0, base = 0.0;
  };
  explicit MovingGaussian(std::function<Parameters(double)> at) : at_(std::move(at)), id_(next_id()) {}

  double operator()(const Point<dim>& x, double t) const override {
    const Parameters& p = at(t);
    double r2 = 0.0;
    for (int i = 0; i < dim; ++i) r2 += (x[i] - p.center[i]) * (x[i] - p.center[i]);
    return p.base + p.amplitude * std::exp(-r2 / (p.width * p.width));
  }
  std::optional<double> box_integral(const Box<dim>& cell, double t) const override {
    const Parameters& p = at(t);
    return GaussianField<dim>(p.center, p.width, p.amplitude, p.base).box_integral(cell, t);
  }

 private:
  // This thread's parameters at t (a memo per thread: const methods stay
  // safe from threads, Field's promise).
  const Parameters& at(double t) const {
    thread_local struct {
      std::uint64_t id = 0;
      double t = 0.0;
      Parameters p;
    } last;
    if (last.id != id_ || last.t != t) {
      last.p = at_(t);  // first: a throw leaves the memo as it was
      last.id = id_, last.t = t;
    }
    return last.p;
  }
  static std::uint64_t next_id() {
    static std::atomic<std::uint64_t> fields{0};
    return ++fields;
  }
  std::function<Parameters(double)> at_;
  std::uint64_t id_;
};

}  // namespace sphconv::reference
