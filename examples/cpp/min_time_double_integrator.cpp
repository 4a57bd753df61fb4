// Minimum-time double integrator, built against the installed crutchgait package: move a unit mass from
// rest at x = 0 to rest at x = 1 with |u| <= 1 in the least time. The answer is bang-bang: u = +1 then -1,
// switching at t = 1, so tf = 2. With an even number of mesh intervals the switch falls on a mesh break
// and the collocation is exact, so the solve must match tf = 2 to the solver's tolerance.
// Prints the solution and exits 1 when it differs from the known answer.
#include <cmath>
#include <cstdio>

#include "crutchgait/nlp/ocp_solver.hpp"

using namespace crutchgait;
using ocp::Bounds;

ocp::Problem minimumTimeDoubleIntegrator() {
  ocp::Problem problem;
  ocp::Phase& phase = problem.addPhase("move");
  phase.setFinalTime({0.1, 10.0});  // free
  phase.addState("x", Bounds::free(), Bounds::fixed(0.0), Bounds::fixed(1.0));
  phase.addState("v", Bounds::free(), Bounds::fixed(0.0), Bounds::fixed(0.0));
  phase.addControl("u", {-1.0, 1.0});
  phase.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  problem.addMayer("time", [](const auto& e) { return e.phase(0).tf; });
  return problem;
}

int main() {
  nlp::OcpSolveOptions options;
  options.solver.ipopt = nlp::accurateToleranceOptions();
  const nlp::OcpResult r =
      nlp::solveOcp(minimumTimeDoubleIntegrator(), {transcription::Mesh::uniform(10, 3)}, {}, options);
  std::printf("%s", r.summary().c_str());

  const nlp::PhaseSolution& s = r.phases[0];
  std::printf("%8s %10s %10s %10s\n", "t", "x", "v", "u");
  for (int j = 0; j < s.control_time.size(); ++j)
    std::printf("%8.4f %10.6f %10.6f %10.6f\n", s.control_time[j], s.states(j, 0), s.states(j, 1),
                s.controls(j, 0));

  // Known answer: tf = 2, and at t = 1.5 (deceleration) x = 1 - (2 - t)^2 / 2, v = 2 - t.
  const double tf_error = std::abs(s.tf - 2.0);
  const Eigen::VectorXd mid = s.stateAt(1.5);
  const double state_error = std::max(std::abs(mid[0] - 0.875), std::abs(mid[1] - 0.5));
  std::printf("tf = %.12f (exact 2, error %.1e); state error at t = 1.5: %.1e\n", s.tf, tf_error,
              state_error);
  const bool ok = r.success && tf_error < 1e-10 && state_error < 1e-10;
  std::printf("%s\n", ok ? "matches the known answer" : "DIFFERS from the known answer");
  return ok ? 0 : 1;
}
