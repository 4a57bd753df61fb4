#include "crutchgait/gait/gait_physics.hpp"

#include <filesystem>
#include <stdexcept>

#include "crutchgait/gait/physical_dynamics.hpp"
#include "crutchgait/multibody/kinematics.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

namespace {

void requireSize(const Eigen::VectorXd& v, int size, const std::string& what) {
  if (v.size() != size)
    throw std::invalid_argument(what + " has " + std::to_string(v.size()) + " entries, expected " +
                                std::to_string(size));
}

std::vector<std::string> namesOf(const std::vector<ocp::VariableSpec>& specs) {
  std::vector<std::string> out;
  for (const auto& s : specs) out.push_back(s.name);
  return out;
}

}  // namespace

GaitPhysics::GaitPhysics(std::unique_ptr<GaitProblem> problem) : problem_(std::move(problem)) {}

GaitPhysics GaitPhysics::ofFolder(const std::string& folder) {
  const std::filesystem::path config = std::filesystem::path(folder) / "config.toml";
  if (!std::filesystem::is_regular_file(config))
    throw UserError(folder, "", "config.toml", "a result folder holding config.toml (written by a solve)");
  return GaitPhysics(buildGaitProblem(run::readConfigFile(config.string()), folder));
}

std::vector<std::string> GaitPhysics::stateNames() const {
  return namesOf(problem_->ocp.phase(0).states());
}
std::vector<std::string> GaitPhysics::controlNames() const {
  return namesOf(problem_->ocp.phase(0).controls());
}
std::vector<std::string> GaitPhysics::contactNames() const {
  std::vector<std::string> out;
  for (const Contact& c : problem_->contacts.contacts) out.push_back(c.name);
  return out;
}

Eigen::VectorXd GaitPhysics::stateDerivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  requireSize(x, problem_->layout.states, "the state vector");
  requireSize(u, problem_->layout.controls, "the control vector");
  if (!dynamics_) dynamics_ = physicalDynamics(*problem_, x, u);
  Eigen::VectorXd xdot(x.size());
  dynamics_(0.0, x, u, xdot);
  return xdot;
}

Eigen::MatrixXd GaitPhysics::contactForces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const multibody::Model& model = *problem_->model;
  requireSize(q, model.nq(), "q");
  requireSize(qd, model.nq(), "q'");
  multibody::Data<double> data(model);
  multibody::forwardKinematics<double>(model, data, q, qd, Eigen::VectorXd::Zero(model.nq()));
  ContactState<double> state;
  evaluateContacts(model, data, problem_->contacts, state);
  Eigen::MatrixXd forces(static_cast<int>(state.resultant.size()), 3);
  for (size_t c = 0; c < state.resultant.size(); ++c) forces.row(static_cast<int>(c)) = state.resultant[c];
  return forces;
}

}  // namespace crutchgait::gait
