// Where the NLP evaluation time of a crutch-gait problem goes: times each callback Ipopt makes (objective,
// gradient, constraints, Jacobian, Hessian) at the initial guess, and prints the tape and problem sizes.
// Usage: bench_gait_evaluation [CONFIG.toml ...] (default: examples/swing_through_2d.toml)
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/io/config_file.hpp"
#include "crutchgait/transcription/transcription.hpp"

using namespace crutchgait;

namespace {

template <class F>
double millisecondsPerCall(F&& f) {
  using Clock = std::chrono::steady_clock;
  int calls = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    f();
    ++calls;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < 0.5 && calls < 1000);
  return 1e3 * elapsed / calls;
}

void profile(const std::string& path) {
  const auto config = io::readConfigFile(path);
  const auto gp = gait::buildGaitProblem(config, ".");
  transcription::TranscriptionOptions options;
  options.scaling = gp->scaling;
  transcription::Transcription t(gp->ocp, {gp->mesh}, gp->guess, options);
  const int n = t.variableCount(), m = t.constraintCount();
  const Eigen::VectorXd x = t.initialPoint();
  Eigen::VectorXd g(m), grad(n), lambda = Eigen::VectorXd::Constant(m, 0.1);
  std::vector<double> jac(t.jacobianRows().size()), hes(t.hessianRows().size());
  // Each callback at a fresh point, so no cached values are reused.
  Eigen::VectorXd xp = x;
  const auto bump = [&] { xp[0] += 1e-12; };
  const double f_ms = millisecondsPerCall([&] { bump(), t.objective(xp.data()); });
  const double grad_ms = millisecondsPerCall([&] { bump(), t.objectiveGradient(xp.data(), grad.data()); });
  const double g_ms = millisecondsPerCall([&] { bump(), t.constraints(xp.data(), g.data()); });
  const double jac_ms = millisecondsPerCall([&] { bump(), t.jacobianValues(xp.data(), jac.data()); });
  const double hes_ms =
      millisecondsPerCall([&] { bump(), t.hessianValues(xp.data(), 1.0, lambda.data(), hes.data()); });
  std::printf("%s: %d variables, %d constraints, %zu Jacobian / %zu Hessian nonzeros, %d nodes\n",
              path.c_str(), n, m, jac.size(), hes.size(), gp->mesh.collocationPoints());
  const auto structure = t.structure();
  const auto& tape = *structure.phases[0].function;
  std::printf(
      "  node tape: %d inputs, %d outputs, %zu operations; gradient tape %zu operations; %zu Hessian "
      "entries per node\n",
      tape.inputs(), tape.outputs(), tape.tapeSize(), tape.gradientTapeSize(), tape.hessianRows().size());
  std::printf(
      "  per call [ms]: objective %.2f  gradient %.2f  constraints %.2f  jacobian %.2f  hessian %.2f\n", f_ms,
      grad_ms, g_ms, jac_ms, hes_ms);
  std::printf("  per iteration (f + grad + g + jac + hess) %.1f ms\n",
              f_ms + grad_ms + g_ms + jac_ms + hes_ms);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
  if (files.empty()) files.push_back("examples/swing_through_2d.toml");
  for (const auto& f : files) profile(f);
}
