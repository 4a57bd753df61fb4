#include "crutchgait/testing/synthetic_result.hpp"

#include <algorithm>
#include <cmath>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/joint_loads.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;
using multibody::ExternalForce;
using multibody::Model;
using multibody::MotionType;
using multibody::Vec3;

/// q(t) = centre + amplitude sin(omega t + phase) per coordinate, with its two derivatives; the forward
/// pelvis translation moves at the walking speed instead.
struct SineMotion {
  Eigen::VectorXd centre, amplitude, phase, velocity;
  double omega = 0.0;

  SineMotion(const Model& model, double duration, double speed) {
    const int n = model.nq();
    centre.resize(n), amplitude.resize(n), phase.resize(n), velocity = Eigen::VectorXd::Zero(n);
    omega = 2.0 * kPi / duration;
    for (int i = 0; i < n; ++i) {
      const multibody::Coordinate& c = model.coordinates()[i];
      const double margin = c.type == MotionType::Rotation ? std::min(0.3, (c.upper - c.lower) / 4.0)
                                                           : std::min(0.02, (c.upper - c.lower) / 4.0);
      centre(i) = std::clamp(c.default_value, c.lower + margin, c.upper - margin);
      amplitude(i) = 0.8 * margin;
      phase(i) = 0.7 * i;
      if (c.name == "pelvis_tx") {
        centre(i) = 0.0, amplitude(i) = 0.0, velocity(i) = speed;
      }
    }
  }
  Eigen::VectorXd q(double t) const {
    return centre + velocity * t + (amplitude.array() * (omega * t + phase.array()).sin()).matrix();
  }
  Eigen::VectorXd qd(double t) const {
    return velocity + (omega * amplitude.array() * (omega * t + phase.array()).cos()).matrix();
  }
  Eigen::VectorXd qdd(double t) const {
    return (-omega * omega * amplitude.array() * (omega * t + phase.array()).sin()).matrix();
  }
};

struct ContactSite {
  std::string name;
  gait::ContactKind kind;
  gait::Side side;
  gait::ContactRole role;
  std::vector<int> points;  ///< model points whose ground projection (mean) is the contact point
  int body;
};

std::vector<ContactSite> contactSites(const Model& model, gait::Side injured_side) {
  std::vector<ContactSite> sites;
  for (const gait::Side side : {gait::Side::Right, gait::Side::Left}) {
    const std::string s = std::string(gait::suffix(side)).substr(1);
    ContactSite foot{
        "foot_" + s, gait::ContactKind::Foot,
        side,        side == injured_side ? gait::ContactRole::Injured : gait::ContactRole::Healthy,
        {},          0};
    for (const std::string p : {"heel_", "toe_"}) foot.points.push_back(model.pointIndex(p + s));
    foot.body = model.bodyIndex("calcn_" + s);
    ContactSite crutch{"crutch_" + s,
                       gait::ContactKind::Crutch,
                       side,
                       gait::ContactRole::Crutch,
                       {model.pointIndex("crutch_tip_" + s)},
                       model.bodyIndex("crutch_" + s)};
    sites.push_back(foot);
    sites.push_back(crutch);
  }
  return sites;
}

/// Share of the needed force carried by each site at cycle phase s in [0, 1): the crutches carry most
/// around mid-cycle (swing-through), the feet the rest, the healthy foot more than the injured one.
double share(const ContactSite& site, double s) {
  const double crutches = 0.6 * 0.5 * (1.0 - std::cos(2.0 * kPi * s));
  if (site.kind == gait::ContactKind::Crutch) return 0.5 * crutches;
  return (1.0 - crutches) * (site.role == gait::ContactRole::Healthy ? 0.8 : 0.2);
}

gait::TimeSeries series(const std::vector<std::string>& names, Eigen::Index rows) {
  return {names, Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(names.size()))};
}

double trapezoid(const Eigen::VectorXd& t, const Eigen::VectorXd& v) {
  double sum = 0.0;
  for (Eigen::Index k = 1; k < t.size(); ++k) sum += 0.5 * (v(k) + v(k - 1)) * (t(k) - t(k - 1));
  return sum;
}

nlp::SolveStatus syntheticStatus(bool success) {
  return success ? nlp::SolveStatus::Optimal : nlp::SolveStatus::MaximumIterations;
}

