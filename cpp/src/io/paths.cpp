#include "crutchgait/io/paths.hpp"

#include <cstdlib>

namespace crutchgait::io {

std::string modelsDirectory() {
  if (const char* env = std::getenv("CRUTCHGAIT_MODELS_DIR"); env && *env) return env;
  return CRUTCHGAIT_MODELS_DIR;
}

}  // namespace crutchgait::io
