#include "lib/method/vector_field.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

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
RotationField<dim>::RotationField(double omega, const Vec<dim>& center, const Vec<3>& axis)
    : omega_(omega), center_(center), axis_(axis) {
  const double n = axis.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("RotationField: the axis must be a nonzero finite vector");
  axis_ /= n;
}

template <int dim>
Vec<dim> RotationField<dim>::operator()(const Vec<dim>& x, double) const {
  Vec<dim> a = Vec<dim>::Zero();
  if constexpr (dim == 2) {
    a[0] = -omega_ * (x[1] - center_[1]);
    a[1] = omega_ * (x[0] - center_[0]);
  } else if constexpr (dim == 3) {
    a = omega_ * axis_.cross(x - center_);
  }
  return a;
}

template <int dim>
Vec<dim> RadialField<dim>::operator()(const Vec<dim>& x, double) const {
  const Vec<dim> r = x - center_;
  const double n = r.norm();
  return n > 0.0 ? Vec<dim>((scale_ / n) * r) : Vec<dim>(Vec<dim>::Zero());
}

template <int dim>
double RadialField<dim>::divergence(const Vec<dim>& x, double) const {
  const double n = (x - center_).norm();
  return n > 0.0 ? scale_ * (dim - 1) / n : 0.0;
}

template <int dim>
Vec<dim> RotatingField<dim>::operator()(const Vec<dim>&, double t) const {
  Vec<dim> v = v0_;
  if constexpr (dim >= 2) {
    const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
    v[0] = c * v0_[0] - s * v0_[1];
    v[1] = s * v0_[0] + c * v0_[1];
  }
  return v;
}

template class SineField<1>;
template class SineField<2>;
template class SineField<3>;
template class RotationField<1>;
template class RotationField<2>;
template class RotationField<3>;
template class RadialField<1>;
template class RadialField<2>;
template class RadialField<3>;
template class RadialLinearField<1>;
template class RadialLinearField<2>;
template class RadialLinearField<3>;
template class RotatingField<1>;
template class RotatingField<2>;
template class RotatingField<3>;

}  // namespace sphconv
