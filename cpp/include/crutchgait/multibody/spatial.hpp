// Small spatial-algebra helpers, templated on the scalar type. Spatial motion vectors are (angular,
// linear) pairs at a link origin in link coordinates; spatial forces are (moment, force) pairs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::multibody {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

/// Rotation by angle q about a constant unit axis (Rodrigues), valid for any scalar type.
template <class S>
Matrix3<S> axisRotation(const Vec3& axis, const S& q) {
  using std::cos;
  using std::sin;
  const S c = cos(q);
  const S s = sin(q);
  const S t = S(1) - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3<S> r;
  r(0, 0) = c + t * (x * x);
  r(0, 1) = t * (x * y) - s * z;
  r(0, 2) = t * (x * z) + s * y;
  r(1, 0) = t * (x * y) + s * z;
  r(1, 1) = c + t * (y * y);
  r(1, 2) = t * (y * z) - s * x;
  r(2, 0) = t * (x * z) - s * y;
  r(2, 1) = t * (y * z) + s * x;
  r(2, 2) = c + t * (z * z);
  return r;
}

/// Pose of a link frame in its parent link frame for coordinate value q (q unused for fixed links).
template <class S>
void linkPlacement(const Link& link, const S& q, Matrix3<S>& rotation, Vector3<S>& translation) {
  const Matrix3<S> r0 = link.rotation.template cast<S>();
  translation = link.translation.template cast<S>();
  if (link.coordinate < 0) {
    rotation = r0;
  } else if (link.type == MotionType::Rotation) {
    rotation = r0 * axisRotation<S>(link.axis, q);
  } else {
    rotation = r0;
    translation += r0 * (link.axis.template cast<S>() * q);
  }
}

}  // namespace crutchgait::multibody
