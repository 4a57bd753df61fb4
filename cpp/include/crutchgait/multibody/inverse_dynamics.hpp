// Inverse dynamics by the recursive Newton-Euler algorithm, with external forces applied at body points.
#pragma once

#include <vector>

#include "crutchgait/multibody/kinematics.hpp"

namespace crutchgait::multibody {

/// A force (and free moment), both in world coordinates, applied at a point given in a body frame.
template <class S>
struct ExternalForce {
  int body = 0;
  Vector3<S> point = Vector3<S>::Zero();
  Vector3<S> force = Vector3<S>::Zero();
  Vector3<S> moment = Vector3<S>::Zero();
};

namespace detail {

/// Spatial momentum (moment about the link origin, linear) of a link with spatial velocity (w, v).
template <class S>
void linkMomentum(const Link& link, const Vector3<S>& w, const Vector3<S>& v, Vector3<S>& n, Vector3<S>& h) {
  const Vector3<S> c = link.com.template cast<S>();
  h = S(link.mass) * (v + w.cross(c));
  n = link.inertia.template cast<S>() * w + c.cross(h);
}

/// The inertial spatial force f = I a + v x* (I v) of the mass `link` holds (its mass, centre of mass and
/// inertia in link i's frame) moving with link i: moment about the link origin, force; link frame.
template <class S>
void inertialForce(const Link& link, const Data<S>& data, int i, Vector3<S>& moment, Vector3<S>& force) {
  Vector3<S> nm, h, na, ha;
  linkMomentum(link, data.omega[i], data.velocity[i], nm, h);
  linkMomentum(link, data.alpha[i], data.acceleration[i], na, ha);
  moment = na + data.omega[i].cross(nm) + data.velocity[i].cross(h);
  force = ha + data.omega[i].cross(h);
}

/// An external force in the frame of the link its body sits on: moment about the link origin, force.
template <class S>
void externalInLink(const Model& model, const Data<S>& data, const ExternalForce<S>& e, Vector3<S>& moment,
                    Vector3<S>& force) {
  const BodyFrame& f = model.bodyFrames()[e.body];
  const Matrix3<S> rt = data.world_rotation[f.link].transpose();
  const Vector3<S> r = f.rotation.template cast<S>() * e.point + f.translation.template cast<S>();
  force = rt * e.force;
  moment = r.cross(force) + rt * e.moment;
}

/// A spatial force on link i (link frame, about its origin) in the frame of its parent link.
template <class S>
void toParent(const Data<S>& data, int i, const Vector3<S>& moment, const Vector3<S>& force,
              Vector3<S>& parent_moment, Vector3<S>& parent_force) {
  const Matrix3<S>& r = data.parent_rotation[i];
  parent_force = r * force;
  parent_moment = r * moment + data.parent_translation[i].cross(parent_force);
}

}  // namespace detail

/// Generalized forces tau = M(q) qdd + h(q, qd) - J^T f_ext; written to data.tau and returned.
/// Also leaves the full kinematics (with gravity folded into the accelerations) in `data`.
template <class S>
const VectorX<S>& inverseDynamics(const Model& model, Data<S>& data, const ConstVectorRef<S>& q,
                                  const ConstVectorRef<S>& qd, const ConstVectorRef<S>& qdd,
                                  const std::vector<ExternalForce<S>>& external = {}) {
  const Vector3<S> base = -model.gravity().template cast<S>();
  const int n = model.numLinks();
  for (int i = 0; i < n; ++i) {
    detail::propagateLink(model, data, i, q, qd, qdd, base);
    detail::inertialForce(model.links()[i], data, i, data.moment[i], data.force[i]);
  }
  for (const ExternalForce<S>& e : external) {
    const int link = model.bodyFrames()[e.body].link;
    Vector3<S> moment, force;
    detail::externalInLink(model, data, e, moment, force);
    data.force[link] -= force;
    data.moment[link] -= moment;
  }
  for (int i = n - 1; i >= 0; --i) {
    const Link& link = model.links()[i];
    if (link.coordinate >= 0) {
      data.tau[link.coordinate] = link.type == MotionType::Rotation
                                      ? link.axis.template cast<S>().dot(data.moment[i])
                                      : link.axis.template cast<S>().dot(data.force[i]);
    }
    if (link.parent >= 0) {
      Vector3<S> moment, force;
      detail::toParent(data, i, data.moment[i], data.force[i], moment, force);
      data.force[link.parent] += force;
      data.moment[link.parent] += moment;
    }
  }
  return data.tau;
}

}  // namespace crutchgait::multibody
