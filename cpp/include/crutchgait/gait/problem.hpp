// The crutch-gait optimal control problem: from a validated configuration to an ocp::Problem (one phase,
// one full gait cycle), its mesh, scaling and initial guess. docs/gait.md states the formulation.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crutchgait/gait/actuation/actuation.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/contact_set.hpp"
#include "crutchgait/gait/objective_term.hpp"
#include "crutchgait/gait/path_constraint.hpp"
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/schedule.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/nlp/warm_start.hpp"
#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"
#include "crutchgait/transcription/mesh.hpp"
#include "crutchgait/transcription/transcription.hpp"

namespace crutchgait::gait {

/// Where the generic variables sit: x = [q, qd, actuation states, vertical GRF per contact],
/// u = [actuation controls, vertical GRF rates, (horizontal GRF controls), pelvis residuals].
struct VariableLayout {
  int nq = 0;
  int q = 0, qd = 0, grf_state = 0;  ///< states
  int grf_rate = 0, residual = 0;    ///< controls
  std::optional<int> grf_x, grf_z;   ///< contact.grf = "controls": x per contact, z unless planar
  int states = 0, controls = 0;
};

/// A rule that changes the bounds of a node (e.g. the injured foot's minimum load in part of the cycle).
using NodeBoundsRule = std::function<void(const ocp::NodeInfo&, ocp::NodeBounds&)>;

/// Built once by buildGaitProblem, then constant. Not copyable or movable: its node functions capture its
/// address (a copy would point back at the original).
class GaitProblem {
 public:
  GaitProblem() = default;
  GaitProblem(const GaitProblem&) = delete;
  GaitProblem& operator=(const GaitProblem&) = delete;
  GaitProblem(GaitProblem&&) = delete;
  GaitProblem& operator=(GaitProblem&&) = delete;

  GaitConfig config;
  std::shared_ptr<const multibody::Model> model;
  const GaitPattern* pattern = nullptr;
  ActuationModel actuation;
  ContactSet contacts;
  ContactSchedule schedule;
  VariableLayout layout;
  std::vector<int> actuated;   ///< coordinate indices with actuators (all but the pelvis)
  std::vector<int> root;       ///< pelvis coordinates (residual actuators only)
  double body_weight = 0.0;    ///< N
  double system_weight = 0.0;  ///< N, body plus crutches
  double duration = 0.0;       ///< s, stride / speed
  double torque_scale = 0.0;   ///< N m, normalizes the effort term
  bool sagittal = false;       ///< isSagittal(model): 2D, both crutches in one plane

  std::vector<PathConstraintGroup> path_groups;  ///< in declaration order
  std::vector<ObjectiveTerm> objective_terms;    ///< the taped ones (weight > 0)
  std::vector<NodeBoundsRule> node_bounds_rules;

  ocp::Problem ocp;
  transcription::Mesh mesh;
  transcription::ScalingOptions scaling;
  ocp::Guess guess;
  std::optional<nlp::NlpIterate> warm_start;  ///< the previous iterate a solution guess starts from

  /// Declares a group's rows on the phase (and their magnitudes) and keeps it for the node function.
  void addPathGroup(PathConstraintGroup group);
  double residualBound(int coordinate) const;  ///< N or N m, by the coordinate's motion type
  Side injuredSide() const { return config.gait.injured_side; }
  const Contact& injuredFoot() const { return contacts.of(footOf(injuredSide())); }
};

/// Builds the model, the contact set and the optimal control problem of a configuration. `base_dir` resolves
/// relative file names of the configuration (model file, guess file). Throws UserError naming the key for
/// configurations that cannot be built (e.g. an unknown MTG set or a choice value outside its table).
std::unique_ptr<GaitProblem> buildGaitProblem(const GaitConfig& config, const std::string& base_dir = ".");

/// The model of a configuration (subject, custom subject or model file, in the configured dimension).
multibody::ModelSpec modelSpecFor(const GaitConfig& config, const std::string& base_dir = ".");
/// Body height [m] of the configured subject (reference or custom); 0 when a model file decides the model.
double subjectHeight(const ModelConfig& model);

/// The coordinates the joints drive: every one but the pelvis's six (the root, moved by residuals only).
std::vector<int> actuatedCoordinates(const multibody::Model& model);

/// The ideal torques' bounds of each actuated coordinate (in actuatedCoordinates' order) [N m]: its
/// actuation.joint_max_torque or else actuation.max_torque, each direction scaled by the patient's weakness
/// of the MTG generator that would drive it (knee_extension_r scales the knee's extending direction). Throws
/// UserError for a joint_max_torque key that is no actuated coordinate, or an unknown weakness name.
std::vector<ocp::Bounds> idealTorqueBounds(const GaitConfig& config, const multibody::Model& model);

/// The bound of each actuated coordinate's joint torque (in actuatedCoordinates' order) [N m]: the larger
/// magnitude of its ideal torque bounds, or an MTG pair's larger maximal isometric torque (weakness applied).
std::vector<double> actuatedTorqueBounds(const GaitConfig& config, const multibody::Model& model);

/// Mesh breaks at the schedule's window edges, `intervals` in total, distributed by segment length.
transcription::Mesh scheduleMesh(const std::vector<double>& edges, int intervals, int degree);

/// How evaluateNode departs from the problem's own formulation (for checks of a solution).
struct NodeEvaluation {
  const VectorAD* accelerations = nullptr;  ///< these q'' instead of the variables'
  bool contact_laws = false;                ///< the laws' forces even with contact.grf = "controls"
};

/// Kinematics, contact forces, inverse dynamics and actuator torques at one node.
void evaluateNode(const GaitProblem& problem, const ocp::NodeInput<AD>& in, NodeContext& node,
                  const NodeEvaluation& how = {});

/// A path to a file of the configuration: absolute as given, else relative to `base_dir`.
std::string resolveConfigPath(const std::string& file, const std::string& base_dir);

}  // namespace crutchgait::gait
