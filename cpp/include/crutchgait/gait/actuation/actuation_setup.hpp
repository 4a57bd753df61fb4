// What every actuation model of the gait problem shares: what it is built from, how it declares its
// variables, and the trajectories its guess columns are made of. A model owns the states after the
// positions and speeds (x = [q, qd, model states, ...]) and the first controls (u = [model controls, ...]).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/gait/actuation/passive_joints.hpp"
#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::gait {

struct GaitResult;

struct ActuationSetup {
  std::vector<std::string> coordinates;    ///< every coordinate of the model, in order
  std::vector<int> actuated;               ///< the actuated ones (all but the pelvis)
  double torque_scale = 1.0;               ///< N m, normalizes torques in the effort term
  std::vector<ocp::Bounds> torque_bounds;  ///< per actuated coordinate: ideal torque bounds [N m]
  std::vector<biomech::MtgPair> mtg;       ///< one per actuated coordinate (mtg)
  bool activation_dynamics = false;        ///< mtg
  std::vector<PassiveJoint> passive;       ///< one per actuated coordinate, or none (ideal torques)
  int nq() const { return static_cast<int>(coordinates.size()); }
  int na() const { return static_cast<int>(actuated.size()); }
  const std::string& actuatedName(int k) const { return coordinates[actuated[k]]; }
};

/// Declares a model's states or controls with their bounds and scaling magnitudes.
class VariableDeclarer {
 public:
  VariableDeclarer(ocp::Phase& phase, std::map<std::string, double>& magnitudes)
      : phase_(phase), magnitudes_(magnitudes) {}
  void state(const std::string& name, ocp::Bounds bounds, double magnitude = 0.0);
  void control(const std::string& name, ocp::Bounds bounds, double magnitude = 0.0);

 private:
  ocp::Phase& phase_;
  std::map<std::string, double>& magnitudes_;
};

/// Joint accelerations, as states (torque_jerk) or controls: "<coordinate>_accel".
inline constexpr double kAccelerationBound = 1000.0;    // rad/s^2 or m/s^2
inline constexpr double kAccelerationMagnitude = 20.0;  // scaling
void declareAccelerationStates(const ActuationSetup& setup, VariableDeclarer& d);
void declareAccelerationControls(const ActuationSetup& setup, VariableDeclarer& d);
/// Ideal joint torques "<coordinate>_torque" of the actuated coordinates.
void declareTorqueStates(const ActuationSetup& setup, VariableDeclarer& d);
void declareTorqueControls(const ActuationSetup& setup, VariableDeclarer& d);

/// The guess's trajectories at its samples (rows), from which a model fills its columns.
struct GuessTrajectories {
  Eigen::MatrixXd q, qd, qdd, jerk;  ///< samples x nq
  Eigen::MatrixXd tau, tau_rate;     ///< samples x actuated: inverse dynamics within the torque bound
};

/// Sets column `name` of a phase guess to column j of `values`.
void setGuessColumn(ocp::PhaseGuess& guess, const std::string& name, const Eigen::MatrixXd& values, int j);

/// What the ideal-torque models share: their setup, the effort of ideal torques, the passive joint
/// torques added to them, and no result columns of their own.
class IdealTorqueActuation {
 public:
  IdealTorqueActuation() = default;
  explicit IdealTorqueActuation(ActuationSetup setup) : s_(std::move(setup)) {}
  /// sum_k (tau_k / torque scale)^2.
  template <class S, class Torques>
  S effort(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& /*u*/, const Torques& torques) const {
    S sum(0);
    for (int k = 0; k < static_cast<int>(torques.size()); ++k)
      sum += (torques[k] / s_.torque_scale) * (torques[k] / s_.torque_scale);
    return sum;
  }
  /// Range-limit torque plus damping of actuated coordinate k (0 without passive torques).
  template <class S>
  S passiveTorque(const ocp::Vector<S>& q, const ocp::Vector<S>& qd, int k) const {
    if (s_.passive.empty()) return S(0);
    const int i = s_.actuated[k];
    return s_.passive[k].torque(q[i], qd[i]);
  }
  void prepareResult(GaitResult&, int) const {}
  void recordSample(int, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                    const Eigen::VectorXd&, GaitResult&) const {}

 protected:
  ActuationSetup s_;
};

}  // namespace crutchgait::gait
