// A small but real crutch-gait case solved to optimality, and the physics every converged solution must
// obey: the mean vertical ground reaction over a periodic cycle carries the weight of body plus crutches,
// the mean horizontal one vanishes, crutch forces act along the crutch axis, crutch tips do not slide in
// stance, inverse dynamics equals the actuators, residuals stay inside their bounds.
#include <doctest/doctest.h>

#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

// The mesh of the shipped examples (30 intervals). At 20 intervals the restructured problem's iteration path
// (zero-weight terms no longer taped) ends in the foot_slip exploit that is still open: the term weights slip
// by the signed vertical force, so an adhesive contact makes it negative ("optimal" at objective -590 after
// 943 iterations, three physics checks failing), which this test then catches.
TEST_CASE("2D swing-through, ideal torques, 30 intervals: optimal, and physically consistent") {
  const gait::GaitConfig config = run::parseConfigToml("[mesh]\nintervals = 30\n", "ci.toml");
  const gait::GaitResult r = gait::solveGait(config);
  INFO(r.ocp.summary());
  REQUIRE(r.ocp.status_text == "optimal");
  REQUIRE(r.success());

  // Every physics check (gait/physics_checks.hpp) passes: force balance over the cycle, crutch forces on
  // the axis and pushing, no stance sliding, inverse dynamics = actuators, residuals in bounds.
  const std::vector<gait::PhysicsCheck> checks = gait::physicsChecks(r);
  INFO(gait::physicsSummary(checks));
  CHECK(checks.size() ==
        9);  // 2 balances, 2 crutch-axis checks, sliding of foot_l and both crutches, 2 actuator
  for (const auto& c : checks) CHECK_MESSAGE(c.passed(), c.name, " = ", c.value, " > ", c.limit);

  {  // The checks catch broken physics (not a SUBCASE: doctest would solve again for it).
    gait::GaitResult broken = r;
    broken.system_weight_n += 0.05 * r.body_weight_n;  // a weight the ground does not carry
    for (auto& c : broken.contacts)
      if (c.kind == gait::ContactKind::Crutch)
        c.force.col(0) += 0.2 * c.force.col(1);         // a crutch force off the axis
    broken.joint_torques_actuator.values(3, 0) += 0.1;  // actuators not matching ID
    std::map<std::string, bool> passed;
    for (const auto& c : gait::physicsChecks(broken)) passed[c.name] = c.passed();
    CHECK_FALSE(passed.at("vertical_grf_balance"));
    CHECK_FALSE(passed.at("crutch_force_on_axis"));
    CHECK_FALSE(passed.at("inverse_dynamics_equals_actuators"));
    CHECK(passed.at("residuals_within_bounds"));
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
