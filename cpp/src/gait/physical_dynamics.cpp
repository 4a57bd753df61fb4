#include "crutchgait/gait/physical_dynamics.hpp"

#include <Eigen/Cholesky>
#include <memory>

#include "crutchgait/multibody/mass_matrix.hpp"
#include "crutchgait/transcription/value_tape.hpp"

namespace crutchgait::gait {

namespace {

/// tau_ID(q, q', 0) minus the applied generalized forces, per coordinate: M(q) q'' + this = 0.
VectorAD unbalancedForces(const GaitProblem& g, const ocp::NodeInput<AD>& in, NodeContext& node) {
  const VectorAD zero = VectorAD::Zero(g.layout.nq);
  evaluateNode(g, in, node, {&zero, true});
  VectorAD r = node.tau_id;
  for (size_t j = 0; j < g.root.size(); ++j) r[g.root[j]] -= in.u[g.layout.residual + static_cast<int>(j)];
  for (size_t k = 0; k < g.actuated.size(); ++k) r[g.actuated[k]] -= node.joint_torque[static_cast<int>(k)];
  return r;
}

/// The state derivatives of the problem's own dynamics (integrators of the controls), as declared.
VectorAD declaredDerivatives(const GaitProblem& g, const ocp::NodeInput<AD>& in) {
  const ocp::Phase& phase = g.ocp.phase(0);
  ocp::NodeOutput<AD> out;
  out.dynamics = VectorAD::Constant(g.layout.states, ocp::Phase::nan());
  out.path = VectorAD::Constant(static_cast<int>(phase.pathConstraints().size()), ocp::Phase::nan());
  out.integrands = VectorAD::Constant(static_cast<int>(phase.integrals().size()), ocp::Phase::nan());
  for (const ocp::NodeFunctionAD& f : phase.nodeFunctions()) f(in, out);
  return out.dynamics;  // the tape keeps only what these depend on
}

}  // namespace

nlp::StateDerivative physicalDynamics(const GaitProblem& g, const Eigen::VectorXd& x0,
                                      const Eigen::VectorXd& u0) {
  const int nx = g.layout.states, nu = g.layout.controls;
  const auto record = [&g, nx, nu](const VectorAD& z, VectorAD& xdot) {
    ocp::NodeInput<AD> in;
    in.x = z.head(nx);
    in.u = z.tail(nu);
    in.t = AD(0.0);
    in.t0 = AD(0.0);
    in.tf = AD(g.duration);
    xdot = declaredDerivatives(g, in);
    NodeContext node;
    const VectorAD r = unbalancedForces(g, in, node);
    const multibody::MatrixX<AD>& mass = multibody::massMatrix<AD>(*g.model, *node.data, node.q);
    xdot.segment(g.layout.qd, g.layout.nq) = -mass.llt().solve(r);
  };
  Eigen::VectorXd z(nx + nu);
  z << x0, u0;
  auto tape = std::make_shared<transcription::ValueTape>(record, z);
  return [tape, nx, nu](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot) {
    Eigen::VectorXd input(nx + nu);
    input << x, u;
    tape->evaluate(input, xdot);
  };
}

nlp::IntervalErrorOptions meshErrorOptions(const GaitProblem& g) {
  nlp::IntervalErrorOptions options;
  for (int i = 0; i < 2 * g.layout.nq; ++i) options.states.push_back(g.layout.q + i);
  return options;
}

std::vector<nlp::IntervalError> meshErrors(const GaitProblem& g, const nlp::OcpResult& result) {
  const nlp::PhaseSolution& phase = result.phases.at(0);
  const auto dynamics =
      physicalDynamics(g, phase.states.row(0).transpose(), phase.controls.row(0).transpose());
  return nlp::intervalErrors(phase, dynamics, meshErrorOptions(g));
}

}  // namespace crutchgait::gait
