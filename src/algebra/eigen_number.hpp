// Teaches Eigen our exact Number as a scalar type, so Vector3 (and the matrices of the rotation
// toolkit) can be Eigen fixed-size objects. Number needs initialisation (it owns a ca_t), is not
// complex, and its arithmetic costs far more than a double's.
#pragma once

#include <Eigen/Core>

#include "number/number.hpp"

namespace Eigen {
template <>
struct NumTraits<qc::number::Number> : GenericNumTraits<qc::number::Number> {
  using Real = qc::number::Number;
  using NonInteger = qc::number::Number;
  using Nested = qc::number::Number;
  using Literal = qc::number::Number;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 4,
    AddCost = 40,
    MulCost = 60,
  };
};
}  // namespace Eigen
