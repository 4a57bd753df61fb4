// Forward kinematics: link poses, velocities and (true, gravity-free) accelerations; positions,
// velocities and accelerations of body-fixed points in the world frame.
#pragma once

#include "crutchgait/multibody/data.hpp"

namespace crutchgait::multibody {

namespace detail {
template <class T>
struct NonDeduced {
  using type = T;
};
}  // namespace detail

/// Read-only vector argument; the scalar type is deduced from the Data<S> argument alone, so any Eigen
/// vector expression of that scalar can be passed.
template <class S>
using ConstVectorRef = typename detail::NonDeduced<Eigen::Ref<const VectorX<S>>>::type;

namespace detail {

/// One link of the forward pass: pose, spatial velocity and spatial acceleration from those of the parent.
/// `base_acceleration` is the ground's spatial linear acceleration (zero, or -gravity for RNEA).
template <class S>
void propagateLink(const Model& model, Data<S>& data, int i, const ConstVectorRef<S>& q,
                   const ConstVectorRef<S>& qd, const ConstVectorRef<S>& qdd,
                   const Vector3<S>& base_acceleration) {
  const Link& link = model.links()[i];
  const S qi = link.coordinate >= 0 ? q[link.coordinate] : S(0);
  linkPlacement(link, qi, data.parent_rotation[i], data.parent_translation[i]);
  const Matrix3<S>& r = data.parent_rotation[i];
  const Vector3<S>& p = data.parent_translation[i];
  const Matrix3<S> rt = r.transpose();
  if (link.parent < 0) {
    data.world_rotation[i] = r;
    data.world_translation[i] = p;
    data.omega[i].setZero();
    data.velocity[i].setZero();
    data.alpha[i].setZero();
    data.acceleration[i] = rt * base_acceleration;
  } else {
    const int pi = link.parent;
    data.world_rotation[i] = data.world_rotation[pi] * r;
    data.world_translation[i] = data.world_translation[pi] + data.world_rotation[pi] * p;
    data.omega[i] = rt * data.omega[pi];
    data.velocity[i] = rt * (data.velocity[pi] + data.omega[pi].cross(p));
    data.alpha[i] = rt * data.alpha[pi];
    data.acceleration[i] = rt * (data.acceleration[pi] + data.alpha[pi].cross(p));
  }
  if (link.coordinate < 0) return;
  const Vector3<S> axis = link.axis.template cast<S>();
  const S v = qd[link.coordinate];
  const S a = qdd[link.coordinate];
  if (link.type == MotionType::Rotation) {
    // a += S qdd + v x (S qd), with S = (axis, 0).
    data.alpha[i] += data.omega[i].cross(axis) * v + axis * a;
    data.acceleration[i] += data.velocity[i].cross(axis) * v;
    data.omega[i] += axis * v;
  } else {
    // S = (0, axis): only the linear part changes.
    data.acceleration[i] += data.omega[i].cross(axis) * v + axis * a;
    data.velocity[i] += axis * v;
  }
}

}  // namespace detail

/// Poses, velocities and accelerations of every link (accelerations without gravity).
template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const ConstVectorRef<S>& q,
                       const ConstVectorRef<S>& qd, const ConstVectorRef<S>& qdd) {
  const Vector3<S> zero = Vector3<S>::Zero();
  for (int i = 0; i < model.numLinks(); ++i) detail::propagateLink(model, data, i, q, qd, qdd, zero);
}

/// Poses only (velocities and accelerations are computed for zero rates).
template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const ConstVectorRef<S>& q) {
  const VectorX<S> zero = VectorX<S>::Zero(model.nq());
  forwardKinematics(model, data, q, zero, zero);
}

/// Position in the world of a point given in a body frame (after forwardKinematics).
template <class S>
Vector3<S> bodyPointPosition(const Model& model, const Data<S>& data, int body, const Vector3<S>& point) {
  const BodyFrame& f = model.bodyFrames()[body];
  const Vector3<S> r = f.rotation.template cast<S>() * point + f.translation.template cast<S>();
  return data.world_translation[f.link] + data.world_rotation[f.link] * r;
}

template <class S>
Vector3<S> bodyPointVelocity(const Model& model, const Data<S>& data, int body, const Vector3<S>& point) {
  const BodyFrame& f = model.bodyFrames()[body];
  const Vector3<S> r = f.rotation.template cast<S>() * point + f.translation.template cast<S>();
  return data.world_rotation[f.link] * (data.velocity[f.link] + data.omega[f.link].cross(r));
}

template <class S>
Vector3<S> bodyPointAcceleration(const Model& model, const Data<S>& data, int body, const Vector3<S>& point) {
  const BodyFrame& f = model.bodyFrames()[body];
  const int l = f.link;
  const Vector3<S> r = f.rotation.template cast<S>() * point + f.translation.template cast<S>();
  const Vector3<S> w = data.omega[l];
  return data.world_rotation[l] *
         (data.acceleration[l] + data.alpha[l].cross(r) + w.cross(data.velocity[l] + w.cross(r)));
}

/// Named-point helpers (PointSpec).
template <class S>
Vector3<S> pointPosition(const Model& model, const Data<S>& data, int point) {
  return bodyPointPosition<S>(model, data, model.pointBody(point),
                              model.points()[point].location.template cast<S>());
}
template <class S>
Vector3<S> pointVelocity(const Model& model, const Data<S>& data, int point) {
  return bodyPointVelocity<S>(model, data, model.pointBody(point),
                              model.points()[point].location.template cast<S>());
}
template <class S>
Vector3<S> pointAcceleration(const Model& model, const Data<S>& data, int point) {
  return bodyPointAcceleration<S>(model, data, model.pointBody(point),
                                  model.points()[point].location.template cast<S>());
}

/// World orientation of a body frame (after forwardKinematics).
template <class S>
Matrix3<S> bodyRotation(const Model& model, const Data<S>& data, int body) {
  const BodyFrame& f = model.bodyFrames()[body];
  return data.world_rotation[f.link] * f.rotation.template cast<S>();
}

}  // namespace crutchgait::multibody
