// What the gait problem computes once per node and every path constraint and objective term reads:
// the node's variables, kinematics, contact forces, inverse dynamics and joint torques.
#pragma once

#include <optional>
#include <vector>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/gait/contact_set.hpp"
#include "crutchgait/multibody/data.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::gait {

using AD = ADScalar;
using VectorAD = Eigen::Matrix<AD, Eigen::Dynamic, 1>;

struct NodeContext {
  const ocp::NodeInput<AD>* in = nullptr;  ///< the node's states x and controls u
  VectorAD q, qd, qdd;
  VectorAD tau_id;           ///< inverse dynamics of every coordinate under the contact forces
  VectorAD joint_torque;     ///< per actuated coordinate: actuator plus passive torque (= tau_id)
  VectorAD active_torque;    ///< per actuated coordinate: the actuator's own (ideal torque, MTG active)
  ContactState<AD> contact;  ///< what the inverse dynamics uses
  /// The contact laws' resultant per contact (with contact.grf = "controls", contact.resultant holds the
  /// force variables instead).
  std::vector<multibody::Vector3<AD>> law_resultant;
  std::optional<multibody::Data<AD>> data;  ///< link poses and velocities at (q, qd)

  const VectorAD& x() const { return in->x; }
  const VectorAD& u() const { return in->u; }
};

/// A bounds-checked view of consecutive entries of a node output (one constraint group's rows).
using OutputSlice = ocp::OutputView<AD>;

}  // namespace crutchgait::gait
