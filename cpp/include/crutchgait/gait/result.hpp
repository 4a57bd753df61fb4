// The result of a crutch-gait run, converged or not: the optimal-control result plus the trajectories a
// biomechanist reads (coordinates, torques, activations, contact forces per foot and crutch), in SI units,
// sampled at the state nodes of the mesh.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "crutchgait/gait/choices.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

namespace crutchgait::gait {

/// Named columns over time (rows = samples).
struct TimeSeries {
  std::vector<std::string> names;
  Eigen::MatrixXd values;                     ///< samples x names
  int column(const std::string& name) const;  ///< -1 when absent
  bool empty() const { return names.empty(); }
};

/// One ground contact (a foot or a crutch tip), in world coordinates (x forward, y up, z right).
struct ContactTrajectory {
  std::string name;  ///< e.g. "foot_r", "crutch_l" — prefix of the OpenSim external-load columns
  ContactKind kind;
  Side side;
  ContactRole role;
  Eigen::MatrixXd force;   ///< samples x 3 [N], acting on the body
  Eigen::MatrixXd point;   ///< samples x 3 [m]: centre of pressure on the ground (biomech::footWrench)
  Eigen::MatrixXd torque;  ///< samples x 3 [N m]: free moment about `point`
};

struct GaitResult {
  GaitConfig config;           ///< as run
  multibody::ModelSpec model;  ///< the model that was simulated
  nlp::OcpResult ocp;          ///< status, iterate, history, objective terms, violations, timing

  Eigen::VectorXd time;  ///< [s], the state nodes of the mesh (first = 0, last = cycle duration)
  TimeSeries coordinates, speeds, accelerations;  ///< by coordinate name; rad, m (and their rates)
  TimeSeries joint_torques_id;        ///< inverse dynamics incl. contact forces, actuated coordinates [N m]
  TimeSeries joint_torques_actuator;  ///< what the actuators produce [N m]
  TimeSeries residuals;               ///< pelvis residual forces/moments [N, N m]
  TimeSeries activations;     ///< MTG activations, "<coordinate>:flexion" style names; empty otherwise
  TimeSeries mtg_components;  ///< MTG active/passive torque components [N m]; empty otherwise
  std::vector<ContactTrajectory> contacts;

  double body_weight_n = 0.0;                   ///< body mass x g
  double system_weight_n = 0.0;                 ///< body plus crutches x g
  double distance_m = 0.0;                      ///< forward distance travelled over the cycle
  std::map<std::string, std::string> versions;  ///< crutchgait, Ipopt, compiler, ...

  bool success() const { return ocp.success; }
};

}  // namespace crutchgait::gait
