// MTG activation dynamics: activations become states driven by excitations through the first-order law
// biomech::activationRate. A real gait solve converges with them, and its activations are what integrating
// that law from the solved start under the solved excitations gives.
#include <doctest/doctest.h>

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

namespace {

/// Activation at time t integrated with RK4 from a(t0) under the solution's excitation polynomial.
double integrateActivation(const nlp::PhaseSolution& p, int excitation, double a, double t0, double t1) {
  const int steps = 200;
  const double h = (t1 - t0) / steps;
  auto rate = [&](double t, double act) {
    const double u = p.controlAt(t)[excitation];
    return biomech::activationRate<double>(biomech::ActivationDynamics{}, u, act);
  };
  double t = t0;
  for (int k = 0; k < steps; ++k, t += h) {
    const double k1 = rate(t, a), k2 = rate(t + h / 2, a + h / 2 * k1), k3 = rate(t + h / 2, a + h / 2 * k2),
                 k4 = rate(t + h, a + h * k3);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

}  // namespace

TEST_CASE("MTG activation dynamics: the solve converges and activations follow the excitations' law") {
  const gait::GaitConfig config = run::parseConfigToml(
      "[actuation]\ntype = \"mtg\"\nactivation_dynamics = true\n[mesh]\nintervals = 30\n", "activation.toml");
  const gait::GaitResult r = gait::solveGait(config);
  INFO(r.ocp.summary());
  REQUIRE(r.success());
  for (const gait::PhysicsCheck& c : gait::physicsChecks(r)) {
    CAPTURE(c.name);
    CHECK(c.passed());
  }
  const nlp::PhaseSolution& p = r.ocp.phases[0];
  int checked = 0;
  for (const char* joint : {"knee_angle_l", "hip_flexion_l", "ankle_angle_l"})
    for (const char* direction : {"_pos", "_neg"}) {
      const int state = p.stateColumn(std::string(joint) + "_activation" + direction);
      const int control = p.controlColumn(std::string(joint) + "_excitation" + direction);
      REQUIRE(state >= 0);
      REQUIRE(control >= 0);
      // Over each of the first mesh intervals, from the solved activation at its start.
      for (int i = 0; i + 1 < p.mesh.intervals() && i < 10; ++i) {
        const double t0 = p.t0 + p.mesh.breaks[i] * (p.tf - p.t0),
                     t1 = p.t0 + p.mesh.breaks[i + 1] * (p.tf - p.t0);
        const double start = p.stateAt(t0)[state];
        CHECK(integrateActivation(p, control, start, t0, t1) ==
              doctest::Approx(p.stateAt(t1)[state]).epsilon(2e-3));
        ++checked;
      }
    }
  CHECK(checked == 60);
  // The activations are states now: they are continuous and stay in [0, 1].
  CHECK(r.activations.values.minCoeff() >= -1e-8);
  CHECK(r.activations.values.maxCoeff() <= 1.0 + 1e-8);
}
