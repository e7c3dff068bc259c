#include "lib/method/vector_field.hpp"

#include <cmath>
#include <numbers>

namespace sphconv {

template <int dim>
Vec<dim> SineField<dim>::operator()(const Vec<dim>& x, double) const {
  Vec<dim> a = Vec<dim>::Zero();
  a[0] = amplitude_ * std::sin(2.0 * std::numbers::pi * (x[0] - origin_) / period_);
  return a;
}

template <int dim>
double SineField<dim>::divergence(const Vec<dim>& x, double) const {
  const double k = 2.0 * std::numbers::pi / period_;
  return amplitude_ * k * std::cos(k * (x[0] - origin_));
}

template <int dim>
Vec<dim> RotationField<dim>::operator()(const Vec<dim>& x, double) const {
  Vec<dim> a = Vec<dim>::Zero();
  if constexpr (dim >= 2) {
    a[0] = -omega_ * (x[1] - center_[1]);
    a[1] = omega_ * (x[0] - center_[0]);
  }
  return a;
}

template class SineField<1>;
template class SineField<2>;
template class SineField<3>;
template class RotationField<1>;
template class RotationField<2>;
template class RotationField<3>;

}  // namespace sphconv
