#include "crutchgait/gait/actuation/torque_tau.hpp"

namespace crutchgait::gait {

void TorqueTauActuation::declareControls(VariableDeclarer& d) const {
  declareAccelerationControls(s_, d);
  for (int k = 0; k < s_.na(); ++k)
    d.control(s_.actuatedName(k) + "_torque_rate", {-1e5, 1e5}, 10.0 * s_.torque_scale);
}

void TorqueTauActuation::guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const {
  for (int k = 0; k < s_.na(); ++k) {
    setGuessColumn(guess, s_.actuatedName(k) + "_torque", t.tau, k);
    setGuessColumn(guess, s_.actuatedName(k) + "_torque_rate", t.tau_rate, k);
  }
}

}  // namespace crutchgait::gait
