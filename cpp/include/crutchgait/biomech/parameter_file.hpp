// Helpers shared by the biomechanical parameter files (MTG sets, passive limits, weakness tables), whose
// mistakes are crutchgait::UserError naming the file, the dotted key, the value found and what was expected.
#pragma once

#include <string>

#include "crutchgait/user_error.hpp"

namespace crutchgait::biomech {

/// "knee_angle_r" → "knee_angle", "lumbar_extension" → "lumbar_extension": parameter files are side-free.
std::string sideFreeCoordinateName(const std::string& coordinate);

}  // namespace crutchgait::biomech
