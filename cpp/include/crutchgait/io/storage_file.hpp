// Reading tables with named columns: OpenSim storage/motion files (.sto, .mot: header lines, "endheader",
// a tab-separated table with a time column) and CSV files (a header row of names).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "crutchgait/user_error.hpp"

namespace crutchgait::io {

struct StorageTable {
  std::vector<std::string> names;             ///< column names; the first is the time column
  Eigen::MatrixXd values;                     ///< rows x columns
  bool in_degrees = false;                    ///< header said inDegrees=yes
  int column(const std::string& name) const;  ///< -1 when absent
  Eigen::VectorXd time() const { return values.col(0); }
};

/// Reads .sto/.mot (OpenSim) or .csv; a UserError names the file, the line and the problem.
StorageTable readStorageFile(const std::string& path);

}  // namespace crutchgait::io
