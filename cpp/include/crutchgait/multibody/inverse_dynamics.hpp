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
    const Link& link = model.links()[i];
    Vector3<S> nm, h, na, ha;
    detail::linkMomentum(link, data.omega[i], data.velocity[i], nm, h);
    detail::linkMomentum(link, data.alpha[i], data.acceleration[i], na, ha);
    // f = I a + v x* (I v)
    data.moment[i] = na + data.omega[i].cross(nm) + data.velocity[i].cross(h);
    data.force[i] = ha + data.omega[i].cross(h);
  }
  for (const ExternalForce<S>& e : external) {
    const BodyFrame& f = model.bodyFrames()[e.body];
    const Matrix3<S> rt = data.world_rotation[f.link].transpose();
    const Vector3<S> r = f.rotation.template cast<S>() * e.point + f.translation.template cast<S>();
    const Vector3<S> fl = rt * e.force;
    data.force[f.link] -= fl;
    data.moment[f.link] -= r.cross(fl) + rt * e.moment;
  }
  for (int i = n - 1; i >= 0; --i) {
    const Link& link = model.links()[i];
    if (link.coordinate >= 0) {
      data.tau[link.coordinate] = link.type == MotionType::Rotation
                                      ? link.axis.template cast<S>().dot(data.moment[i])
                                      : link.axis.template cast<S>().dot(data.force[i]);
    }
    if (link.parent >= 0) {
      const Matrix3<S>& r = data.parent_rotation[i];
      const Vector3<S> fp = r * data.force[i];
      data.force[link.parent] += fp;
      data.moment[link.parent] += r * data.moment[i] + data.parent_translation[i].cross(fp);
    }
  }
  return data.tau;
}

}  // namespace crutchgait::multibody
