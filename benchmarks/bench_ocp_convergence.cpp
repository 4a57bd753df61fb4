// Prints the convergence of the LGR transcription on the analytic test problems: errors against the
// analytic solutions as the number of intervals (h) or the degree (p) grows. Feeds docs/ocp.md.
#include <cmath>
#include <cstdio>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/test_problems.hpp"

using namespace crutchgait;

namespace {

testing::AnalyticError solve(const testing::TestProblem& t, int intervals, int degree, int& iterations) {
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("tol", 1e-12).set("bound_relax_factor", 0.0).set("max_iter", 500);
  const auto r =
      nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
  iterations = r.success ? r.iterations : -1;
  const auto& ph = r.phases[0];
  return testing::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
}

void table(const char* name, const std::vector<std::pair<int, int>>& meshes) {
  const auto t = testing::makeTestProblem(name);
  std::printf("\n%s (J* = %.12g)\n", name, t.objective);
  std::printf(
      "| intervals | degree | iterations | objective error | state error | control error | rate (state) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  double previous = NAN;
  int previous_k = 0;
  for (const auto& [k, n] : meshes) {
    int iterations = 0;
    const auto e = solve(t, k, n, iterations);
    const double rate = std::isnan(previous) || previous_k == k || meshes.front().second != n
                            ? NAN
                            : std::log(previous / e.states) / std::log(double(k) / previous_k);
    std::printf("| %d | %d | %d | %.2e | %.2e | %.2e | %s |\n", k, n, iterations, e.objective, e.states,
                e.controls, std::isnan(rate) ? "" : std::to_string(rate).substr(0, 4).c_str());
    previous = e.states;
    previous_k = k;
  }
}

}  // namespace

int main() {
  table("lqr", {{1, 2}, {1, 3}, {1, 4}, {1, 6}, {1, 8}, {1, 10}});
  table("lqr", {{2, 3}, {4, 3}, {8, 3}, {16, 3}, {32, 3}});
  table("brachistochrone", {{1, 3}, {1, 5}, {1, 7}, {1, 9}, {1, 12}});
  table("brachistochrone", {{2, 3}, {4, 3}, {8, 3}, {16, 3}, {32, 3}});
  table("bryson_denham", {{4, 3}, {8, 3}, {16, 3}, {32, 3}, {64, 3}});
  table("bryson_denham", {{3, 4}, {9, 4}});
  table("data_gain", {{1, 3}, {1, 4}, {1, 5}, {4, 3}, {8, 3}});
  return 0;
}
