#include "crutchgait/gait/physics_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "crutchgait/gait/contact_set.hpp"
#include "crutchgait/gait/limb_advance.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

double cycleMean(const Eigen::VectorXd& time, const Eigen::VectorXd& v) {
  if (time.size() < 2 || time(time.size() - 1) == time(0)) return v.size() ? v.mean() : 0.0;
  double integral = 0.0;
  for (Eigen::Index k = 1; k < time.size(); ++k)
    integral += 0.5 * (v(k) + v(k - 1)) * (time(k) - time(k - 1));
  return integral / (time(time.size() - 1) - time(0));
}

namespace {

/// Mean of a residual column over the cycle (0 when the model has no such root coordinate).
double meanResidual(const GaitResult& r, const std::string& name) {
  const int c = r.residuals.column(name);
  return c < 0 ? 0.0 : cycleMean(r.time, r.residuals.values.col(c));
}

void forceBalance(const GaitResult& r, const PhysicsTolerances& tol, std::vector<PhysicsCheck>& out) {
  const Eigen::Index n = r.time.size();
  Eigen::VectorXd fx = Eigen::VectorXd::Zero(n), fy = Eigen::VectorXd::Zero(n);
  for (const ContactTrajectory& c : r.contacts) fx += c.force.col(0), fy += c.force.col(1);
  // Periodic motion: momentum returns to its start, so ground forces plus residuals balance gravity.
  const double vertical = cycleMean(r.time, fy) + meanResidual(r, "pelvis_ty") - r.system_weight_n;
  const double horizontal = cycleMean(r.time, fx) + meanResidual(r, "pelvis_tx");
  out.push_back({"vertical_grf_balance", "mean vertical GRF (+ residual) minus weight of body and crutches",
                 std::abs(vertical) / r.body_weight_n, tol.force_balance_bw, "BW"});
  out.push_back({"horizontal_grf_balance", "mean horizontal GRF (+ residual)",
                 std::abs(horizontal) / r.body_weight_n, tol.force_balance_bw, "BW"});
}

/// Slip speed of a loaded contact: the horizontal speed of its contact points, weighted by their load.
struct SlipMeter {
  double weighted_speed = 0.0, load = 0.0;
  void add(const Eigen::Vector3d& point_velocity, double vertical_force) {
    if (vertical_force <= 0.0) return;
    weighted_speed += vertical_force * std::hypot(point_velocity.x(), point_velocity.z());
    load += vertical_force;
  }
  double speed() const { return load > 0.0 ? weighted_speed / load : 0.0; }
};

void kinematicChecks(const GaitResult& r, const multibody::Model& model, const PhysicsTolerances& tol,
                     std::vector<PhysicsCheck>& out) {
  multibody::Data<double> data(model);
  const ContactSet set = contactSetFor(model, r.config.gait.injured_side, r.config.contact);
  const Eigen::Index n = r.time.size();
  const size_t nc = set.contacts.size();
  std::vector<Eigen::VectorXd> slip(nc, Eigen::VectorXd::Zero(n));
  std::vector<bool> stance_any(nc, false);
  std::vector<const ContactTrajectory*> reported(nc);
  for (size_t c = 0; c < nc; ++c)
    for (const ContactTrajectory& t : r.contacts)
      if (t.name == set.contacts[c].name) reported[c] = &t;
  for (size_t c = 0; c < nc; ++c)
    if (!reported[c])
      throw std::logic_error("physics checks: the result has no contact " + set.contacts[c].name);
  double off_axis = 0.0, pull = 0.0, adhesion = 0.0;
  ContactState<double> state;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd q = r.coordinates.values.row(k).transpose(),
                          qd = r.speeds.values.row(k).transpose();
    multibody::forwardKinematics<double>(model, data, q, qd, Eigen::VectorXd::Zero(model.nq()));
    evaluateContacts(model, data, set, state);
    int sphere = 0;
    for (size_t c = 0; c < nc; ++c) {
      const Contact& contact = set.contacts[c];
      SlipMeter meter;
      for (size_t s = 0; s < contact.spheres.size(); ++s, ++sphere)
        meter.add(state.contact_point_velocity[sphere], state.external[sphere].force.y());
      // A whole foot or crutch pulling on the ground (a sphere's brief pull while its neighbours press
      // is within the smoothing of the contact law, and carries no weight in the objective).
      adhesion = std::max(adhesion, -reported[c]->force(k, 1));
      const double load = state.resultant[c].y();
      if (load > tol.stance_load_bw * r.body_weight_n) {
        slip[c][k] = meter.speed();
        stance_any[c] = true;
      }
      if (contact.kind == ContactKind::Crutch) {
        const Eigen::Vector3d tip = multibody::pointPosition<double>(model, data, contact.spheres[0].point);
        const Eigen::Vector3d axis =
            (multibody::pointPosition<double>(model, data, contact.axis_point) - tip).normalized();
        const Eigen::Vector3d f = reported[c]->force.row(k).transpose();  // as written to the result
        off_axis = std::max(off_axis, f.cross(axis).norm() / (1.0 + f.norm()));
        pull = std::max(pull, -f.dot(axis));
      }
    }
  }
  out.push_back({"no_adhesion", "largest pulling vertical force of a foot or crutch on the ground", adhesion,
                 tol.adhesion_n, "N"});
  out.push_back({"crutch_force_on_axis", "largest |f x axis| / (1 N + |f|) of the crutch forces", off_axis,
                 tol.crutch_off_axis, "-"});
  out.push_back({"crutch_force_pushes", "largest pulling crutch force along the axis", std::max(pull, 0.0),
                 tol.crutch_pull_n, "N"});
  for (size_t c = 0; c < nc; ++c) {
    if (!stance_any[c]) continue;
    double distance = 0.0;
    for (Eigen::Index k = 0; k + 1 < n; ++k)
      distance += 0.5 * (slip[c][k] + slip[c][k + 1]) * (r.time[k + 1] - r.time[k]);
    out.push_back({"stance_sliding:" + set.contacts[c].name,
                   "distance the loaded contact points slide over the cycle", distance, tol.stance_slip_m,
                   "m"});
  }
}

