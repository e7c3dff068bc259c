// Small fixed-size vectors: every geometric type is templated on the dimension.
#pragma once

#include <Eigen/Core>

namespace sphconv {

template <int dim>
using Vec = Eigen::Matrix<double, dim, 1>;

}  // namespace sphconv
