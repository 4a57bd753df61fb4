// Where the NLP evaluation time of a crutch-gait problem goes: times each callback Ipopt makes (objective,
// gradient, constraints, Jacobian, Hessian) at the initial guess, and prints the tape and problem sizes.
// Usage: bench_gait_evaluation [CONFIG.toml ...] (default: examples/swing_through_2d.toml)
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/run/config_file.hpp"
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
  const auto config = run::readConfigFile(path);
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
      "  node tape: %d inputs, %d outputs, %zu operations; Jacobian: %zu colours, tape %zu operations; "
      "Hessian: %zu colours, tape %zu operations, %zu entries per node\n",
      tape.inputs(), tape.outputs(), tape.tapeSize(), tape.jacobianColors(), tape.jacobianTapeSize(),
      tape.hessianColors(), tape.hessianTapeSize(), tape.hessianRows().size());
  std::printf(
      "  per call [ms]: objective %.2f  gradient %.2f  constraints %.2f  jacobian %.2f  hessian %.2f\n", f_ms,
      grad_ms, g_ms, jac_ms, hes_ms);
  std::printf("  per iteration (f + grad + g + jac + hess) %.1f ms\n",
              f_ms + grad_ms + g_ms + jac_ms + hes_ms);
  // One node's tape alone (the time of each call is the one that grows with the tape).
  auto& node = const_cast<transcription::TapedFunction&>(tape);
  const auto& phase = structure.phases[0];
  Eigen::VectorXd z(node.inputs()), dynamic(node.dynamics()),
      weights = Eigen::VectorXd::Constant(node.outputs(), 0.1);
  for (int i = 0; i < node.inputs(); ++i) z[i] = x[phase.z_index[static_cast<std::size_t>(i)]];
  for (int i = 0; i < node.dynamics(); ++i) dynamic[i] = phase.dynamic[static_cast<std::size_t>(i)];
  std::vector<double> y(node.outputs()), node_jac(node.jacobianRows().size()),
      node_hes(node.hessianRows().size());
  const double dyn_us = 1e3 * millisecondsPerCall([&] { dynamic[0] += 1e-15, node.setDynamic(dynamic); });
  const double val_us = 1e3 * millisecondsPerCall([&] { z[0] += 1e-15, node.values(z.data(), y.data()); });
  const double jac_us =
      1e3 * millisecondsPerCall([&] { z[0] += 1e-15, node.jacobian(z.data(), node_jac.data()); });
  const double hes_us = 1e3 * millisecondsPerCall([&] {
                          z[0] += 1e-15, node.hessian(z.data(), weights.data(), node_hes.data());
                        });
  const double dyn_hes_us = 1e3 * millisecondsPerCall([&] {
                              dynamic[0] += 1e-15, node.setDynamic(dynamic),
                                  node.hessian(z.data(), weights.data(), node_hes.data());
                            });
  std::printf(
      "  per node [us]: set dynamic %.1f  values %.1f  jacobian %.1f  hessian %.1f  (set dynamic + hessian "
      "%.1f)\n",
      dyn_us, val_us, jac_us, hes_us, dyn_hes_us);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
  if (files.empty()) files.push_back("examples/swing_through_2d.toml");
  try {
    for (const auto& f : files) profile(f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_gait_evaluation: %s\n", e.what());
    return 2;
  }
}
