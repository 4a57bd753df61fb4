// The random test trees live in the library (Python tests use them too).
#pragma once

#include "crutchgait/multibody/random_model.hpp"

namespace crutchgait::testing {
using multibody::randomModelSpec;
}  // namespace crutchgait::testing
