// The actuation models of the gait problem (one header each) and their registration: the variant below is
// the list of models, and the choice table of actuation names is made from it.
#pragma once

#include <variant>
#include <vector>

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/actuation/torque_jerk.hpp"
#include "crutchgait/gait/actuation/torque_tau.hpp"

namespace crutchgait::gait {

using ActuationModel = std::variant<TorqueTauActuation, TorqueJerkActuation, MtgActuation>;

/// The choice table of actuation names, one entry per alternative of ActuationModel.
std::vector<Choice<Actuation>> actuationChoices();

/// The model of `type` (throws std::logic_error for a value outside the table).
ActuationModel makeActuation(Actuation type, ActuationSetup setup);

}  // namespace crutchgait::gait
