// Preallocated workspace of the multibody algorithms for one scalar type. Sized once from a Model; the
// algorithms never allocate.
#pragma once

#include <vector>

#include "crutchgait/multibody/model.hpp"
#include "crutchgait/multibody/spatial.hpp"

namespace crutchgait::multibody {

template <class S>
struct Data {
  explicit Data(const Model& model)
      : parent_rotation(model.numLinks()),
        parent_translation(model.numLinks()),
        world_rotation(model.numLinks()),
        world_translation(model.numLinks()),
        omega(model.numLinks()),
        velocity(model.numLinks()),
        alpha(model.numLinks()),
        acceleration(model.numLinks()),
        moment(model.numLinks()),
        force(model.numLinks()),
        composite(model.numLinks()),
        tau(model.nq()),
        mass_matrix(model.nq(), model.nq()),
        column(model.nq()) {}

  // Per link, in link coordinates unless named "world".
  std::vector<Matrix3<S>> parent_rotation;        ///< parent_R_link
  std::vector<Vector3<S>> parent_translation;     ///< link origin in the parent link frame
  std::vector<Matrix3<S>> world_rotation;         ///< world_R_link
  std::vector<Vector3<S>> world_translation;      ///< link origin in the world frame
  std::vector<Vector3<S>> omega;                  ///< angular velocity
  std::vector<Vector3<S>> velocity;               ///< velocity of the link origin
  std::vector<Vector3<S>> alpha;                  ///< spatial acceleration, angular part
  std::vector<Vector3<S>> acceleration;           ///< spatial acceleration, linear part
  std::vector<Vector3<S>> moment;                 ///< spatial force transmitted by the joint, moment part
  std::vector<Vector3<S>> force;                  ///< ... force part
  std::vector<Eigen::Matrix<S, 6, 6>> composite;  ///< composite rigid-body inertia (CRBA)
  VectorX<S> tau;
  MatrixX<S> mass_matrix;
  VectorX<S> column;
};

}  // namespace crutchgait::multibody
