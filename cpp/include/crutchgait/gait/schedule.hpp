// The contact schedule of a gait pattern: which contact groups swing when, as fractions of the cycle.
// The mesh is built so that every window edge is a mesh break, and swing is imposed per mesh interval.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::gait {

enum class ContactGroup { HealthyFoot, InjuredFoot, Crutches };

/// A swing window [start, end] of the normalized cycle time s in [0, 1].
struct Window {
  double start;
  double end;
  bool contains(double s) const { return s > start && s < end; }
};

struct ContactSchedule {
  std::string pattern;
  std::vector<Window> healthy_foot_swing;
  std::vector<Window> injured_foot_swing;
  std::vector<Window> crutch_swing;
  bool injured_foot_bears_weight = true;  ///< false: the injured foot stays in the air all cycle
  /// Where the injured foot must carry at least its minimum share (three-point: while the healthy foot
  /// swings).
  std::vector<Window> injured_foot_loaded;

  const std::vector<Window>& swing(ContactGroup group) const;
  bool inSwing(ContactGroup group, double s) const;
  /// Window edges in (0, 1), sorted, without duplicates: the mesh breaks the schedule needs.
  std::vector<double> edges() const;
};

/// The schedule of "swing-through" or "three-point" (design section 9; docs/gait.md).
ContactSchedule scheduleFor(const std::string& pattern);

}  // namespace crutchgait::gait
