// Forward dynamics: qdd = M(q)^-1 (tau - h(q, qd) + J^T f_ext).
#pragma once

#include <Eigen/Cholesky>

#include "crutchgait/multibody/inverse_dynamics.hpp"
#include "crutchgait/multibody/mass_matrix.hpp"

namespace crutchgait::multibody {

template <class S>
VectorX<S> forwardDynamics(const Model& model, Data<S>& data, const ConstVectorRef<S>& q,
                           const ConstVectorRef<S>& qd, const ConstVectorRef<S>& tau,
                           const std::vector<ExternalForce<S>>& external = {}) {
  const VectorX<S> zero = VectorX<S>::Zero(model.nq());
  const VectorX<S> bias = inverseDynamics(model, data, q, qd, zero, external);
  const MatrixX<S>& m = massMatrix(model, data, q);
  return m.ldlt().solve(tau - bias);
}

}  // namespace crutchgait::multibody
