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
#include "crutchgait/gait/continuation.hpp"
#include "crutchgait/gait/physics_check.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/nlp/interval_error.hpp"
#include "crutchgait/nlp/mesh_refinement.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

namespace crutchgait::gait {

/// Named columns over time (rows = samples).
struct TimeSeries {
  std::vector<std::string> names;
  Eigen::MatrixXd values;                     ///< samples x names
  int column(const std::string& name) const;  ///< -1 when absent
  bool empty() const { return names.empty(); }
};

/// The part of a contact's load one body carries (a foot's calcn or toes; a crutch's whole load).
struct BodyLoad {
  std::string body;                      ///< the model body it acts on
  Eigen::MatrixXd force, point, torque;  ///< samples x 3, as in ContactTrajectory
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
  std::vector<BodyLoad> body_loads;  ///< per body its spheres sit on; they sum to the contact's wrench
};

struct GaitResult {
  GaitConfig config;           ///< as run
  multibody::ModelSpec model;  ///< the model that was simulated
  nlp::OcpResult ocp;          ///< status, iterate, history, objective terms, violations, timing

  /// [s], the state nodes of the mesh (first = 0, last = cycle duration). Every sample but the last is a
  /// collocation point; the last, t = T, is the first shifted by the stride with full periodicity (so its
  /// dynamics hold exactly) and the interval polynomials' end values otherwise.
  Eigen::VectorXd time;
  TimeSeries coordinates, speeds, accelerations;  ///< by coordinate name; rad, m (and their rates)
  TimeSeries joint_torques_id;        ///< inverse dynamics incl. contact forces, actuated coordinates [N m]
  TimeSeries joint_torques_actuator;  ///< what the actuators produce, passive torques included [N m]
  TimeSeries joint_torques_passive;   ///< its passive part: range-limit torques and damping [N m]
  TimeSeries residuals;               ///< pelvis residual forces/moments [N, N m]
  /// Every joint's load on its child (joint_loads.hpp): OpenSim JointReaction names, N, N m, m.
  TimeSeries joint_loads;
  TimeSeries activations;     ///< MTG activations, "<coordinate>:flexion" style names; empty otherwise
  TimeSeries mtg_components;  ///< MTG active/passive torque components [N m]; empty otherwise
  std::vector<ContactTrajectory> contacts;

  double body_weight_n = 0.0;                            ///< body mass x g
  double system_weight_n = 0.0;                          ///< body plus crutches x g
  double body_height_m = 0.0;                            ///< the subject's; 0 = unknown (a model file)
  double distance_m = 0.0;                               ///< forward distance travelled over the cycle
  std::map<std::string, std::string> versions;           ///< crutchgait, Ipopt, compiler, ...
  std::map<std::string, ocp::Bounds> coordinate_bounds;  ///< the problem's path bounds of each coordinate

  std::vector<PhysicsCheck> physics_checks;  ///< every check, evaluated on every written sample
  std::vector<JointLimitTime> joint_limits;  ///< per actuated rotational coordinate
  std::vector<std::string> warnings;         ///< e.g. a joint held at its range limit
  /// Per mesh interval, how far the model's forward dynamics under the solution's controls depart from the
  /// collocation states (physical_dynamics.hpp); empty when not estimated (an intermediate stage).
  std::vector<nlp::IntervalError> mesh_errors;
  /// With mesh.refine: every solve of the refinement (the first included) and why it stopped; the result
  /// is the last converged pass's, on its mesh (ocp.phases[0].mesh).
  std::vector<nlp::MeshPass> mesh_passes;
  std::string mesh_refinement;
  /// Every solve the run made (the direct solve, and a continuation's stages); the result is the last
  /// stage's when it is a success, the direct solve's otherwise. Empty for a result built from an OCP
  /// result alone (gaitResultFrom).
  std::vector<SolveStage> stages;
  int totalIterations() const;       ///< over every stage (what solver.max_iterations limits)
  double totalSolveSeconds() const;  ///< over every stage

  /// Ipopt converged and every physics check passed.
  bool success() const;
  bool physical() const;  ///< every physics check passed
  /// The solver's status in words, or "converged but unphysical (<failed checks>)" when it converged to a
  /// result that fails a physics check.
  std::string status() const;
};

}  // namespace crutchgait::gait
