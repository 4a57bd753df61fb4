// The error of an inconsistent optimal control problem definition.
#pragma once

#include <stdexcept>

namespace crutchgait::ocp {

/// Raised for an inconsistent problem definition; the message names the entry, the value and what was
/// expected.
class ProblemError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace crutchgait::ocp
