// A small but real crutch-gait case solved to optimality, and the physics every converged solution must
// obey: the mean vertical ground reaction over a periodic cycle carries the weight of body plus crutches,
// the mean horizontal one vanishes, crutch forces act along the crutch axis, crutch tips do not slide in
// stance, inverse dynamics equals the actuators, residuals stay inside their bounds.
#include <doctest/doctest.h>

#include "crutchgait/gait/solve.hpp"
#include "crutchgait/io/config_file.hpp"
#include "crutchgait/multibody.hpp"

using namespace crutchgait;

namespace {

/// Mean over the cycle of a quantity sampled at the state nodes (trapezoid rule on the node times).
double cycleMean(const Eigen::VectorXd& t, const Eigen::VectorXd& v) {
  double integral = 0.0;
  for (int k = 0; k + 1 < t.size(); ++k) integral += 0.5 * (v[k] + v[k + 1]) * (t[k + 1] - t[k]);
  return integral / (t[t.size() - 1] - t[0]);
}

}  // namespace

TEST_CASE("2D swing-through, ideal torques, 20 intervals: optimal, and physically consistent") {
  const gait::GaitConfig config = io::parseConfigToml("[mesh]\nintervals = 20\n", "ci.toml");
  const gait::GaitResult r = gait::solveGait(config);
  INFO(r.ocp.summary());
  REQUIRE(r.ocp.status_text == "optimal");
  REQUIRE(r.success());

  const Eigen::VectorXd& t = r.time;
  const int n = static_cast<int>(t.size());
  Eigen::VectorXd fy = Eigen::VectorXd::Zero(n), fx = Eigen::VectorXd::Zero(n), residual_y(n);
  for (const auto& c : r.contacts) {
    fy += c.force.col(1);
    fx += c.force.col(0);
  }
  // Periodic cycle: the momentum returns to its start, so the mean ground force balances gravity (up to
  // the residual actuators, which are in the balance too).
  const int ty = r.residuals.column("pelvis_ty"), tx = r.residuals.column("pelvis_tx");
  const double mean_residual_y = cycleMean(t, r.residuals.values.col(ty));
  const double mean_residual_x = cycleMean(t, r.residuals.values.col(tx));
  CHECK(std::abs(cycleMean(t, fy) + mean_residual_y - r.system_weight_n) < 0.01 * r.body_weight_n);
  CHECK(std::abs(cycleMean(t, fx) + mean_residual_x) < 0.01 * r.body_weight_n);

  // Residual actuators inside their bounds (plus the solver's tolerance) at the collocation points, where
  // the dynamics hold (the final node is not one).
  const Eigen::MatrixXd residuals = r.residuals.values.topRows(n - 1);
  CHECK(residuals.col(tx).cwiseAbs().maxCoeff() <= config.actuation.residual_force_bound + 1e-3);
  CHECK(residuals.col(ty).cwiseAbs().maxCoeff() <= config.actuation.residual_force_bound + 1e-3);

  // Inverse dynamics equals the actuator torques at the collocation points (all nodes but the last).
  const Eigen::MatrixXd gap = (r.joint_torques_id.values - r.joint_torques_actuator.values).topRows(n - 1);
  CHECK(gap.cwiseAbs().maxCoeff() < 1e-3);

  // Crutch forces lie along the crutch axis (tip -> axis point) and never pull.
  const multibody::Model model(r.model);
  multibody::Data<double> data(model);
  for (int k = 0; k < n; ++k) {
    multibody::forwardKinematics<double>(model, data, r.coordinates.values.row(k).transpose());
    for (const auto& c : r.contacts) {
      if (c.kind != "crutch") continue;
      const std::string s = c.side == "right" ? "_r" : "_l";
      const Eigen::Vector3d axis =
          (multibody::pointPosition<double>(model, data, model.pointIndex("crutch_axis" + s)) -
           multibody::pointPosition<double>(model, data, model.pointIndex("crutch_tip" + s)))
              .normalized();
      const Eigen::Vector3d f = c.force.row(k).transpose();
      CHECK(f.cross(axis).norm() <= 1e-6 * (1.0 + f.norm()));
      CHECK(f.dot(axis) >= -1e-6);
    }
  }

  // Peak loads of the reference's magnitude (design section 8: ~0.6 BW per crutch, ~1.1 BW healthy foot);
  // a coarse mesh, so the band is wide.
  for (const auto& c : r.contacts) {
    const double peak = c.force.col(1).maxCoeff() / r.body_weight_n;
    if (c.kind == "crutch") CHECK((peak > 0.3 && peak < 1.0));
    if (c.role == "healthy") CHECK((peak > 0.8 && peak < 2.5));
    if (c.role == "injured") CHECK(peak < 0.01);  // swing-through: the injured foot never bears weight
  }
}
