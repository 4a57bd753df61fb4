#include "crutchgait/gait/continuation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crutchgait::gait {

namespace {

/// The neighbour's values: the configuration defaults, the gait the default guess and scaling were built
/// around (0.6 m/s, 1.0 m, injured foot 0.15-0.3 body weights).
GaitConfig neighbourOf(const GaitConfig& target) {
  const GaitConfig defaults;
  GaitConfig n = target;
  n.gait.speed = defaults.gait.speed;
  n.gait.stride = defaults.gait.stride;
  n.weight_bearing.injured_foot_max = defaults.weight_bearing.injured_foot_max;
  n.weight_bearing.injured_foot_min = defaults.weight_bearing.injured_foot_min;
  return n;
}

double between(double from, double to, double s) {
  return from + s * (to - from);
}

}  // namespace

int continuationSteps(const GaitConfig& from, const GaitConfig& to) {
  // At most 25 % of speed or stride and 0.1 body weights of a weight-bearing limit per stage.
  const auto ratio = [](double a, double b) { return std::abs(std::log(b / a)) / std::log(1.25); };
  const double steps =
      std::max({ratio(from.gait.speed, to.gait.speed), ratio(from.gait.stride, to.gait.stride),
                std::abs(to.weight_bearing.injured_foot_max - from.weight_bearing.injured_foot_max) / 0.1,
                std::abs(to.weight_bearing.injured_foot_min - from.weight_bearing.injured_foot_min) / 0.1});
  return std::max(1, static_cast<int>(std::ceil(steps - 1e-9)));
}

std::vector<GaitConfig> continuationPath(const GaitConfig& target) {
  const GaitConfig from = neighbourOf(target);
  const bool same = from.gait.speed == target.gait.speed && from.gait.stride == target.gait.stride &&
                    from.weight_bearing.injured_foot_max == target.weight_bearing.injured_foot_max &&
                    from.weight_bearing.injured_foot_min == target.weight_bearing.injured_foot_min;
  if (same) return {};
  const int steps = continuationSteps(from, target);
  std::vector<GaitConfig> path{from};
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    GaitConfig c = target;
    if (k < steps) {  // the last stage is the target exactly, not a rounded interpolation of it
      c.gait.speed = between(from.gait.speed, target.gait.speed, s);
      c.gait.stride = between(from.gait.stride, target.gait.stride, s);
      const WeightBearingConfig &a = from.weight_bearing, &b = target.weight_bearing;
      c.weight_bearing.injured_foot_max = between(a.injured_foot_max, b.injured_foot_max, s);
      c.weight_bearing.injured_foot_min = between(a.injured_foot_min, b.injured_foot_min, s);
    }
    path.push_back(c);
  }
  return path;
}

SolveStage stageOf(const GaitConfig& config, std::string name, int iteration_limit) {
  SolveStage s;
  s.name = std::move(name);
  s.speed = config.gait.speed;
  s.stride = config.gait.stride;
  s.injured_foot_max = config.weight_bearing.injured_foot_max;
  s.injured_foot_min = config.weight_bearing.injured_foot_min;
  s.iteration_limit = iteration_limit;
  return s;
}

std::string describeStages(const std::vector<SolveStage>& stages) {
  std::ostringstream out;
  for (const SolveStage& s : stages) {
    out << s.name << " (speed " << s.speed << " m/s, stride " << s.stride << " m, injured foot "
        << s.injured_foot_min << "-" << s.injured_foot_max << " BW): " << s.iterations << " of "
        << s.iteration_limit << " iterations, " << s.seconds << " s, " << s.status;
    if (!s.warm_start.empty()) out << "; " << s.warm_start;
    out << "\n";
  }
  return out.str();
}

}  // namespace crutchgait::gait