void actuatorChecks(const GaitResult& r, const multibody::Model& model, const PhysicsTolerances& tol,
                    std::vector<PhysicsCheck>& out) {
  // Every written sample with full periodicity (the last is the first shifted by the stride); otherwise
  // the last, no collocation point, is left out.
  const bool periodic = r.config.gait.periodicity == Periodicity::Full;
  const Eigen::Index rows = periodic ? r.time.size() : r.time.size() - 1;
  const std::string where = periodic ? "at every sample" : "at every sample but t = T";
  const Eigen::MatrixXd gap =
      (r.joint_torques_id.values - r.joint_torques_actuator.values).topRows(rows).cwiseAbs();
  out.push_back({"inverse_dynamics_equals_actuators", "largest |tau_ID - tau_actuator| " + where,
                 gap.size() ? gap.maxCoeff() : 0.0, tol.torque_gap_nm, "N m"});
  double excess = 0.0;
  for (size_t j = 0; j < r.residuals.names.size(); ++j) {
    const auto& coordinate = model.coordinates()[model.coordinateIndex(r.residuals.names[j])];
    const double bound =
        r.config.actuation.residualBound(coordinate.type == multibody::MotionType::Translation);
    const double largest =
        r.residuals.values.col(static_cast<Eigen::Index>(j)).head(rows).cwiseAbs().maxCoeff();
    excess = std::max(excess, largest - bound);
  }
  out.push_back({"residuals_within_bounds", "largest residual force/moment beyond its bound " + where,
                 std::max(excess, 0.0), tol.residual_bound_excess, "N or N m"});
}

/// The solution's own first and last configurations (the NLP states at t = 0 and t = T).
std::pair<Eigen::VectorXd, Eigen::VectorXd> endConfigurations(const GaitResult& r,
                                                              const multibody::Model& model) {
  Eigen::VectorXd q0(model.nq()), qf(model.nq());
  const nlp::PhaseSolution& p = r.ocp.phases.at(0);
  for (int i = 0; i < model.nq(); ++i) {
    const int c = p.stateColumn(model.coordinates()[i].name);
    q0[i] = p.states(0, c);
    qf[i] = p.states(p.states.rows() - 1, c);
  }
  return {q0, qf};
}

