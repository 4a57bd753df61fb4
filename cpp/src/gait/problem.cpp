#include "crutchgait/gait/problem.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/guess.hpp"
#include "crutchgait/io/model_file.hpp"
#include "crutchgait/io/paths.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

using multibody::MotionType;
using ocp::Bounds;
using AD = ADScalar;

namespace {

constexpr double kSwingClearance = 0.015;  // m, contact points above ground in swing (design section 9)
constexpr double kCrutchFollow = 0.05;     // m, crutch tips near the injured foot outside its swing
constexpr double kDeg = M_PI / 180.0;

std::string resolve(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

bool isRoot(const multibody::Coordinate& c) {
  return c.name.rfind("pelvis_", 0) == 0;
}

/// Bounds of each coordinate for walking: the model's ranges, the forward translation limited to the stride.
Bounds coordinateBounds(const multibody::Coordinate& c, const GaitConfig& config) {
  if (c.name == "pelvis_tx") return {-0.5, config.gait.stride + 0.5};
  if (c.name == "pelvis_tilt" || c.name == "pelvis_list" || c.name == "pelvis_rotation")
    return {-45 * kDeg, 45 * kDeg};
  return {c.lower, c.upper};
}

/// Pattern-specific ranges of the injured leg (design section 9: cost terms alone let it swing like a
/// pendulum or fold onto a bound): in swing-through it is held forward and flexed.
void injuredLegBounds(const std::string& coordinate, const GaitConfig& config, Bounds& b) {
  if (config.gait.pattern != "swing-through") return;
  const std::string s = config.gait.injured_side == "right" ? "_r" : "_l";
  if (coordinate == "hip_flexion" + s) b = {0.0, 40 * kDeg};
  if (coordinate == "knee_angle" + s) b = {-90 * kDeg, -30 * kDeg};
}

double residualBound(const multibody::Coordinate& c, const GaitConfig& config) {
  return c.type == MotionType::Translation ? config.actuation.residual_force_bound
                                           : config.actuation.residual_moment_bound;
}

double speedMagnitude(const multibody::Coordinate& c) {
  return c.type == MotionType::Rotation ? 3.0 : 1.0;
}

/// The node function's view of one node: kinematics, contact forces and inverse dynamics.
struct NodeDynamics {
  Eigen::Matrix<AD, Eigen::Dynamic, 1> q, qd, qdd, tau_id;
  ContactState<AD> contact;  ///< what the inverse dynamics uses
  /// contact.grf = "controls": the contact model's resultant per contact (contact.resultant then holds the
  /// GRF variables).
  std::vector<multibody::Vector3<AD>> model_resultant;
  std::optional<multibody::Data<AD>> data;  ///< link poses at q, for the other point constraints
};

}  // namespace

multibody::ModelSpec modelSpecFor(const GaitConfig& config, const std::string& base_dir) {
  if (!config.model.file.empty()) return io::readModelFile(resolve(config.model.file, base_dir));
  biomech::Subject subject;
  if (config.model.subject == "custom") {
    subject = {"custom_" + std::to_string(static_cast<int>(std::round(config.model.height * 100))) + "cm_" +
                   std::to_string(static_cast<int>(std::round(config.model.mass))) + "kg",
               config.model.height, config.model.mass,
               config.model.sex == "male" ? biomech::Sex::Male : biomech::Sex::Female};
  } else {
    subject = biomech::referenceSubject(config.model.subject);
  }
  biomech::CrutchOptions crutch;
  crutch.length_m = config.model.crutch_length;
  crutch.mass_kg = config.model.crutch_mass;
  return biomech::buildHumanModelSpec(subject, biomech::parseDimension(config.model.dimension), crutch);
}

transcription::Mesh scheduleMesh(const ContactSchedule& schedule, int intervals, int degree) {
  std::vector<double> edges = schedule.edges();
  edges.insert(edges.begin(), 0.0);
  edges.push_back(1.0);
  const int segments = static_cast<int>(edges.size()) - 1;
  if (intervals < segments)
    throw std::invalid_argument("mesh.intervals: " + std::to_string(intervals) + " is fewer than the " +
                                std::to_string(segments) + " segments of the '" + schedule.pattern +
                                "' contact schedule");
  // Largest-remainder apportionment of the intervals to the segments, at least one each.
  std::vector<int> count(segments, 1);
  int left = intervals - segments;
  std::vector<double> want(segments);
  for (int k = 0; k < segments; ++k) want[k] = (edges[k + 1] - edges[k]) * intervals - 1.0;
  for (; left > 0; --left) {
    int best = 0;
    for (int k = 1; k < segments; ++k)
      if (want[k] - count[k] > want[best] - count[best]) best = k;
    ++count[best];
  }
  std::vector<double> breaks = {0.0};
  for (int k = 0; k < segments; ++k)
    for (int i = 1; i <= count[k]; ++i) breaks.push_back(edges[k] + (edges[k + 1] - edges[k]) * i / count[k]);
  breaks.back() = 1.0;
  return transcription::Mesh::fromBreaks(breaks, degree);
}

namespace {

VariableLayout layoutFor(const std::string& actuation, int nq, int actuated, int contacts, int root,
                         bool grf_controls, bool planar) {
  VariableLayout l;
  l.nq = nq;
  int s = 0, u = 0;
  l.q = s, s += nq;
  l.qd = s, s += nq;
  if (actuation == "torque_jerk") {
    l.qdd_state = s, s += nq;
    l.jerk = u, u += nq;
    l.tau_control = u, u += actuated;
  } else if (actuation == "torque_tau") {
    l.tau_state = s, s += actuated;
    l.qdd_control = u, u += nq;
    l.tau_rate = u, u += actuated;
  } else {  // mtg
    l.qdd_control = u, u += nq;
    l.activation_positive = u, u += actuated;
    l.activation_negative = u, u += actuated;
  }
  l.grf_state = s, s += contacts;
  l.grf_rate = u, u += contacts;
  if (grf_controls) {
    l.grf_x = u, u += contacts;
    if (!planar) l.grf_z = u, u += contacts;
  }
  l.residual = u, u += root;
  l.states = s;
  l.controls = u;
  return l;
}

void declareVariables(GaitProblem& g, ocp::Phase& phase) {
  const multibody::Model& model = *g.model;
  const auto& coords = model.coordinates();
  const VariableLayout& l = g.layout;
  auto& mag = g.scaling.variable_magnitudes;
  for (const auto& c : coords) {
    Bounds b = coordinateBounds(c, g.config);
    injuredLegBounds(c.name, g.config, b);
    std::optional<Bounds> initial, final;
    if (c.name == "pelvis_tx") {
      initial = Bounds::fixed(0.0);
      final = Bounds::fixed(g.config.gait.stride);
    }
    phase.addState(c.name, b, initial, final);
    mag[c.name] = c.name == "pelvis_tx" ? g.config.gait.stride : (c.type == MotionType::Rotation ? 1.0 : 1.0);
  }
  for (const auto& c : coords) {
    const double v = c.type == MotionType::Rotation ? 20.0 : 5.0;
    phase.addState(c.name + "_speed", {-v, v});
    mag[c.name + "_speed"] = c.name == "pelvis_tx" ? g.config.gait.speed : speedMagnitude(c);
  }
  const double acc_bound = 1000.0;
  if (l.qdd_state >= 0)
    for (const auto& c : coords) {
      phase.addState(c.name + "_accel", {-acc_bound, acc_bound});
      mag[c.name + "_accel"] = 20.0;
    }
  const double tau_max = g.config.actuation.max_torque;
  if (l.tau_state >= 0)
    for (int i : g.actuated) {
      phase.addState(coords[i].name + "_torque", {-tau_max, tau_max});
      mag[coords[i].name + "_torque"] = g.torque_scale;
    }
  for (const Contact& c : g.contacts.contacts) {
    double upper = 3.0 * g.body_weight;
    if (g.config.weight_bearing.mode == "bounded") {
      if (c.kind == "crutch") upper = g.config.weight_bearing.crutch_max * g.body_weight;
      if (c.role == "injured") upper = g.config.weight_bearing.injured_foot_max * g.body_weight;
    }
    if (c.role == "injured" && !g.schedule.injured_foot_bears_weight) upper = 3.0 * g.body_weight;
    phase.addState(c.name + "_fy", {-0.05 * g.body_weight, upper});
    mag[c.name + "_fy"] = g.body_weight;
  }
  // Controls.
  if (l.qdd_control >= 0)
    for (const auto& c : coords) {
      phase.addControl(c.name + "_accel", {-acc_bound, acc_bound});
      mag[c.name + "_accel"] = 20.0;
    }
  if (l.jerk >= 0)
    for (const auto& c : coords) {
      phase.addControl(c.name + "_jerk", {-1e5, 1e5});
      mag[c.name + "_jerk"] = 500.0;
    }
  if (l.tau_control >= 0)
    for (int i : g.actuated) {
      phase.addControl(coords[i].name + "_torque", {-tau_max, tau_max});
      mag[coords[i].name + "_torque"] = g.torque_scale;
    }
  if (l.tau_rate >= 0)
    for (int i : g.actuated) {
      phase.addControl(coords[i].name + "_torque_rate", {-1e5, 1e5});
      mag[coords[i].name + "_torque_rate"] = 10.0 * g.torque_scale;
    }
  if (l.activation_positive >= 0) {
    for (int i : g.actuated) phase.addControl(coords[i].name + "_activation_pos", {0.0, 1.0});
    for (int i : g.actuated) phase.addControl(coords[i].name + "_activation_neg", {0.0, 1.0});
  }
  for (const Contact& c : g.contacts.contacts) {
    phase.addControl(c.name + "_fy_rate", {-200.0 * g.body_weight, 200.0 * g.body_weight});
    mag[c.name + "_fy_rate"] = 10.0 * g.body_weight;
  }
  for (const auto& [first, axis] : {std::pair{l.grf_x, "_fx"}, std::pair{l.grf_z, "_fz"}})
    if (first >= 0)
      for (const Contact& c : g.contacts.contacts) {
        phase.addControl(c.name + axis, {-2.0 * g.body_weight, 2.0 * g.body_weight});
        mag[c.name + axis] = g.body_weight;
      }
  for (int i : g.root) {
    const double bound = residualBound(coords[i], g.config);
    phase.addControl(coords[i].name + "_residual", {-bound, bound});
    mag[coords[i].name + "_residual"] = std::max(bound, 1.0);
  }
}

/// contact.grf = "controls": the inverse dynamics takes the GRF variables (fy state, fx/fz controls), and
/// constraints tie them to the contact model. The model's distribution over a contact's spheres is kept;
/// the difference between variables and model is shared equally by the spheres, at their centres (it is
/// zero at every feasible point).
void useGrfVariables(const GaitProblem& g, const ocp::NodeInput<AD>& in, ContactState<AD>& contact) {
  const VariableLayout& l = g.layout;
  int sphere = 0;
  for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
    const int k = static_cast<int>(c);
    // Planar models have no lateral force variable: the law's (zero) lateral force stays.
    const multibody::Vector3<AD> variables(in.u[l.grf_x + k], in.x[l.grf_state + k],
                                           l.grf_z >= 0 ? in.u[l.grf_z + k] : contact.resultant[c].z());
    const int spheres = static_cast<int>(g.contacts.contacts[c].spheres.size());
    const multibody::Vector3<AD> share = (variables - contact.resultant[c]) / static_cast<double>(spheres);
    for (int s = 0; s < spheres; ++s, ++sphere) contact.external[sphere].force += share;
    contact.resultant[c] = variables;
  }
}

/// Kinematics, contacts and inverse dynamics at one node, shared by all path constraints and integrands.
void evaluateNode(const GaitProblem& g, const ocp::NodeInput<AD>& in, NodeDynamics& n) {
  const multibody::Model& model = *g.model;
  const VariableLayout& l = g.layout;
  n.q = in.x.segment(l.q, l.nq);
  n.qd = in.x.segment(l.qd, l.nq);
  n.qdd = l.qdd_state >= 0 ? Eigen::Matrix<AD, Eigen::Dynamic, 1>(in.x.segment(l.qdd_state, l.nq))
                           : Eigen::Matrix<AD, Eigen::Dynamic, 1>(in.u.segment(l.qdd_control, l.nq));
  multibody::Data<AD>& data = n.data.emplace(model);
  const Eigen::Matrix<AD, Eigen::Dynamic, 1> zero = Eigen::Matrix<AD, Eigen::Dynamic, 1>::Zero(l.nq);
  multibody::forwardKinematics<AD>(model, data, n.q, n.qd, zero);
  evaluateContacts(model, data, g.contacts, n.contact);
  if (l.grf_x >= 0) {
    n.model_resultant = n.contact.resultant;
    useGrfVariables(g, in, n.contact);
  }
  n.tau_id = multibody::inverseDynamics<AD>(model, data, n.q, n.qd, n.qdd, n.contact.external);
}

/// The actuator torque of actuated coordinate k.
AD actuatorTorque(const GaitProblem& g, const ocp::NodeInput<AD>& in, const NodeDynamics& n, int k) {
  const VariableLayout& l = g.layout;
  if (l.tau_state >= 0) return in.x[l.tau_state + k];
  if (l.tau_control >= 0) return in.u[l.tau_control + k];
  const int i = g.actuated[k];
  return biomech::mtgTorque<AD>(g.mtg[k], in.u[l.activation_positive + k], in.u[l.activation_negative + k],
                                n.q[i], n.qd[i])
      .total;
}

void addGaitDynamics(GaitProblem& g, ocp::Phase& phase) {
  const VariableLayout l = g.layout;
  const int na = static_cast<int>(g.actuated.size());
  const int nc = static_cast<int>(g.contacts.contacts.size());
  phase.setDynamics([l, na, nc](const auto& in, auto& xdot) {
    xdot.segment(l.q, l.nq) = in.x.segment(l.qd, l.nq);
    if (l.qdd_state >= 0) {
      xdot.segment(l.qd, l.nq) = in.x.segment(l.qdd_state, l.nq);
      xdot.segment(l.qdd_state, l.nq) = in.u.segment(l.jerk, l.nq);
    } else {
      xdot.segment(l.qd, l.nq) = in.u.segment(l.qdd_control, l.nq);
    }
    if (l.tau_state >= 0) xdot.segment(l.tau_state, na) = in.u.segment(l.tau_rate, na);
    xdot.segment(l.grf_state, nc) = in.u.segment(l.grf_rate, nc);
  });
}

/// First path-constraint index of each group (declared in this order).
struct PathLayout {
  int dynamics = 0, residuals = 0, grf = 0, grf_horizontal = 0, clearance = 0, tip_slip = 0, symmetry = 0,
      follow = -1, lateral = -1;
  int slip_per_tip = 1, symmetry_count = 0;
  /// Spheres (global index over the contact set, and their contact) with a clearance constraint; and the
  /// crutch tips with a no-slip constraint. Duplicates are left out: identical constraints violate the
  /// constraint qualification and make Ipopt regularize (in 2D the medial and lateral ball spheres coincide,
  /// and the left crutch mirrors the right one).
  std::vector<int> clearance_spheres, clearance_contacts, slip_spheres;
};

/// Global sphere index -> contact index.
std::vector<int> sphereContacts(const ContactSet& set) {
  std::vector<int> out;
  for (size_t c = 0; c < set.contacts.size(); ++c)
    for (size_t k = 0; k < set.contacts[c].spheres.size(); ++k) out.push_back(static_cast<int>(c));
  return out;
}

PathLayout declarePathConstraints(GaitProblem& g, ocp::Phase& phase) {
  const multibody::Model& model = *g.model;
  const auto& coords = model.coordinates();
  auto& mag = g.scaling.constraint_magnitudes;
  PathLayout p;
  p.dynamics = static_cast<int>(phase.pathConstraints().size());
  for (int i : g.actuated) {
    phase.declarePathConstraint("dynamics_" + coords[i].name, Bounds::fixed(0.0));
    mag["dynamics_" + coords[i].name] = g.torque_scale;
  }
  p.residuals = static_cast<int>(phase.pathConstraints().size());
  // tau_ID(root) = residual control: the residual penalty is then a convex function of the controls, and
  // the stiff dependence of tau_ID on the contact penetration sits in a constraint. Penalizing tau_ID(root)
  // directly, (r/5)^2 with dr/dy ~ 3e4 N/m, made Ipopt regularize every iteration and creep (300 iterations
  // without convergence at 20 intervals; see the commit message).
  for (int i : g.root) {
    phase.declarePathConstraint("residual_" + coords[i].name, Bounds::fixed(0.0));
    mag["residual_" + coords[i].name] = std::max(residualBound(coords[i], g.config), 1.0);
  }
  p.grf = static_cast<int>(phase.pathConstraints().size());
  for (const Contact& c : g.contacts.contacts) {
    phase.declarePathConstraint("grf_" + c.name, Bounds::fixed(0.0));
    mag["grf_" + c.name] = g.body_weight;
  }
  // GRF as controls: "control = contact-model GRF" for the horizontal components.
  p.grf_horizontal = static_cast<int>(phase.pathConstraints().size());
  for (const auto& [first, axis] : {std::pair{g.layout.grf_x, "_x_"}, std::pair{g.layout.grf_z, "_z_"}})
    if (first >= 0)
      for (const Contact& c : g.contacts.contacts) {
        phase.declarePathConstraint(std::string("grf") + axis + c.name, Bounds::fixed(0.0));
        mag[std::string("grf") + axis + c.name] = g.body_weight;
      }
  p.clearance = static_cast<int>(phase.pathConstraints().size());
  const bool mirrored = g.sagittal;
  const std::vector<int> owner = sphereContacts(g.contacts);
  std::vector<std::pair<int, ContactSphere>> kept;
  for (int sphere = 0; sphere < static_cast<int>(owner.size()); ++sphere) {
    const Contact& c = g.contacts.contacts[owner[sphere]];
    int first = 0;
    for (int k = 0; k < owner[sphere]; ++k) first += static_cast<int>(g.contacts.contacts[k].spheres.size());
    const ContactSphere& s = c.spheres[sphere - first];
    if (mirrored && c.name == "crutch_l") continue;
    const bool duplicate = mirrored && std::any_of(kept.begin(), kept.end(), [&](const auto& other) {
                             return other.second.body == s.body && other.second.radius == s.radius &&
                                    (other.second.location - s.location).template head<2>().norm() < 1e-9;
                           });
    if (duplicate) continue;
    kept.push_back({sphere, s});
    p.clearance_spheres.push_back(sphere);
    p.clearance_contacts.push_back(owner[sphere]);
    const std::string name = "clearance_" + model.points()[s.point].name;
    phase.declarePathConstraint(name, Bounds::free());
    mag[name] = 0.05;
    if (c.kind == "crutch") p.slip_spheres.push_back(sphere);
  }
  p.tip_slip = static_cast<int>(phase.pathConstraints().size());
  p.slip_per_tip = mirrored ? 1 : 2;
  for (int sphere : p.slip_spheres)
    for (int k = 0; k < p.slip_per_tip; ++k) {
      const std::string name =
          std::string("tip_slip_") + (k == 0 ? "x_" : "z_") + g.contacts.contacts[owner[sphere]].name;
      phase.declarePathConstraint(name, Bounds::free());
      mag[name] = 0.1;
    }
  p.symmetry = static_cast<int>(phase.pathConstraints().size());
  if (g.sagittal) {
    // Both crutches in one plane: without this one crutch takes ~1 BW and the other ~0.1 BW (design s. 9).
    for (const char* c : {"arm_flex", "elbow_flex"})
      phase.declarePathConstraint(std::string("crutch_symmetry_") + c, Bounds::fixed(0.0));
    p.symmetry_count = 2;
  } else {
    phase.declarePathConstraint("crutch_symmetry_x", {-0.05, 0.05});
    phase.declarePathConstraint("crutch_symmetry_y", {-0.02, 0.02});
    p.symmetry_count = 2;
    p.lateral = static_cast<int>(phase.pathConstraints().size());
    phase.declarePathConstraint("crutch_lateral_r", {0.2, 0.4});
    phase.declarePathConstraint("crutch_lateral_l", {0.2, 0.4});
  }
  if (g.config.gait.pattern == "three-point") {
    p.follow = static_cast<int>(phase.pathConstraints().size());
    for (const char* side : {"r", "l"}) {
      phase.declarePathConstraint(std::string("crutch_follow_") + side, Bounds::free());
      mag[std::string("crutch_follow_") + side] = kCrutchFollow;
    }
  }
  return p;
}

/// Schedule-dependent bounds: clearance in swing, no tip sliding in stance, the injured foot's minimum share.
void setScheduleBounds(const GaitProblem& g, const PathLayout& p, ocp::Phase& phase) {
  const GaitProblem* gp = &g;
  phase.setNodeBounds([gp, p](const ocp::NodeInfo& node, ocp::NodeBounds& b) {
    const GaitProblem& g = *gp;
    const double s = node.s;
    if (g.config.weight_bearing.mode == "bounded" && g.config.gait.pattern == "three-point") {
      for (const Window& w : g.schedule.injured_foot_loaded)
        if (w.contains(s)) {
          const int c = g.contacts.index(g.config.gait.injured_side == "right" ? "foot_r" : "foot_l");
          b.state_lower[g.layout.grf_state + c] = g.config.weight_bearing.injured_foot_min * g.body_weight;
        }
    }
    if (b.path_lower.size() == 0) return;  // the final node has no path constraints
    for (size_t k = 0; k < p.clearance_spheres.size(); ++k)
      if (g.schedule.inSwing(g.contacts.contacts[p.clearance_contacts[k]].group, s))
        b.path_lower[p.clearance + static_cast<int>(k)] = kSwingClearance;
    const bool crutch_stance = !g.schedule.inSwing(ContactGroup::Crutches, s);
    const int slips = static_cast<int>(p.slip_spheres.size()) * p.slip_per_tip;
    for (int k = 0; k < slips; ++k)
      if (crutch_stance) b.path_lower[p.tip_slip + k] = b.path_upper[p.tip_slip + k] = 0.0;
    if (p.follow >= 0 && !g.schedule.inSwing(ContactGroup::InjuredFoot, s))
      for (int k = 0; k < 2; ++k) {
        b.path_lower[p.follow + k] = -kCrutchFollow;
        b.path_upper[p.follow + k] = kCrutchFollow;
      }
  });
}

struct ObjectiveLayout {
  int effort, accelerations, residuals, grf_rate, jerk, joint_power, foot_slip;
};

ObjectiveLayout declareObjective(GaitProblem& g, ocp::Phase& phase) {
  const ObjectiveConfig& w = g.config.objective;
  const double per_distance = 1.0 / g.config.gait.stride;
  ObjectiveLayout o;
  o.effort = phase.declareIntegral("effort", w.effort * per_distance);
  o.accelerations = phase.declareIntegral("accelerations", w.accelerations * per_distance);
  o.residuals = phase.declareIntegral("residuals", w.residuals * per_distance);
  o.grf_rate = phase.declareIntegral("grf_rate", w.grf_rate * per_distance);
  o.jerk = phase.declareIntegral("jerk", w.jerk * per_distance);
  o.joint_power = phase.declareIntegral("joint_power", w.joint_power * per_distance);
  o.foot_slip = phase.declareIntegral("foot_slip", w.foot_slip * per_distance);
  return o;
}

void addGaitNodeFunction(GaitProblem& g, ocp::Phase& phase, const PathLayout& p, const ObjectiveLayout& o) {
  const GaitProblem* gp = &g;
  phase.addNodeFunction([gp, p, o](const ocp::NodeInput<AD>& in, ocp::NodeOutput<AD>& out) {
    const GaitProblem& g = *gp;
    const multibody::Model& model = *g.model;
    const VariableLayout& l = g.layout;
    NodeDynamics n;
    evaluateNode(g, in, n);
    const int na = static_cast<int>(g.actuated.size());
    AD effort(0), power(0);
    for (int k = 0; k < na; ++k) {
      const int i = g.actuated[k];
      const AD tau = actuatorTorque(g, in, n, k);
      out.path[p.dynamics + k] = n.tau_id[i] - tau;
      if (l.activation_positive >= 0) {
        const AD ap = in.u[l.activation_positive + k], an = in.u[l.activation_negative + k];
        effort += ap * ap + an * an;
      } else {
        effort += (tau / g.torque_scale) * (tau / g.torque_scale);
      }
      const AD pw = tau * n.qd[i] / g.torque_scale;
      power += pw * pw;
    }
    AD residuals(0);
    for (size_t k = 0; k < g.root.size(); ++k) {
      const int i = g.root[k];
      const AD control = in.u[l.residual + static_cast<int>(k)];
      out.path[p.residuals + static_cast<int>(k)] = n.tau_id[i] - control;
      const AD r = control / std::max(residualBound(model.coordinates()[i], g.config), 1e-3);
      residuals += r * r;
    }
    AD grf_rate(0);
    const int nc = static_cast<int>(g.contacts.contacts.size());
    const auto& model_grf = l.grf_x >= 0 ? n.model_resultant : n.contact.resultant;
    for (int c = 0; c < nc; ++c) {
      out.path[p.grf + c] = in.x[l.grf_state + c] - model_grf[c].y();
      if (l.grf_x >= 0) out.path[p.grf_horizontal + c] = in.u[l.grf_x + c] - model_grf[c].x();
      if (l.grf_z >= 0) out.path[p.grf_horizontal + nc + c] = in.u[l.grf_z + c] - model_grf[c].z();
      const AD rate = in.u[l.grf_rate + c] / g.body_weight;
      grf_rate += rate * rate;
    }
    for (size_t k = 0; k < p.clearance_spheres.size(); ++k)
      out.path[p.clearance + static_cast<int>(k)] = n.contact.clearance[p.clearance_spheres[k]];
    int slip = 0;
    for (int sphere : p.slip_spheres) {
      out.path[p.tip_slip + slip++] = n.contact.contact_point_velocity[sphere].x();
      if (p.slip_per_tip == 2) out.path[p.tip_slip + slip++] = n.contact.contact_point_velocity[sphere].z();
    }
    if (p.lateral < 0) {
      for (int k = 0; k < p.symmetry_count; ++k) {
        const std::string c = k == 0 ? "arm_flex" : "elbow_flex";
        out.path[p.symmetry + k] =
            n.q[model.coordinateIndex(c + "_r")] - n.q[model.coordinateIndex(c + "_l")];
      }
    } else {
      const int r = g.contacts.index("crutch_r"), lft = g.contacts.index("crutch_l");
      int sr = 0, sl = 0;
      for (int c = 0, s = 0; c < static_cast<int>(g.contacts.contacts.size()); ++c) {
        if (c == r) sr = s;
        if (c == lft) sl = s;
        s += static_cast<int>(g.contacts.contacts[c].spheres.size());
      }
      const auto& tr = n.contact.application[sr];
      const auto& tl = n.contact.application[sl];
      out.path[p.symmetry] = tr.x() - tl.x();
      out.path[p.symmetry + 1] = (n.contact.clearance[sr] - n.contact.clearance[sl]);
      // The body midline: the pelvis' lateral position (3D), or z = 0 (2.5D: no lateral pelvis motion).
      const AD pelvis_z = model.hasCoordinate("pelvis_tz") ? n.q[model.coordinateIndex("pelvis_tz")] : AD(0);
      out.path[p.lateral] = tr.z() - pelvis_z;
      out.path[p.lateral + 1] = pelvis_z - tl.z();
    }
    if (p.follow >= 0) {
      const multibody::Data<AD>& data = *n.data;  // poses at q, from evaluateNode: no third kinematics pass
      const std::string s = g.config.gait.injured_side == "right" ? "_r" : "_l";
      const AD ankle_x = multibody::pointPosition<AD>(model, data, model.pointIndex("ankle_centre" + s)).x();
      for (int k = 0; k < 2; ++k) {
        const std::string tip = k == 0 ? "crutch_tip_r" : "crutch_tip_l";
        out.path[p.follow + k] =
            multibody::pointPosition<AD>(model, data, model.pointIndex(tip)).x() - ankle_x;
      }
    }
    AD accelerations(0), jerk(0);
    for (int i = 0; i < l.nq; ++i) accelerations += n.qdd[i] * n.qdd[i];
    if (l.jerk >= 0)
      for (int i = 0; i < l.nq; ++i) jerk += (in.u[l.jerk + i] / 100.0) * (in.u[l.jerk + i] / 100.0);
    if (l.tau_rate >= 0)
      for (int k = 0; k < na; ++k) {
        const AD r = in.u[l.tau_rate + k] / (10.0 * g.torque_scale);
        jerk += r * r;
      }
    out.integrands[o.effort] = effort;
    out.integrands[o.accelerations] = accelerations / static_cast<double>(l.nq);
    out.integrands[o.residuals] = residuals;
    out.integrands[o.grf_rate] = grf_rate;
    out.integrands[o.jerk] = jerk;
    out.integrands[o.joint_power] = power;
    // Creep of the loaded foot spheres, (F_y / BW) (v_slip / v_transition)^2: smooth, zero in swing.
    AD creep(0);
    for (int c = 0, sphere = 0; c < nc; ++c)
      for (size_t k = 0; k < g.contacts.contacts[c].spheres.size(); ++k, ++sphere) {
        if (g.contacts.contacts[c].kind != "foot") continue;
        const auto& v = n.contact.contact_point_velocity[sphere];
        const double v_t = g.contacts.foot.transition_velocity;
        creep += n.contact.external[sphere].force.y() / g.body_weight * (v.x() * v.x() + v.z() * v.z()) /
                 (v_t * v_t);
      }
    out.integrands[o.foot_slip] = creep;
  });
}

void addGaitPathConstraintsAndObjective(GaitProblem& g, ocp::Phase& phase) {
  const PathLayout p = declarePathConstraints(g, phase);
  const ObjectiveLayout o = declareObjective(g, phase);
  addGaitNodeFunction(g, phase, p, o);
  setScheduleBounds(g, p, phase);
}

/// Periodicity: every state but the forward translation returns to its initial value (default), or the
/// reference's relaxed form (joints within a tolerance, nothing else).
void addGaitEndpointConstraints(GaitProblem& g) {
  const multibody::Model& model = *g.model;
  const ocp::Phase& phase = g.ocp.phase(0);
  const bool relaxed = g.config.gait.periodicity == "relaxed";
  const double tol = g.config.gait.relaxed_tolerance_deg * kDeg;
  std::vector<std::string> names;
  std::vector<Bounds> bounds;
  std::vector<int> states;
  for (int j = 0; j < static_cast<int>(phase.states().size()); ++j) {
    const std::string& name = phase.states()[j].name;
    if (name == "pelvis_tx") continue;
    const bool joint = j < g.layout.nq && !isRoot(model.coordinates()[j]);
    if (relaxed && !joint) continue;
    names.push_back("periodic_" + name);
    bounds.push_back(relaxed ? Bounds{-tol, tol} : Bounds::fixed(0.0));
    states.push_back(j);
  }
  g.ocp.addBoundaryConstraints(names, bounds, [states](const auto& in, auto& c) {
    for (size_t k = 0; k < states.size(); ++k)
      c[static_cast<int>(k)] = in.phase(0).xf[states[k]] - in.phase(0).x0[states[k]];
  });
  if (g.config.gait.pattern == "three-point") {
    // The reference's initial foot separation: the healthy foot has just landed ahead by half a stride.
    const GaitProblem* gp = &g;
    const double half = 0.5 * g.config.gait.stride;
    g.ocp.addBoundaryConstraint(
        "initial_foot_separation", {half - 0.1 * half, half + 0.1 * half}, [gp](const auto& in) {
          const multibody::Model& m = *gp->model;
          multibody::Data<AD> data(m);
          multibody::forwardKinematics<AD>(m, data, in.phase(0).x0.segment(0, m.nq()));
          const bool right = gp->config.gait.injured_side == "right";
          const AD healthy =
              multibody::pointPosition<AD>(m, data, m.pointIndex(right ? "ankle_centre_l" : "ankle_centre_r"))
                  .x();
          const AD injured =
              multibody::pointPosition<AD>(m, data, m.pointIndex(right ? "ankle_centre_r" : "ankle_centre_l"))
                  .x();
          return healthy - injured;
        });
  }
}

std::string mtgPath(const std::string& name) {
  return io::modelsDirectory() + "/mtg/" + name + ".toml";
}

std::vector<biomech::MtgPair> mtgPairsFor(const GaitProblem& g, const std::string& /*base_dir*/) {
  const multibody::Model& model = *g.model;
  const double mass = model.totalMass() - (g.system_weight - g.body_weight) / -model.gravity().y();
  double height = 0.0;
  std::string sex = g.config.model.sex;
  if (g.config.model.subject == "custom") {
    height = g.config.model.height;
  } else if (g.config.model.file.empty()) {
    const biomech::Subject s = biomech::referenceSubject(g.config.model.subject);
    height = s.height_m;
    sex = s.sex == biomech::Sex::Male ? "male" : "female";
  } else {
    throw std::invalid_argument(
        "actuation.mtg_set: with a model file, name the strength source: the MTG sets "
        "are scaled by body height, which a model file does not state");
  }
  const biomech::SubjectScaling scaling{mass, height};
  const std::string first =
      g.config.actuation.mtg_set == "default" ? "anderson2007_young_" + sex : g.config.actuation.mtg_set;
  std::vector<biomech::MtgSet> sets;
  for (const std::string& name : {first, std::string("gymnast_whole_body"), std::string("generic")}) {
    if (!sets.empty() && name == first) continue;
    if (!std::filesystem::exists(mtgPath(name)))
      throw std::invalid_argument("actuation.mtg_set: no MTG set '" + name + "' (looked for " +
                                  mtgPath(name) + ")");
    sets.push_back(biomech::loadMtgSet(mtgPath(name), scaling));
  }
  std::vector<const biomech::MtgSet*> priority;
  for (const auto& s : sets) priority.push_back(&s);
  const biomech::PassiveLimitSet limits = biomech::loadPassiveLimitSet(mtgPath("passive_limits_predsim"));
  std::vector<std::string> names;
  for (int i : g.actuated) names.push_back(model.coordinates()[i].name);
  std::vector<biomech::MtgPair> pairs = biomech::assembleMtgPairs(names, priority, &limits);
  biomech::applyWeakness(pairs, g.config.actuation.weakness);
  return pairs;
}

}  // namespace

