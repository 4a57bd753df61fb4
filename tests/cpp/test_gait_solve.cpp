// A small but real crutch-gait case solved to optimality, and the physics every converged solution must
// obey: the mean vertical ground reaction over a periodic cycle carries the weight of body plus crutches,
// the mean horizontal one vanishes, no contact pulls on the ground, crutch forces act along the crutch axis,
// crutch tips do not slide in stance, feet and crutch tips advance one stride, inverse dynamics equals the
// actuators, residuals stay inside their bounds. A result that fails one is no success.
#include <doctest/doctest.h>

#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

// The mesh of the shipped examples (30 intervals).
TEST_CASE("2D swing-through, ideal torques, 30 intervals: optimal, and physically consistent") {
  const gait::GaitConfig config = run::parseConfigToml("[mesh]\nintervals = 30\n", "ci.toml");
  const gait::GaitResult r = gait::solveGait(config);
  INFO(r.ocp.summary());
  REQUIRE(r.ocp.status_text == "optimal");
  REQUIRE(r.success());

  // Every physics check (gait/physics_checks.hpp) passes: force balance over the cycle, crutch forces on
  // the axis and pushing, no stance sliding, inverse dynamics = actuators, residuals in bounds.
  const std::vector<gait::PhysicsCheck>& checks = r.physics_checks;
  INFO(gait::physicsSummary(checks));
  // 2 balances, adhesion, 2 crutch-axis checks, sliding of foot_l and both crutches, stride advance,
  // 2 actuator checks.
  CHECK(checks.size() == 11);
  for (const auto& c : checks) CHECK_MESSAGE(c.passed(), c.name, " = ", c.value, " > ", c.limit);
  CHECK(r.status() == "optimal");
  for (const auto& t : r.ocp.objective_terms) CHECK_MESSAGE(t.value >= 0.0, t.name, " = ", t.value);

  // The last sample (t = T) is the first shifted by the stride: its dynamics hold like every other's.
  const Eigen::Index last = r.time.size() - 1;
  CHECK((r.joint_torques_id.values.row(last) - r.joint_torques_id.values.row(0)).cwiseAbs().maxCoeff() <
        1e-9);
  CHECK((r.joint_torques_id.values.row(last) - r.joint_torques_actuator.values.row(last))
            .cwiseAbs()
            .maxCoeff() < 1e-3);

  // Passive joint torques act by default (ideal torques too): the joints' damping at least.
  CHECK(r.joint_torques_passive.values.cwiseAbs().maxCoeff() > 1e-3);

  {  // The checks catch broken physics (not a SUBCASE: doctest would solve again for it).
    gait::GaitResult broken = r;
    broken.system_weight_n += 0.05 * r.body_weight_n;  // a weight the ground does not carry
    for (auto& c : broken.contacts)
      if (c.kind == gait::ContactKind::Crutch)
        c.force.col(0) += 0.2 * c.force.col(1);            // a crutch force off the axis
    broken.joint_torques_actuator.values(last, 0) += 0.1;  // actuators not matching ID at t = T
    broken.contacts[1].force(5, 1) = -2.0;                 // the healthy foot pulling on the ground
    broken.config.gait.stride += 0.01;                     // limbs advancing less than a stride
    std::map<std::string, bool> passed;
    broken.physics_checks = gait::physicsChecks(broken);
    for (const auto& c : broken.physics_checks) passed[c.name] = c.passed();
    CHECK_FALSE(passed.at("vertical_grf_balance"));
    CHECK_FALSE(passed.at("crutch_force_on_axis"));
    CHECK_FALSE(passed.at("inverse_dynamics_equals_actuators"));
    CHECK_FALSE(passed.at("no_adhesion"));
    CHECK_FALSE(passed.at("limbs_advance_one_stride"));
    CHECK(passed.at("residuals_within_bounds"));
    // Converged but unphysical: no success, and the status names the failed checks.
    CHECK(broken.ocp.success);
    CHECK_FALSE(broken.success());
    CHECK(broken.status().find("converged but unphysical") == 0);
    CHECK(broken.status().find("no_adhesion") != std::string::npos);
  }

  // Peak loads of the magnitude the earlier formulation reported (docs/sources.md: ~0.6 BW per crutch,
  // ~1.1 BW healthy foot); a coarse mesh, so the band is wide.
  for (const auto& c : r.contacts) {
    const double peak = c.force.col(1).maxCoeff() / r.body_weight_n;
    if (c.kind == gait::ContactKind::Crutch) CHECK((peak > 0.3 && peak < 1.0));
    if (c.role == gait::ContactRole::Healthy) CHECK((peak > 0.8 && peak < 2.5));
    if (c.role == gait::ContactRole::Injured)
      CHECK(peak < 0.01);  // swing-through: the injured foot never bears weight
  }
}