void strideAdvance(const GaitResult& r, const multibody::Model& model, const PhysicsTolerances& tol,
                   std::vector<PhysicsCheck>& out) {
  if (r.ocp.phases.empty()) return;
  const ContactSet set = contactSetFor(model, r.config.gait.injured_side, r.config.contact);
  const auto [q0, qf] = endConfigurations(r, model);
  double worst = 0.0;
  for (const Eigen::Vector3d& d : limbAdvances<double>(model, set, q0, qf))
    worst = std::max({worst, std::abs(d.x() - r.config.gait.stride), std::abs(d.z())});
  out.push_back({"limbs_advance_one_stride",
                 "largest |advance - stride| (forward) or |advance| (sideways) of a foot or crutch tip",
                 worst, tol.stride_advance_m, "m"});
}

}  // namespace

std::vector<PhysicsCheck> physicsChecks(const GaitResult& result, const PhysicsTolerances& tolerances) {
  std::vector<PhysicsCheck> checks;
  if (result.time.size() < 2) return checks;
  const multibody::Model model(result.model);
  forceBalance(result, tolerances, checks);
  kinematicChecks(result, model, tolerances, checks);
  strideAdvance(result, model, tolerances, checks);
  actuatorChecks(result, model, tolerances, checks);
  return checks;
}

std::vector<JointLimitTime> jointLimitTimes(const GaitResult& r, const PhysicsTolerances& tolerances) {
  std::vector<JointLimitTime> out;
  const Eigen::Index n = r.time.size();
  if (n < 2) return out;
  const multibody::Model model(r.model);
  const double margin = tolerances.joint_limit_margin_rad;
  for (const std::string& name : r.joint_torques_id.names) {
    const auto bounds = r.coordinate_bounds.find(name);
    const int c = r.coordinates.column(name);
    if (bounds == r.coordinate_bounds.end() || c < 0) continue;
    if (model.coordinates()[model.coordinateIndex(name)].type != multibody::MotionType::Rotation) continue;
    const Eigen::VectorXd q = r.coordinates.values.col(c);
    const auto share = [&](auto near) {
      Eigen::VectorXd at(n);
      for (Eigen::Index k = 0; k < n; ++k) at[k] = near(q[k]) ? 1.0 : 0.0;
      return cycleMean(r.time, at);
    };
    const double lo = bounds->second.lower, up = bounds->second.upper;
    out.push_back({name, lo, up, share([&](double v) { return v < lo + margin; }),
                   share([&](double v) { return v > up - margin; })});
  }
  return out;
}

void assessPhysics(GaitResult& result, const PhysicsTolerances& tolerances) {
  result.physics_checks = physicsChecks(result, tolerances);
  result.joint_limits = jointLimitTimes(result, tolerances);
  for (const JointLimitTime& j : result.joint_limits) {
    if (j.fraction() <= tolerances.joint_limit_warning_fraction) continue;
    std::ostringstream w;
    w.precision(3);
    w << j.coordinate << " is within " << tolerances.joint_limit_margin_rad * 180.0 / M_PI
      << " deg of a range limit for " << 100.0 * j.fraction() << " % of the cycle (lower "
      << j.lower * 180.0 / M_PI << " deg: " << 100.0 * j.at_lower << " %, upper " << j.upper * 180.0 / M_PI
      << " deg: " << 100.0 * j.at_upper << " %)";
    result.warnings.push_back(w.str());
  }
}

std::string physicsSummary(const std::vector<PhysicsCheck>& checks) {
  std::ostringstream s;
  const auto failed = std::count_if(checks.begin(), checks.end(), [](const auto& c) { return !c.passed(); });
  if (failed == 0) {
    s << "all " << checks.size() << " physics checks passed";
    return s.str();
  }
  s << failed << " of " << checks.size() << " physics checks failed:";
  for (const PhysicsCheck& c : checks)
    if (!c.passed())
      s << "\n  " << c.name << " = " << c.value << " " << c.unit << " > " << c.limit << " (" << c.meaning
        << ")";
  return s.str();
}

}  // namespace crutchgait::gait