std::unique_ptr<GaitProblem> buildGaitProblem(const GaitConfig& config, const std::string& base_dir) {
  auto owned = std::make_unique<GaitProblem>();
  GaitProblem& g = *owned;
  g.config = config;
  g.model = std::make_shared<const multibody::Model>(modelSpecFor(config, base_dir));
  const multibody::Model& model = *g.model;
  g.contacts = contactSetFor(model, config.gait.injured_side, config.contact);
  g.schedule = scheduleFor(config.gait.pattern);
  const double gravity = -model.gravity().y();
  double crutch_mass = 0.0;
  for (const auto& b : model.bodies())
    if (b.name.rfind("crutch", 0) == 0) crutch_mass += b.mass;
  g.system_weight = model.totalMass() * gravity;
  g.body_weight = (model.totalMass() - crutch_mass) * gravity;
  g.duration = config.gait.stride / config.gait.speed;
  g.torque_scale = 0.1 * g.body_weight;  // BW x 0.1 m: about 60 N m for 60 kg
  g.sagittal = isSagittal(model);
  for (int i = 0; i < model.nq(); ++i) (isRoot(model.coordinates()[i]) ? g.root : g.actuated).push_back(i);
  g.layout = layoutFor(config.actuation.type, model.nq(), static_cast<int>(g.actuated.size()),
                       static_cast<int>(g.contacts.contacts.size()), static_cast<int>(g.root.size()),
                       config.contact.grf == "controls", g.sagittal);
  if (config.actuation.type == "mtg") g.mtg = mtgPairsFor(g, base_dir);

  ocp::Phase& phase = g.ocp.addPhase("cycle");
  phase.setInitialTime(Bounds::fixed(0.0));
  phase.setFinalTime(Bounds::fixed(g.duration));
  declareVariables(g, phase);
  addGaitDynamics(g, phase);
  addGaitPathConstraintsAndObjective(g, phase);
  addGaitEndpointConstraints(g);
  g.mesh = scheduleMesh(g.schedule, config.mesh.intervals, config.mesh.degree);
  g.guess = initialGuess(g, base_dir);
  return owned;
}

}  // namespace crutchgait::gait
