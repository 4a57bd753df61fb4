// Joint accelerations as states driven by their jerks (controls), with ideal joint torques as controls:
// smooth kinematics, and the jerk weight penalizes the jerks.
#pragma once

#include "crutchgait/gait/actuation/actuation_setup.hpp"
#include "crutchgait/gait/choices.hpp"

namespace crutchgait::gait {

class TorqueJerkActuation : public IdealTorqueActuation {
 public:
  static Choice<Actuation> choice() {
    return {Actuation::TorqueJerk, "torque_jerk",
            "joint accelerations as states, their jerks and ideal joint torques as controls"};
  }
  TorqueJerkActuation() = default;
  explicit TorqueJerkActuation(ActuationSetup setup) : IdealTorqueActuation(std::move(setup)) {}

  int stateCount() const { return s_.nq(); }
  int controlCount() const { return s_.nq() + s_.na(); }
  void declareStates(VariableDeclarer& d) const { declareAccelerationStates(s_, d); }
  void declareControls(VariableDeclarer& d) const;
  template <class S>
  void derivatives(const ocp::Vector<S>& x, const ocp::Vector<S>& u, ocp::OutputView<S>& xdot) const {
    xdot.segment(s_.nq(), s_.nq()) = x.segment(2 * s_.nq(), s_.nq());
    xdot.segment(2 * s_.nq(), s_.nq()) = u.segment(0, s_.nq());
  }
  template <class S>
  ocp::Vector<S> accelerations(const ocp::Vector<S>& x, const ocp::Vector<S>& /*u*/) const {
    return x.segment(2 * s_.nq(), s_.nq());
  }
  template <class S>
  S activeTorque(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u, const ocp::Vector<S>& /*q*/,
                 const ocp::Vector<S>& /*qd*/, int k) const {
    return u[s_.nq() + k];
  }
  /// The ideal torque plus the joint's passive torque: what the joint delivers.
  template <class S>
  S torque(const ocp::Vector<S>& x, const ocp::Vector<S>& u, const ocp::Vector<S>& q,
           const ocp::Vector<S>& qd, int k) const {
    return activeTorque(x, u, q, qd, k) + passiveTorque(q, qd, k);
  }
  /// Jerks, relative to 100 rad/s^3.
  template <class S>
  S jerk(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u) const {
    S sum(0);
    for (int i = 0; i < s_.nq(); ++i) sum += (u[i] / 100.0) * (u[i] / 100.0);
    return sum;
  }
  void guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const;
};

}  // namespace crutchgait::gait
