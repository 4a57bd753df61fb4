// The automatic-differentiation scalar of the project: CppAD::AD<double>, with Eigen support.
// Per-node functions are written once as templates on the scalar and taped with this type.
#pragma once

#include <cppad/cppad.hpp>
#include <cppad/example/cppad_eigen.hpp>

namespace crutchgait {
using ADScalar = CppAD::AD<double>;
}  // namespace crutchgait
