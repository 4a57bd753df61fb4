#include "crutchgait/gait/objective.hpp"

#include <algorithm>

#include "crutchgait/biomech/smooth.hpp"
#include "crutchgait/gait/problem.hpp"

namespace crutchgait::gait {

namespace {

AD effort(const GaitProblem& g, const NodeContext& n) {
  return std::visit([&](const auto& a) { return a.effort(n.x(), n.u(), n.active_torque); }, g.actuation);
}

AD jerk(const GaitProblem& g, const NodeContext& n) {
  return std::visit([&](const auto& a) { return a.jerk(n.x(), n.u()); }, g.actuation);
}

/// Mean squared joint acceleration.
AD accelerations(const NodeContext& n) {
  AD sum(0);
  for (int i = 0; i < n.qdd.size(); ++i) sum += n.qdd[i] * n.qdd[i];
  return sum / static_cast<double>(n.qdd.size());
}

/// Residual actuators relative to their bounds, squared.
AD residuals(const GaitProblem& g, const NodeContext& n) {
  AD sum(0);
  for (size_t k = 0; k < g.root.size(); ++k) {
    const AD r = n.u()[g.layout.residual + static_cast<int>(k)] / std::max(g.residualBound(g.root[k]), 1e-3);
    sum += r * r;
  }
  return sum;
}

/// Rates of the vertical contact forces in body weights per second, squared.
AD grfRate(const GaitProblem& g, const NodeContext& n) {
  AD sum(0);
  for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
    const AD rate = n.u()[g.layout.grf_rate + static_cast<int>(c)] / g.body_weight;
    sum += rate * rate;
  }
  return sum;
}

/// Joint power of the actuators relative to the torque scale, squared.
AD jointPower(const GaitProblem& g, const NodeContext& n) {
  AD sum(0);
  for (size_t k = 0; k < g.actuated.size(); ++k) {
    const AD p = n.active_torque[static_cast<int>(k)] * n.qd[g.actuated[k]] / g.torque_scale;
    sum += p * p;
  }
  return sum;
}

/// Smoothing of the compressive part of a sphere's vertical force [N]: its value at zero load is half of it,
/// and the square of the smoothed part has a curvature bounded independently of it.
constexpr double kCompressionSmoothingN = 0.1;

/// Frictional slip power of the loaded foot spheres, squared: sum of (F_y+ / BW * v_slip / v_transition)^2
/// with F_y+ the smooth compressive part of each sphere's vertical force. Non-negative by construction: an
/// adhesive (negative) vertical force weighs nothing, so it cannot make the term negative.
AD footSlip(const GaitProblem& g, const NodeContext& n) {
  AD sum(0);
  const double v_t = g.config.contact.foot_friction_transition;
  for (size_t c = 0, sphere = 0; c < g.contacts.contacts.size(); ++c)
    for (size_t k = 0; k < g.contacts.contacts[c].spheres.size(); ++k, ++sphere) {
      if (g.contacts.contacts[c].kind != ContactKind::Foot) continue;
      const auto& v = n.contact.contact_point_velocity[sphere];
      const AD load =
          biomech::smooth::positivePart(n.contact.external[sphere].force.y(), kCompressionSmoothingN) /
          g.body_weight;
      sum += load * load * (v.x() * v.x() + v.z() * v.z()) / (v_t * v_t);
    }
  return sum;
}

/// Smoothing of the injured foot's load above its tolerated level [body weights].
constexpr double kExcessLoadSmoothingBw = 0.01;

/// The injured foot's vertical load above the patient's tolerated load, in body weights, squared: the
/// protective unloading of a painful or healing limb, which a patient trades against the effort of loading
/// the arms (free weight bearing). Zero below the tolerated load, so it predicts, not prescribes, the load.
AD protection(const GaitProblem& g, const NodeContext& n) {
  AD sum(0);
  const double tolerated = g.config.weight_bearing.tolerated_load;
  for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
    if (g.contacts.contacts[c].role != ContactRole::Injured) continue;
    const AD excess = biomech::smooth::positivePart(n.contact.resultant[c].y() / g.body_weight - tolerated,
                                                    kExcessLoadSmoothingBw);
    sum += excess * excess;
  }
  return sum;
}

}  // namespace

std::vector<ObjectiveTerm> objectiveTerms(const GaitProblem& problem) {
  const GaitProblem* g = &problem;
  const ObjectiveConfig& w = problem.config.objective;
  return {
      {"effort", w.effort, true, [g](const NodeContext& n) { return effort(*g, n); }},
      {"accelerations", w.accelerations, true, [](const NodeContext& n) { return accelerations(n); }},
      {"residuals", w.residuals, true, [g](const NodeContext& n) { return residuals(*g, n); }},
      {"grf_rate", w.grf_rate, true, [g](const NodeContext& n) { return grfRate(*g, n); }},
      {"jerk", w.jerk, true, [g](const NodeContext& n) { return jerk(*g, n); }},
      {"joint_power", w.joint_power, true, [g](const NodeContext& n) { return jointPower(*g, n); }},
      {"foot_slip", w.foot_slip, true, [g](const NodeContext& n) { return footSlip(*g, n); }},
      {"protection", problem.config.weight_bearing.mode == WeightBearingMode::Free ? w.protection : 0.0, true,
       [g](const NodeContext& n) { return protection(*g, n); }},
  };
}

}  // namespace crutchgait::gait
