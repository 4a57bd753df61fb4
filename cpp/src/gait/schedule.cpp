#include "crutchgait/gait/schedule.hpp"

#include <algorithm>

namespace crutchgait::gait {

Limb footOf(Side side) {
  return side == Side::Right ? Limb::RightFoot : Limb::LeftFoot;
}

Limb crutchOf(Side side) {
  return side == Side::Right ? Limb::RightCrutch : Limb::LeftCrutch;
}

std::string limbName(Limb limb) {
  switch (limb) {
    case Limb::RightFoot:
      return "foot_r";
    case Limb::LeftFoot:
      return "foot_l";
    case Limb::RightCrutch:
      return "crutch_r";
    case Limb::LeftCrutch:
      return "crutch_l";
  }
  return "<invalid>";
}

bool ContactSchedule::inSwing(Limb limb, double s) const {
  const auto& windows = swing(limb);
  return std::any_of(windows.begin(), windows.end(), [s](const Window& w) { return w.contains(s); });
}

bool ContactSchedule::crutchesPaired() const {
  const auto& r = swing(Limb::RightCrutch);
  const auto& l = swing(Limb::LeftCrutch);
  return std::equal(r.begin(), r.end(), l.begin(), l.end(),
                    [](const Window& a, const Window& b) { return a.start == b.start && a.end == b.end; });
}

std::vector<double> ContactSchedule::edges(const std::vector<Window>& extra) const {
  std::vector<double> out;
  auto add = [&out](const std::vector<Window>& windows) {
    for (const Window& w : windows)
      for (double e : {w.start, w.end})
        if (e > 0.0 && e < 1.0) out.push_back(e);
  };
  for (const auto& windows : swing_windows) add(windows);
  add(extra);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return b - a < 1e-9; }), out.end());
  return out;
}

}  // namespace crutchgait::gait