/// An Ipopt-like history: objective and infeasibilities falling geometrically, two restoration iterations.
std::vector<nlp::IterationRecord> syntheticHistory(int iterations, double objective) {
  std::vector<nlp::IterationRecord> history;
  for (int k = 0; k <= iterations; ++k) {
    nlp::IterationRecord h;
    h.iteration = k;
    h.objective = objective * (1.0 + 4.0 * std::exp(-0.4 * k));
    h.primal_infeasibility = 10.0 * std::pow(0.5, k);
    h.dual_infeasibility = 100.0 * std::pow(0.55, k);
    h.barrier_parameter = std::max(1e-11, 0.1 * std::pow(0.2, k / 3));
    h.step_norm = 1.0 / (1.0 + k);
    h.regularization = k < 3 ? 1e-4 : 0.0;
    h.primal_step = k == 0 ? 0.0 : std::min(1.0, 0.2 + 0.1 * k);
    h.dual_step = h.primal_step;
    h.line_search_trials = k == 0 ? 0 : 1;
    h.restoration = k == 5 || k == 6;
    history.push_back(h);
  }
  return history;
}

}  // namespace

gait::GaitResult syntheticGaitResult(const SyntheticResultOptions& options) {
  gait::GaitResult r;
  r.config.model.subject = options.subject;
  r.config.model.dimension = biomech::parseDimension(options.dimension);
  if (options.mtg) r.config.actuation.type = gait::Actuation::Mtg;
  r.model = biomech::buildHumanModelSpec(biomech::referenceSubject(options.subject),
                                         biomech::parseDimension(options.dimension));
  const Model model(r.model);
  multibody::Data<double> data(model);
  const int nq = model.nq(), n = options.nodes;
  const double duration = r.config.gait.stride / r.config.gait.speed;
  const SineMotion motion(model, duration, r.config.gait.speed);
  const double g = -model.gravity()(1);
  const double crutch_mass =
      model.bodies()[model.bodyIndex("crutch_r")].mass + model.bodies()[model.bodyIndex("crutch_l")].mass;
  r.system_weight_n = model.totalMass() * g;
  r.body_weight_n = (model.totalMass() - crutch_mass) * g;
  r.body_height_m = biomech::referenceSubject(options.subject).height_m;
  r.distance_m = r.config.gait.speed * duration;

  std::vector<std::string> coords, actuated, pelvis;
  for (const multibody::Coordinate& c : model.coordinates()) {
    coords.push_back(c.name);
    (c.name.rfind("pelvis_", 0) == 0 ? pelvis : actuated).push_back(c.name);
  }
  r.time = Eigen::VectorXd::LinSpaced(n, 0.0, duration);
  r.coordinates = series(coords, n), r.speeds = series(coords, n), r.accelerations = series(coords, n);
  r.joint_torques_id = series(actuated, n), r.joint_torques_actuator = series(actuated, n);
  r.residuals = series(pelvis, n);
  r.joint_loads = gait::jointLoadSeries(model, n);
  const std::vector<ContactSite> sites = contactSites(model, r.config.gait.injured_side);
  for (const ContactSite& s : sites)
    r.contacts.push_back({s.name, s.kind, s.side, s.role, Eigen::MatrixXd::Zero(n, 3),
                          Eigen::MatrixXd::Zero(n, 3), Eigen::MatrixXd::Zero(n, 3)});

  for (int k = 0; k < n; ++k) {
    const double t = r.time(k);
    const Eigen::VectorXd q = motion.q(t), qd = motion.qd(t), qdd = motion.qdd(t);
    r.coordinates.values.row(k) = q.transpose();
    r.speeds.values.row(k) = qd.transpose();
    r.accelerations.values.row(k) = qdd.transpose();
    // Without contacts, the generalized forces of the root translations are the net force m (a_com - g).
    const Eigen::VectorXd free_tau = multibody::inverseDynamics<double>(model, data, q, qd, qdd);
    Vec3 needed = Vec3::Zero();
    for (int a = 0; a < 3; ++a) {
      static const char* names[] = {"pelvis_tx", "pelvis_ty", "pelvis_tz"};
      if (model.hasCoordinate(names[a])) needed(a) = free_tau(model.coordinateIndex(names[a]));
    }
    std::vector<Vec3> points(sites.size()), forces(sites.size());
    for (size_t c = 0; c < sites.size(); ++c) {
      Vec3 p = Vec3::Zero();
      for (int point : sites[c].points) p += multibody::pointPosition<double>(model, data, point);
      points[c] = p / static_cast<double>(sites[c].points.size());
      points[c](1) = 0.0;
      forces[c] = share(sites[c], t / duration) * needed;
    }
    // Shift every contact point forward by the same dx so the pelvis tilt residual vanishes (the residual
    // is affine in dx): the forces then carry the moments too, as on a real cycle.
    std::vector<ExternalForce<double>> external;
    const auto residualOf = [&](double dx) {
      external.clear();
      for (size_t c = 0; c < sites.size(); ++c) {
        const Vec3 world = points[c] + Vec3(dx, 0.0, 0.0);
        const multibody::BodyFrame& f = model.bodyFrames()[sites[c].body];
        const Vec3 in_link =
            data.world_rotation[f.link].transpose() * (world - data.world_translation[f.link]);
        external.push_back(
            {sites[c].body, f.rotation.transpose() * (in_link - f.translation), forces[c], Vec3::Zero()});
      }
      return Eigen::VectorXd(multibody::inverseDynamics<double>(model, data, q, qd, qdd, external));
    };
    const int tilt = model.coordinateIndex("pelvis_tilt");
    multibody::forwardKinematics<double>(model, data, q);
    const double r0 = residualOf(0.0)(tilt);
    multibody::forwardKinematics<double>(model, data, q);
    const double r1 = residualOf(1.0)(tilt);
    multibody::forwardKinematics<double>(model, data, q);
    const double dx = r1 != r0 ? -r0 / (r1 - r0) : 0.0;
    const Eigen::VectorXd tau = residualOf(dx);
    gait::recordJointLoads(model, data, external, r.joint_loads, k);
    for (size_t c = 0; c < sites.size(); ++c) {
      r.contacts[c].force.row(k) = forces[c].transpose();
      r.contacts[c].point.row(k) = (points[c] + Vec3(dx, 0.0, 0.0)).transpose();
    }
    for (size_t j = 0; j < actuated.size(); ++j) {
      const double v = tau(model.coordinateIndex(actuated[j]));
      r.joint_torques_id.values(k, static_cast<Eigen::Index>(j)) = v;
      r.joint_torques_actuator.values(k, static_cast<Eigen::Index>(j)) = v;
    }
    for (size_t j = 0; j < pelvis.size(); ++j)
      r.residuals.values(k, static_cast<Eigen::Index>(j)) = tau(model.coordinateIndex(pelvis[j]));
  }
  // Each synthetic contact acts on one body, so its body load is the contact's whole load.
  for (size_t c = 0; c < sites.size(); ++c) {
    gait::ContactTrajectory& t = r.contacts[c];
    t.body_loads.push_back({model.bodies()[sites[c].body].name, t.force, t.point, t.torque});
  }

  if (options.mtg) {
    // Flexor and extensor activations from the torque's sign, and an elastic passive component.
    std::vector<std::string> act_names, component_names;
    for (const std::string& c : actuated) {
      act_names.insert(act_names.end(), {c + ":flexion", c + ":extension"});
      component_names.insert(component_names.end(), {c + ":active", c + ":passive"});
    }
    r.activations = series(act_names, n), r.mtg_components = series(component_names, n);
    for (size_t j = 0; j < actuated.size(); ++j) {
      const auto col = static_cast<Eigen::Index>(j);
      const int i = model.coordinateIndex(actuated[j]);
      for (int k = 0; k < n; ++k) {
        const double tau = r.joint_torques_actuator.values(k, col);
        const double passive = -2.0 * (r.coordinates.values(k, i) - motion.centre(i));
        r.activations.values(k, 2 * col) = 0.01 + std::max(tau, 0.0) / r.config.actuation.max_torque;
        r.activations.values(k, 2 * col + 1) = 0.01 + std::max(-tau, 0.0) / r.config.actuation.max_torque;
        r.mtg_components.values(k, 2 * col) = tau - passive;
        r.mtg_components.values(k, 2 * col + 1) = passive;
      }
    }
  }

  // A mesh error estimate per interval between samples, largest near the middle of the cycle.
  for (int k = 0; k + 1 < n; ++k) {
    const double mid = 0.5 * (r.time(k) + r.time(k + 1)) / duration;
    const double relative = 1e-5 * std::exp(8.0 * std::exp(-40.0 * (mid - 0.5) * (mid - 0.5)));
    r.mesh_errors.push_back(
        {k, r.time(k), r.time(k + 1), 1, relative, actuated[0] + "_speed", 2.0 * relative, 10 + k, ""});
  }

  // The OCP view: one phase, states = coordinates and speeds at the nodes, controls = accelerations at
  // the interval midpoints.
  nlp::PhaseSolution phase;
  phase.name = "cycle";
  phase.mesh = transcription::Mesh::uniform(n - 1, 1);
  phase.t0 = 0.0, phase.tf = duration;
  phase.time = r.time;
  phase.control_time = 0.5 * (r.time.head(n - 1) + r.time.tail(n - 1));
  phase.states.resize(n, 2 * nq);
  phase.states << r.coordinates.values, r.speeds.values;
  phase.controls.resize(n - 1, nq);
  for (int k = 0; k < n - 1; ++k) phase.controls.row(k) = motion.qdd(phase.control_time(k)).transpose();
  for (const std::string& c : coords) phase.state_names.push_back(c);
  for (const std::string& c : coords) phase.state_names.push_back(c + "_speed");
  for (const std::string& c : coords) phase.control_names.push_back(c + "_acc");
  r.ocp.phases.push_back(phase);

  // Objective terms evaluated on the trajectories (per metre), as the gait problem names them.
  const Eigen::VectorXd effort = r.joint_torques_actuator.values.rowwise().squaredNorm();
  const Eigen::VectorXd accelerations = r.accelerations.values.rowwise().squaredNorm();
  const Eigen::VectorXd residuals = r.residuals.values.rowwise().squaredNorm();
  r.ocp.objective_terms = {
      {"effort", r.config.objective.effort * trapezoid(r.time, effort) / r.distance_m},
      {"accelerations", r.config.objective.accelerations * trapezoid(r.time, accelerations) / r.distance_m},
      {"residuals", r.config.objective.residuals * trapezoid(r.time, residuals) / r.distance_m}};
  r.ocp.objective = 0.0;
  for (const auto& term : r.ocp.objective_terms) r.ocp.objective += term.value;
  r.ocp.status = syntheticStatus(options.success);
  r.ocp.status_text = nlp::statusName(r.ocp.status);
  r.ocp.success = options.success;
  r.ocp.iterations = options.iterations;
  r.ocp.nlp.status = r.ocp.status;
  r.ocp.nlp.status_text = r.ocp.status_text;
  r.ocp.nlp.success = options.success;
  r.ocp.nlp.objective = r.ocp.objective;
  r.ocp.nlp.iterations = options.iterations;
  r.ocp.nlp.history = syntheticHistory(options.iterations, r.ocp.objective);
  r.ocp.nlp.linear_solver = r.config.solver.linear_solver;
  r.ocp.nlp.hessian_approximation = "exact";
  r.ocp.variables = static_cast<int>(phase.states.size() + phase.controls.size());
  r.ocp.constraints = static_cast<int>(phase.states.size());

  // The largest residuals against their bounds, as the solver names path-constraint violations.
  for (size_t j = 0; j < pelvis.size(); ++j) {
    Eigen::Index node = 0;
    const double value = r.residuals.values.col(static_cast<Eigen::Index>(j)).cwiseAbs().maxCoeff(&node);
    const bool moment = model.coordinates()[model.coordinateIndex(pelvis[j])].type == MotionType::Rotation;
    const double bound =
        moment ? r.config.actuation.residual_moment_bound : r.config.actuation.residual_force_bound;
    r.ocp.worst_violations.push_back({"residual_" + pelvis[j] + "[0, " + std::to_string(node) + "]",
                                      r.residuals.values(node, static_cast<Eigen::Index>(j)), -bound, bound,
                                      std::max(0.0, value - bound)});
  }
  std::sort(r.ocp.worst_violations.begin(), r.ocp.worst_violations.end(),
            [](const nlp::Violation& a, const nlp::Violation& b) { return a.violation > b.violation; });
  r.ocp.max_violation = r.ocp.worst_violations.empty() ? 0.0 : r.ocp.worst_violations.front().violation;
  r.versions = {{"crutchgait", CRUTCHGAIT_VERSION}, {"generator", "testing::syntheticGaitResult"}};
  return r;
}

}  // namespace crutchgait::testing
