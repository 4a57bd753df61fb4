// Umbrella header of the biomech layer: smooth switches, muscle torque generators, passive joint torques,
// foot–ground and crutch–ground contact.
#pragma once

#include "crutchgait/biomech/crutch_contact.hpp"
#include "crutchgait/biomech/foot_contact.hpp"
#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/biomech/parameter_file.hpp"
#include "crutchgait/biomech/passive_torque.hpp"
#include "crutchgait/biomech/smooth.hpp"
