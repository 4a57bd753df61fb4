// Umbrella header of the multibody layer.
#pragma once

#include "crutchgait/multibody/data.hpp"
#include "crutchgait/multibody/energy.hpp"
#include "crutchgait/multibody/forward_dynamics.hpp"
#include "crutchgait/multibody/inverse_dynamics.hpp"
#include "crutchgait/multibody/kinematics.hpp"
#include "crutchgait/multibody/mass_matrix.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/multibody/spatial.hpp"
