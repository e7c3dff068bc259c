// A Gaussian whose centre, width, amplitude and base move with t:
//   u(x, t) = b(t) + A(t) exp(−|x − c(t)|² / w(t)²).
// A rigid rotation carries an isotropic Gaussian to one about the rotated
// centre, and the radial-linear outflow to one about a receding centre,
// wider and fainter (rotation_exact.cpp, radial_exact.cpp).  Evaluated as
// that Gaussian, such a solution costs one exp a point, not a rotation (two
// trigonometric values) or a foot (two exps) before the data's own exp, and
// its box cells take GaussianField's closed-form ∫u and its tensor grids
// GaussianField's product form.  The Gaussian at t is
// built once per thread and time.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

#include "reference/box_integral.hpp"
#include "reference/initial_fields.hpp"
#include "reference/tensor_values.hpp"

namespace sphconv::reference {

template <int dim>
class MovingGaussian final : public Field<dim>, public BoxIntegral<dim>, public TensorValues<dim> {
 public:
  // at(t): the Gaussian at time t.
  explicit MovingGaussian(std::function<GaussianField<dim>(double)> at) : at_(std::move(at)), id_(next_id()) {}

  double operator()(const Point<dim>& x, double t) const override { return at(t)(x, t); }
  std::optional<double> box_integral(const Box<dim>& cell, double t) const override {
    return at(t).box_integral(cell, t);
  }
  void tensor_values(const std::array<std::vector<double>, dim>& nodes, double t,
                     std::vector<double>& f) const override {
    at(t).tensor_values(nodes, t, f);
  }

 private:
  // This thread's Gaussian at t (a memo per thread: const methods stay safe
  // from threads, Field's promise).
  const GaussianField<dim>& at(double t) const {
    thread_local struct {
      std::uint64_t id = 0;
      double t = 0.0;
      std::optional<GaussianField<dim>> g;
    } last;
    if (last.id != id_ || last.t != t) {
      last.g.emplace(at_(t));  // first: a throw leaves the memo's key as it was
      last.id = id_, last.t = t;
    }
    return *last.g;
  }
  static std::uint64_t next_id() {
    static std::atomic<std::uint64_t> fields{0};
    return ++fields;
  }
  std::function<GaussianField<dim>(double)> at_;
  std::uint64_t id_;
};

}  // namespace sphconv::reference
