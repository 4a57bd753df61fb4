#include "crutchgait/gait/actuation/actuation_setup.hpp"

namespace crutchgait::gait {

void VariableDeclarer::state(const std::string& name, ocp::Bounds bounds, double magnitude) {
  phase_.addState(name, bounds);
  if (magnitude > 0.0) magnitudes_[name] = magnitude;
}

void VariableDeclarer::control(const std::string& name, ocp::Bounds bounds, double magnitude) {
  phase_.addControl(name, bounds);
  if (magnitude > 0.0) magnitudes_[name] = magnitude;
}

void declareAccelerationStates(const ActuationSetup& setup, VariableDeclarer& d) {
  for (const std::string& c : setup.coordinates)
    d.state(c + "_accel", {-kAccelerationBound, kAccelerationBound}, kAccelerationMagnitude);
}

void declareAccelerationControls(const ActuationSetup& setup, VariableDeclarer& d) {
  for (const std::string& c : setup.coordinates)
    d.control(c + "_accel", {-kAccelerationBound, kAccelerationBound}, kAccelerationMagnitude);
}

void declareTorqueStates(const ActuationSetup& setup, VariableDeclarer& d) {
  for (int k = 0; k < setup.na(); ++k)
    d.state(setup.actuatedName(k) + "_torque", setup.torque_bounds[k], setup.torque_scale);
}

void declareTorqueControls(const ActuationSetup& setup, VariableDeclarer& d) {
  for (int k = 0; k < setup.na(); ++k)
    d.control(setup.actuatedName(k) + "_torque", setup.torque_bounds[k], setup.torque_scale);
}

void setGuessColumn(ocp::PhaseGuess& guess, const std::string& name, const Eigen::MatrixXd& values, int j) {
  std::vector<double>& column = guess.columns[name];
  column.resize(values.rows());
  for (Eigen::Index k = 0; k < values.rows(); ++k) column[k] = values(k, j);
}

}  // namespace crutchgait::gait
