// A group of path constraints of the gait problem: its rows (names, bounds, scaling magnitudes), how the
// node function evaluates them from the node context, and how the contact schedule changes their bounds
// along the cycle. Each group writes only its own rows, through a bounds-checked slice.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "crutchgait/gait/node_context.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::gait {

struct PathConstraintRow {
  std::string name;
  ocp::Bounds bounds;
  double magnitude = 0.0;  ///< scaling magnitude (0: Ipopt's default scaling of the row)
};

/// Rows of one group at a node, prefilled from the declared bounds; a group may change them.
struct PathBoundsSlice {
  Eigen::Ref<Eigen::VectorXd> lower, upper;
};

struct PathConstraintGroup {
  std::vector<PathConstraintRow> rows;
  std::function<void(const NodeContext&, OutputSlice&)> evaluate;
  /// Optional: bounds at normalized cycle time s (e.g. clearance only in swing).
  std::function<void(double s, PathBoundsSlice&)> bounds_at;
  int first = -1;  ///< first path-constraint index, set when declared
};

}  // namespace crutchgait::gait
