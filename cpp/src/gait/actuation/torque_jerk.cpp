#include "crutchgait/gait/actuation/torque_jerk.hpp"

namespace crutchgait::gait {

void TorqueJerkActuation::declareControls(VariableDeclarer& d) const {
  for (const std::string& c : s_.coordinates) d.control(c + "_jerk", {-1e5, 1e5}, 500.0);
  declareTorqueControls(s_, d);
}

void TorqueJerkActuation::guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const {
  for (int i = 0; i < s_.nq(); ++i) setGuessColumn(guess, s_.coordinates[i] + "_jerk", t.jerk, i);
  for (int k = 0; k < s_.na(); ++k) setGuessColumn(guess, s_.actuatedName(k) + "_torque", t.tau, k);
}

}  // namespace crutchgait::gait
