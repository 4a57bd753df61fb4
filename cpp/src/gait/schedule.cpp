#include "crutchgait/gait/schedule.hpp"

#include <algorithm>
#include <stdexcept>

namespace crutchgait::gait {

const std::vector<Window>& ContactSchedule::swing(ContactGroup group) const {
  switch (group) {
    case ContactGroup::HealthyFoot:
      return healthy_foot_swing;
    case ContactGroup::InjuredFoot:
      return injured_foot_swing;
    default:
      return crutch_swing;
  }
}

bool ContactSchedule::inSwing(ContactGroup group, double s) const {
  const auto& windows = swing(group);
  return std::any_of(windows.begin(), windows.end(), [s](const Window& w) { return w.contains(s); });
}

std::vector<double> ContactSchedule::edges() const {
  std::vector<double> out;
  for (const auto* list : {&healthy_foot_swing, &injured_foot_swing, &crutch_swing, &injured_foot_loaded})
    for (const Window& w : *list)
      for (double e : {w.start, w.end})
        if (e > 0.0 && e < 1.0) out.push_back(e);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return b - a < 1e-9; }), out.end());
  return out;
}

ContactSchedule scheduleFor(const std::string& pattern) {
  ContactSchedule s;
  s.pattern = pattern;
  if (pattern == "swing-through") {
    // From crutch strike: the body swings through on the crutches while the healthy foot swings, the foot
    // lands ahead, then the crutches swing forward while the healthy foot carries the body.
    s.healthy_foot_swing = {{0.05, 0.45}};
    s.crutch_swing = {{0.55, 0.95}};
    s.injured_foot_swing = {{0.0, 1.0}};
    s.injured_foot_bears_weight = false;
  } else if (pattern == "three-point") {
    // The crutches move with the injured foot: they swing together in the first half, the healthy foot in
    // the second half, when the injured foot and the crutches share the load (design section 9).
    s.healthy_foot_swing = {{0.55, 0.95}};
    s.injured_foot_swing = {{0.05, 0.45}};
    s.crutch_swing = {{0.05, 0.45}};
    s.injured_foot_loaded = {{0.55, 0.95}};
  } else {
    throw std::invalid_argument("gait.pattern: unknown value '" + pattern +
                                "': expected 'swing-through' or 'three-point'");
  }
  return s;
}

}  // namespace crutchgait::gait
