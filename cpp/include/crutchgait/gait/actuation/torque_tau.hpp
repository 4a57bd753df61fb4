// Ideal joint torques as states, driven by their rates (controls): torques are continuous in time, and the
// jerk weight penalizes the torque rates. Accelerations are controls.
#pragma once

#include "crutchgait/gait/actuation/actuation_setup.hpp"
#include "crutchgait/gait/choices.hpp"

namespace crutchgait::gait {

class TorqueTauActuation : public IdealTorqueActuation {
 public:
  static Choice<Actuation> choice() {
    return {Actuation::TorqueTau, "torque_tau", "ideal joint torques as states, their rates as controls"};
  }
  TorqueTauActuation() = default;
  explicit TorqueTauActuation(ActuationSetup setup) : IdealTorqueActuation(std::move(setup)) {}

  int stateCount() const { return s_.na(); }
  int controlCount() const { return s_.nq() + s_.na(); }
  void declareStates(VariableDeclarer& d) const { declareTorqueStates(s_, d); }
  void declareControls(VariableDeclarer& d) const;
  template <class S>
  void derivatives(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u, ocp::OutputView<S>& xdot) const {
    xdot.segment(s_.nq(), s_.nq()) = u.segment(0, s_.nq());
    xdot.segment(2 * s_.nq(), s_.na()) = u.segment(s_.nq(), s_.na());
  }
  template <class S>
  ocp::Vector<S> accelerations(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u) const {
    return u.segment(0, s_.nq());
  }
  template <class S>
  S activeTorque(const ocp::Vector<S>& x, const ocp::Vector<S>& /*u*/, const ocp::Vector<S>& /*q*/,
                 const ocp::Vector<S>& /*qd*/, int k) const {
    return x[2 * s_.nq() + k];
  }
  /// The ideal torque plus the joint's passive torque: what the joint delivers.
  template <class S>
  S torque(const ocp::Vector<S>& x, const ocp::Vector<S>& u, const ocp::Vector<S>& q,
           const ocp::Vector<S>& qd, int k) const {
    return activeTorque(x, u, q, qd, k) + passiveTorque(q, qd, k);
  }
  /// Torque rates, relative to 10 torque scales per second.
  template <class S>
  S jerk(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u) const {
    S sum(0);
    for (int k = 0; k < s_.na(); ++k) {
      const S r = u[s_.nq() + k] / (10.0 * s_.torque_scale);
      sum += r * r;
    }
    return sum;
  }
  void guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const;
};

}  // namespace crutchgait::gait
