// How far each foot and crutch tip moves over the cycle. In a periodic gait every limb advances exactly one
// stride; relaxed periodicity (joints periodic only within a tolerance) must still require it, and the
// physics checks measure it in every mode.
#pragma once

#include <vector>

#include "crutchgait/gait/contact_set.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

/// The point of a contact that advances one stride per cycle: a foot's first sphere (at the heel), a
/// crutch's tip.
inline int advancePoint(const Contact& contact) {
  return contact.spheres.front().point;
}

/// Displacement of every contact's advance point from configuration q0 to qf, in contact order.
template <class S>
std::vector<multibody::Vector3<S>> limbAdvances(const multibody::Model& model, const ContactSet& set,
                                                const Eigen::Matrix<S, Eigen::Dynamic, 1>& q0,
                                                const Eigen::Matrix<S, Eigen::Dynamic, 1>& qf) {
  using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  multibody::Data<S> start(model), end(model);
  const Vec zero = Vec::Zero(model.nq());
  multibody::forwardKinematics<S>(model, start, q0, zero, zero);
  multibody::forwardKinematics<S>(model, end, qf, zero, zero);
  std::vector<multibody::Vector3<S>> out;
  for (const Contact& c : set.contacts)
    out.push_back(multibody::pointPosition<S>(model, end, advancePoint(c)) -
                  multibody::pointPosition<S>(model, start, advancePoint(c)));
  return out;
}

}  // namespace crutchgait::gait
