// A field whose values on a tensor grid cost less than one evaluation a
// point: a product form u = b + A Π_i g_i(x_i) takes d·m factors for m^d
// values.  The fixed Chebyshev rule (chebyshev_cell.hpp) asks it first when
// it samples a 2D or 3D cell.  The values equal the pointwise ones to a few
// ulps of max|u| (a product of exps against the exp of a sum: relative to a
// value far in a Gaussian's tail the difference grows with the exponent,
// ~80 ulps at e^{−75}, while its size against max|u| shrinks).
#pragma once

#include <array>
#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

template <int dim>
class TensorValues {
 public:
  virtual ~TensorValues() = default;
  // f[(i0 n1 + i1) n2 + i2] (row-major, the last axis fastest) = u at
  // (nodes[0][i0], nodes[1][i1], …) and time t.
  virtual void tensor_values(const std::array<std::vector<double>, dim>& nodes, double t,
                             std::vector<double>& f) const = 0;
};

}  // namespace sphconv::reference
