#include "crutchgait/gait/result.hpp"

#include <algorithm>

namespace crutchgait::gait {

int TimeSeries::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace crutchgait::gait
