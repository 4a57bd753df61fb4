#include "crutchgait/gait/result.hpp"

#include <algorithm>

namespace crutchgait::gait {

int TimeSeries::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

bool GaitResult::physical() const {
  return std::all_of(physics_checks.begin(), physics_checks.end(), [](const auto& c) { return c.passed(); });
}

bool GaitResult::success() const {
  return ocp.success && physical();
}

std::string GaitResult::status() const {
  if (!ocp.success || physical()) return ocp.status_text;
  std::string failed;
  for (const PhysicsCheck& c : physics_checks)
    if (!c.passed()) failed += (failed.empty() ? "" : ", ") + c.name;
  return "converged but unphysical (" + ocp.status_text + "; failed: " + failed + ")";
}

int GaitResult::totalIterations() const {
  if (stages.empty()) return ocp.iterations;
  int n = 0;
  for (const SolveStage& s : stages) n += s.iterations;
  return n;
}

double GaitResult::totalSolveSeconds() const {
  if (stages.empty()) return ocp.nlp.timing.total;
  double t = 0.0;
  for (const SolveStage& s : stages) t += s.seconds;
  return t;
}

}  // namespace crutchgait::gait
