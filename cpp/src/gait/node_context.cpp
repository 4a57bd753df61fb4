#include "crutchgait/gait/node_context.hpp"

#include <stdexcept>
#include <string>

namespace crutchgait::gait {

AD& OutputSlice::operator[](int k) {
  if (k < 0 || k >= count_)
    throw std::logic_error("node output: row " + std::to_string(k) + " of a group of " +
                           std::to_string(count_));
  return target_[first_ + k];
}

}  // namespace crutchgait::gait
