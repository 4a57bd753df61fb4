#include "crutchgait/ocp/output_view.hpp"

namespace crutchgait::ocp {

void throwOutputRangeError(const std::string* writer, const std::string& entries, Eigen::Index offset,
                           Eigen::Index size, Eigen::Index total, const std::string& what) {
  const std::string window = offset == 0 && size == total ? entries
                                                          : entries + "[" + std::to_string(offset) + ".." +
                                                                std::to_string(offset + size - 1) + "]";
  throw ProblemError((writer ? *writer : std::string("a function")) + ": wrote " + what + " of " + window +
                     " (" + std::to_string(size) + " entries" +
                     (size > 0 ? ", valid indices 0.." + std::to_string(size - 1) : std::string()) + ")");
}

}  // namespace crutchgait::ocp
