// The contact schedule of a gait pattern: when each foot and each crutch swings, as fractions of the cycle.
// The mesh is built so that every window edge is a mesh break, and swing is imposed per mesh interval.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "crutchgait/gait/choices.hpp"

namespace crutchgait::gait {

/// The four ground contacts of a crutch-gait model, in the order of the contact set.
enum class Limb { RightFoot, LeftFoot, RightCrutch, LeftCrutch };
constexpr std::array<Limb, 4> kLimbs = {Limb::RightFoot, Limb::LeftFoot, Limb::RightCrutch, Limb::LeftCrutch};
Limb footOf(Side side);
Limb crutchOf(Side side);
/// The contact's name: foot_r, foot_l, crutch_r, crutch_l.
std::string limbName(Limb limb);

/// A window (start, end) of the normalized cycle time s in [0, 1].
struct Window {
  double start;
  double end;
  bool contains(double s) const { return s > start && s < end; }
};

struct ContactSchedule {
  std::array<std::vector<Window>, 4> swing_windows;  ///< per Limb
  /// Feet that stay in the air all cycle (swing-through: the injured foot).
  std::array<bool, 4> bears_weight = {true, true, true, true};

  const std::vector<Window>& swing(Limb limb) const { return swing_windows[static_cast<int>(limb)]; }
  void setSwing(Limb limb, std::vector<Window> windows) { swing_windows[static_cast<int>(limb)] = windows; }
  bool inSwing(Limb limb, double s) const;
  bool bearsWeight(Limb limb) const { return bears_weight[static_cast<int>(limb)]; }
  /// Both crutches swing in the same windows: they move as a pair (symmetric in a sagittal model).
  bool crutchesPaired() const;
  /// Window edges in (0, 1), sorted, without duplicates, plus `extra` edges of the pattern's own windows:
  /// the mesh breaks the schedule needs.
  std::vector<double> edges(const std::vector<Window>& extra = {}) const;
};

}  // namespace crutchgait::gait
