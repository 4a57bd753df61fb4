#include "crutchgait/gait/actuation/actuation.hpp"

#include <stdexcept>

namespace crutchgait::gait {

namespace {

template <std::size_t... I>
std::vector<Choice<Actuation>> choicesOfAlternatives(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, ActuationModel>::choice()...};
}

template <std::size_t I = 0>
ActuationModel makeAlternative(Actuation type, ActuationSetup& setup) {
  if constexpr (I == std::variant_size_v<ActuationModel>) {
    throw std::logic_error("makeActuation: actuation value " + std::to_string(static_cast<int>(type)) +
                           " has no model");
  } else {
    using Model = std::variant_alternative_t<I, ActuationModel>;
    if (Model::choice().value == type) return Model(std::move(setup));
    return makeAlternative<I + 1>(type, setup);
  }
}

}  // namespace

std::vector<Choice<Actuation>> actuationChoices() {
  return choicesOfAlternatives(std::make_index_sequence<std::variant_size_v<ActuationModel>>());
}

ActuationModel makeActuation(Actuation type, ActuationSetup setup) {
  return makeAlternative(type, setup);
}

}  // namespace crutchgait::gait
