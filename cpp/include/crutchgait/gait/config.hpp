// Every choice of a crutch-gait run, with the defaults that make a minimal configuration a valid run.
// Read and validated from TOML by the run layer (run/config_file.hpp); the same object is built from Python.
// Choices are typed (choices.hpp); buildGaitProblem rejects a value outside its table.
#pragma once

#include <map>
#include <string>
#include <variant>

#include "crutchgait/gait/choices.hpp"

namespace crutchgait::gait {

struct ModelConfig {
  std::string subject = "female_160cm_60kg";  ///< a reference subject, or "custom" (height/mass/sex)
  double height = 0.0;                        ///< m (custom subject)
  double mass = 0.0;                          ///< kg (custom subject)
  Sex sex = Sex::Female;                      ///< custom subject
  std::string file;                           ///< a full model file instead of a subject
  Dimension dimension = Dimension::D2;
  double crutch_length = 0.0;  ///< handgrip to tip, m; 0 = default from height
  double crutch_mass = 0.5;    ///< kg
};

struct GaitPatternConfig {
  Pattern pattern = Pattern::SwingThrough;
  Side injured_side = Side::Right;
  double stride = 1.0;                          ///< m
  double speed = 0.6;                           ///< m/s
  Periodicity periodicity = Periodicity::Full;  ///< full: all states but the forward translation
  double relaxed_tolerance_deg = 10.0;
};

struct ActuationConfig {
  Actuation type = Actuation::TorqueTau;
  std::string mtg_set = "default";     ///< an MTG parameter set in models/mtg; default: by the subject's sex
  bool activation_dynamics = false;    ///< mtg: activations as states driven by excitations
  double residual_force_bound = 5.0;   ///< N, pelvis translations
  double residual_moment_bound = 5.0;  ///< N m, pelvis rotations
  double max_torque = 300.0;           ///< N m, bound of ideal joint torques
  std::map<std::string, double> joint_max_torque;  ///< ideal torques: coordinate -> its own bound [N m]
  bool passive_torques = true;  ///< range-limit torques and damping at every actuated joint
  std::map<std::string, double>
      weakness;  ///< muscle group or MTG generator name -> scale of its maximum torque
  /// The residual actuator bound of a pelvis translation (N) or rotation (N m).
  double residualBound(bool translation) const {
    return translation ? residual_force_bound : residual_moment_bound;
  }
};

struct WeightBearingConfig {
  WeightBearingMode mode = WeightBearingMode::Bounded;
  double injured_foot_max = 0.3;   ///< fraction of body weight (three-point)
  double injured_foot_min = 0.15;  ///< held while the healthy foot swings (three-point)
  double crutch_max = 1.5;         ///< per crutch, fraction of body weight
  double tolerated_load = 0.25;    ///< free mode: injured-foot load borne without protection [body weights]
};

struct ContactConfig {
  GrfFormulation grf = GrfFormulation::Model;
  double foot_stiffness = 1.0e6;           ///< N/m^2, Hunt-Crossley plane-strain modulus
  double foot_dissipation = 2.0;           ///< s/m
  double foot_friction = 0.8;              ///< dynamic friction coefficient
  double foot_friction_transition = 0.07;  ///< m/s, slip speed where friction saturates
  double crutch_stiffness = 45000.0;       ///< N/m^1.5
  double crutch_damping = 50000.0;         ///< N s/m^2.5
};

struct MeshConfig {
  int intervals = 50;
  int degree = 3;
  bool refine = false;      ///< refine the mesh by its error estimate after a converged solve
  double tolerance = 1e-2;  ///< largest relative interval error a refined mesh accepts
  int max_passes = 3;       ///< refined solves after the first
  int max_intervals = 400;  ///< no pass beyond this many intervals
};

/// Objective weights of the named terms (all divided by the distance travelled).
struct ObjectiveConfig {
  double effort = 1.0;          ///< torques^2 (ideal torques) or activations^2 (MTG)
  double joint_power = 0.0;     ///< (tau qdot)^2
  double jerk = 0.0;            ///< jerk^2 (torque_jerk) / torque rate^2 (torque_tau)
  double accelerations = 1e-3;  ///< qddot^2
  double residuals = 1.0;       ///< residual actuators^2
  double grf_rate = 1e-3;       ///< rate of the vertical contact forces^2, against impact spikes
  double foot_slip = 10.0;      ///< (compressive load x slip speed)^2 of the foot spheres, against creep
  double protection = 10.0;     ///< (injured-foot load above the tolerated load)^2, weight_bearing.mode free
};

struct GuessConfig {
  GuessType type = GuessType::Parametric;
  std::string file;
};

struct SolverConfig {
  double tolerance = 1e-6;
  int max_iterations = 3000;  ///< Ipopt iterations of the whole run, every continuation stage included
  ContinuationMode continuation = ContinuationMode::Auto;
  int direct_iterations = 300;  ///< auto: the direct solve's share of max_iterations before continuation
  std::string linear_solver = "mumps";
  std::string hessian = "exact";  ///< exact, limited-memory
  int print_level = 0;            ///< Ipopt print_level; our own progress lines are always printed
  std::string stop_file;          ///< the run stops cleanly when this file appears ("" = none)
  double max_wall_time = 0.0;     ///< seconds the run's solves may take, every stage included (0 = no limit)
  /// Any further Ipopt option, passed through with its TOML type (string, integer or number).
  std::map<std::string, std::variant<std::string, int, double>> ipopt;
};

struct OutputConfig {
  std::string folder = "results/crutchgait";
  bool plots = true;
  bool animation = true;
  bool overwrite = false;
};

/// A patient file: the patient's keys (subject, injured side, weakness, torque bounds, weight bearing) kept
/// in a file of their own, read with the configuration (whose own keys take precedence).
struct PatientConfig {
  std::string file;  ///< as resolved when read (absolute); "" = none
};

struct GaitConfig {
  PatientConfig patient;
  ModelConfig model;
  GaitPatternConfig gait;
  ActuationConfig actuation;
  WeightBearingConfig weight_bearing;
  ContactConfig contact;
  MeshConfig mesh;
  ObjectiveConfig objective;
  GuessConfig guess;
  SolverConfig solver;
  OutputConfig output;
};

}  // namespace crutchgait::gait
