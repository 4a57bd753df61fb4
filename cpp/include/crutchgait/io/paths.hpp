// Where the shipped data (models/: model files, MTG parameter sets) is found.
#pragma once

#include <string>

namespace crutchgait::io {

/// $CRUTCHGAIT_MODELS_DIR if set (the Python package sets it to its installed copy), else the source tree's
/// models/ directory recorded at build time.
std::string modelsDirectory();

}  // namespace crutchgait::io
