// Total centre of mass, kinetic and potential energy (after forwardKinematics with the same state).
#pragma once

#include "crutchgait/multibody/inverse_dynamics.hpp"

namespace crutchgait::multibody {

/// Centre of mass of the whole model in the world frame.
template <class S>
Vector3<S> centerOfMass(const Model& model, const Data<S>& data) {
  Vector3<S> sum = Vector3<S>::Zero();
  for (int i = 0; i < model.numLinks(); ++i) {
    const Link& link = model.links()[i];
    if (link.mass == 0.0) continue;
    sum += S(link.mass) * (data.world_translation[i] + data.world_rotation[i] * link.com.template cast<S>());
  }
  return sum / S(model.totalMass());
}

template <class S>
S kineticEnergy(const Model& model, const Data<S>& data) {
  S energy(0);
  for (int i = 0; i < model.numLinks(); ++i) {
    Vector3<S> n, h;
    detail::linkMomentum(model.links()[i], data.omega[i], data.velocity[i], n, h);
    energy += S(0.5) * (data.omega[i].dot(n) + data.velocity[i].dot(h));
  }
  return energy;
}

/// Gravitational potential energy, zero at the world origin.
template <class S>
S potentialEnergy(const Model& model, const Data<S>& data) {
  return -S(model.totalMass()) * model.gravity().template cast<S>().dot(centerOfMass(model, data));
}

}  // namespace crutchgait::multibody
