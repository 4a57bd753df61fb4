// Joint-space mass matrix by the composite rigid-body algorithm.
#pragma once

#include "crutchgait/multibody/kinematics.hpp"

namespace crutchgait::multibody {

namespace detail {

template <class S>
Matrix3<S> skew(const Vector3<S>& v) {
  Matrix3<S> m;
  m << S(0), -v.z(), v.y(), v.z(), S(0), -v.x(), -v.y(), v.x(), S(0);
  return m;
}

/// 6x6 spatial inertia of a link at its origin, mapping (angular, linear) motion to (moment, force).
template <class S>
Eigen::Matrix<S, 6, 6> spatialInertia(const Link& link) {
  const Matrix3<S> cx = skew<S>(link.com.template cast<S>());
  const S m(link.mass);
  Eigen::Matrix<S, 6, 6> i;
  i.template topLeftCorner<3, 3>() = link.inertia.template cast<S>() + m * cx * cx.transpose();
  i.template topRightCorner<3, 3>() = m * cx;
  i.template bottomLeftCorner<3, 3>() = m * cx.transpose();
  i.template bottomRightCorner<3, 3>() = m * Matrix3<S>::Identity();
  return i;
}

/// Motion subspace (one column) of a link.
template <class S>
Eigen::Matrix<S, 6, 1> motionSubspace(const Link& link) {
  Eigen::Matrix<S, 6, 1> s = Eigen::Matrix<S, 6, 1>::Zero();
  const Vector3<S> axis = link.axis.template cast<S>();
  if (link.type == MotionType::Rotation)
    s.template head<3>() = axis;
  else
    s.template tail<3>() = axis;
  return s;
}

/// Transform a spatial force from a link frame to its parent's frame.
template <class S>
Eigen::Matrix<S, 6, 1> forceToParent(const Matrix3<S>& r, const Vector3<S>& p,
                                     const Eigen::Matrix<S, 6, 1>& f) {
  Eigen::Matrix<S, 6, 1> out;
  const Vector3<S> fp = r * f.template tail<3>();
  out.template head<3>() = r * f.template head<3>() + p.cross(fp);
  out.template tail<3>() = fp;
  return out;
}

}  // namespace detail

/// M(q), written to data.mass_matrix (full symmetric) and returned.
template <class S>
const MatrixX<S>& massMatrix(const Model& model, Data<S>& data, const ConstVectorRef<S>& q) {
  const int n = model.numLinks();
  for (int i = 0; i < n; ++i) {
    const Link& link = model.links()[i];
    linkPlacement(link, link.coordinate >= 0 ? q[link.coordinate] : S(0), data.parent_rotation[i],
                  data.parent_translation[i]);
    data.composite[i] = detail::spatialInertia<S>(link);
  }
  data.mass_matrix.setZero();
  for (int i = n - 1; i >= 0; --i) {
    const Link& link = model.links()[i];
    const Matrix3<S>& r = data.parent_rotation[i];
    const Vector3<S>& p = data.parent_translation[i];
    if (link.parent >= 0) {
      // I_parent += X^T I X, with X the motion transform parent -> link.
      Eigen::Matrix<S, 6, 6> x = Eigen::Matrix<S, 6, 6>::Zero();
      const Matrix3<S> e = r.transpose();
      x.template topLeftCorner<3, 3>() = e;
      x.template bottomRightCorner<3, 3>() = e;
      x.template bottomLeftCorner<3, 3>() = -e * detail::skew<S>(p);
      data.composite[link.parent] += x.transpose() * data.composite[i] * x;
    }
    if (link.coordinate < 0) continue;
    Eigen::Matrix<S, 6, 1> f = data.composite[i] * detail::motionSubspace<S>(link);
    const int ci = link.coordinate;
    data.mass_matrix(ci, ci) = detail::motionSubspace<S>(link).dot(f);
    for (int j = i; model.links()[j].parent >= 0;) {
      f = detail::forceToParent<S>(data.parent_rotation[j], data.parent_translation[j], f);
      j = model.links()[j].parent;
      const Link& lj = model.links()[j];
      if (lj.coordinate < 0) continue;
      data.mass_matrix(lj.coordinate, ci) = detail::motionSubspace<S>(lj).dot(f);
      data.mass_matrix(ci, lj.coordinate) = data.mass_matrix(lj.coordinate, ci);
    }
  }
  return data.mass_matrix;
}

}  // namespace crutchgait::multibody
