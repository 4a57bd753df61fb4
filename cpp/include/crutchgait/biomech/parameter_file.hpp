// The error raised for bad biomechanical parameter files (MTG sets, passive limits, weakness tables).
#pragma once

#include <stdexcept>
#include <string>

namespace crutchgait::biomech {

/// Thrown with a message naming the file, the key (dotted path), the offending value and what was expected.
class ParameterFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "knee_angle_r" → "knee_angle", "lumbar_extension" → "lumbar_extension": parameter files are side-free.
std::string sideFreeCoordinateName(const std::string& coordinate);

}  // namespace crutchgait::biomech
