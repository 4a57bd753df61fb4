// Muscle torque generators: an agonist/antagonist pair per actuated coordinate (biomech/mtg.hpp), driven
// by activations in [0, 1]. Activations are controls, or, with activation dynamics, states driven by
// excitations u in [0, 1] through the first-order law biomech::activationRate (time constants of 50 ms for
// activation and deactivation, as in RBDL's torque-muscle example model; docs/actuation.md).
// Accelerations are controls.
#pragma once

#include "crutchgait/gait/actuation/actuation_setup.hpp"
#include "crutchgait/gait/choices.hpp"

namespace crutchgait::gait {

struct GaitConfig;

class MtgActuation {
 public:
  static Choice<Actuation> choice() {
    return {Actuation::Mtg, "mtg", "muscle torque generator pairs driven by activations"};
  }
  MtgActuation() = default;
  explicit MtgActuation(ActuationSetup setup) : s_(std::move(setup)) {}

  int stateCount() const { return s_.activation_dynamics ? 2 * s_.na() : 0; }
  int controlCount() const { return s_.nq() + 2 * s_.na(); }
  void declareStates(VariableDeclarer& d) const;
  void declareControls(VariableDeclarer& d) const;
  template <class S>
  void derivatives(const ocp::Vector<S>& x, const ocp::Vector<S>& u, ocp::OutputView<S>& xdot) const {
    xdot.segment(s_.nq(), s_.nq()) = u.segment(0, s_.nq());
    if (!s_.activation_dynamics) return;
    for (int k = 0; k < 2 * s_.na(); ++k)
      xdot[2 * s_.nq() + k] = biomech::activationRate<S>(activation_law_, u[s_.nq() + k], x[2 * s_.nq() + k]);
  }
  template <class S>
  ocp::Vector<S> accelerations(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u) const {
    return u.segment(0, s_.nq());
  }
  template <class S>
  S torque(const ocp::Vector<S>& x, const ocp::Vector<S>& u, const ocp::Vector<S>& q,
           const ocp::Vector<S>& qd, int k) const {
    const int i = s_.actuated[k];
    return biomech::mtgTorque<S>(s_.mtg[k], activation(x, u, k), activation(x, u, s_.na() + k), q[i], qd[i])
        .total;
  }
  /// The generators' active parts (what the effort and joint-power terms see).
  template <class S>
  S activeTorque(const ocp::Vector<S>& x, const ocp::Vector<S>& u, const ocp::Vector<S>& q,
                 const ocp::Vector<S>& qd, int k) const {
    const int i = s_.actuated[k];
    const auto t =
        biomech::mtgTorque<S>(s_.mtg[k], activation(x, u, k), activation(x, u, s_.na() + k), q[i], qd[i]);
    return t.active_positive + t.active_negative;
  }
  /// Activations squared (without activation dynamics) or excitations squared (with).
  template <class S, class Torques>
  S effort(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& u, const Torques& /*torques*/) const {
    S sum(0);
    for (int k = 0; k < s_.na(); ++k) {
      const S ap = u[s_.nq() + k], an = u[s_.nq() + s_.na() + k];
      sum += ap * ap + an * an;
    }
    return sum;
  }
  template <class S>
  S jerk(const ocp::Vector<S>& /*x*/, const ocp::Vector<S>& /*u*/) const {
    return S(0);
  }
  void guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const;
  /// Activations by generator name and the active/passive torque components.
  void prepareResult(GaitResult& r, int samples) const;
  void recordSample(int k, const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, GaitResult& r) const;
  const std::vector<biomech::MtgPair>& pairs() const { return s_.mtg; }

 private:
  /// Activation j of 2 na (positive generators first): a control, or a state with activation dynamics.
  template <class S>
  S activation(const ocp::Vector<S>& x, const ocp::Vector<S>& u, int j) const {
    return s_.activation_dynamics ? x[2 * s_.nq() + j] : u[s_.nq() + j];
  }
  ActuationSetup s_;
  biomech::ActivationDynamics activation_law_;
};

/// models/mtg/<name>.toml: an MTG or passive-limit parameter set.
std::string mtgFilePath(const std::string& name);

/// The MTG pairs of a configuration's actuated coordinates: the configured set first, then the whole-body
/// and generic sets for coordinates it lacks, PredSim's passive limit torques, and the patient's weakness
/// (without any passive torque when actuation.passive_torques is false).
std::vector<biomech::MtgPair> mtgPairsFor(const GaitConfig& config, const multibody::Model& model,
                                          const std::vector<int>& actuated, double body_mass);

}  // namespace crutchgait::gait
