// A generic multi-phase optimal control problem. Per-node functions (dynamics, path constraints,
// integrands) and endpoint functions (boundary constraints, Mayer terms) are written once as templates on
// the scalar type (a generic lambda or a functor with a templated call operator); the transcription
// instantiates them with crutchgait::ADScalar and records each once on a CppAD tape.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/ocp/output_view.hpp"
#include "crutchgait/ocp/problem_error.hpp"

namespace crutchgait::ocp {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Bounds {
  double lower = -kInfinity;
  double upper = kInfinity;
  static Bounds fixed(double value) { return {value, value}; }
  static Bounds free() { return {}; }
};

/// A state or control: bounds along the whole path, and (optionally different) at the initial and final time.
/// Initial/final bounds replace the path bounds at the first/last node. Controls live at the collocation
/// points only, so a control's final bounds apply at the last collocation point (just before the final time).
struct VariableSpec {
  std::string name;
  Bounds path;
  std::optional<Bounds> initial;
  std::optional<Bounds> final;
  Bounds initialBounds() const { return initial.value_or(path); }
  Bounds finalBounds() const { return final.value_or(path); }
};

struct ConstraintSpec {
  std::string name;
  Bounds bounds;
};

struct ObjectiveTermSpec {
  std::string name;
  double weight = 1.0;
};

/// What a per-node function sees. `t` is the node time, t = t0 + s (tf - t0) with s in [0, 1] the node's
/// normalized time; `data` is the node's constant data (a CppAD dynamic parameter on the tape).
template <class S>
struct NodeInput {
  Vector<S> x, u, p, data;
  S t, t0, tf;
};

/// What per-node functions write: the state derivatives, the path constraints and the integrands, in the
/// order they were declared, through bounds-checked views. Unwritten entries are detected when the tape is
/// recorded.
template <class S>
struct NodeOutput {
  OutputView<S> dynamics, path, integrands;
};

template <class S>
struct PhaseEndpoint {
  S t0, tf;
  Vector<S> x0, xf;
};

/// What an endpoint function sees: the initial/final times and states of every phase, and the parameters.
template <class S>
struct EndpointInput {
  std::vector<PhaseEndpoint<S>> phases;
  Vector<S> p;
  const PhaseEndpoint<S>& phase(std::size_t i) const { return phases.at(i); }
};

template <class S>
struct EndpointOutput {
  OutputView<S> constraints, mayer;
};

/// Where a node sits; passed to the node-data and node-bounds callbacks (they are re-run for every mesh).
struct NodeInfo {
  int phase = 0;
  int node = 0;      ///< 0..collocation_points (the last state node is the final time)
  int interval = 0;  ///< mesh interval of the node (the final node belongs to the last interval)
  int collocation_points = 0;
  double s = 0.0;  ///< normalized phase time in [0, 1]
  bool isInitial() const { return node == 0; }
  bool isFinal() const { return node == collocation_points; }
};

/// Bounds at one node, prefilled from the phase definition; a node-bounds callback may change them.
/// Controls and path constraints do not exist at the final node (their vectors are empty there).
struct NodeBounds {
  Eigen::VectorXd state_lower, state_upper, control_lower, control_upper, path_lower, path_upper;
};

using NodeFunctionAD = std::function<void(const NodeInput<ADScalar>&, NodeOutput<ADScalar>&)>;
using EndpointFunctionAD = std::function<void(const EndpointInput<ADScalar>&, EndpointOutput<ADScalar>&)>;

/// A node or endpoint function with what it is called in errors ("path constraint 'c'").
template <class F>
struct NamedFunction {
  std::string name;
  F function;
};
using NamedNodeFunction = NamedFunction<NodeFunctionAD>;
using NamedEndpointFunction = NamedFunction<EndpointFunctionAD>;
using NodeDataFunction = std::function<Eigen::VectorXd(const NodeInfo&)>;
using NodeBoundsFunction = std::function<void(const NodeInfo&, NodeBounds&)>;

class Phase {
 public:
  explicit Phase(std::string name) : name_(std::move(name)) {}

  int addState(const std::string& name, Bounds path, std::optional<Bounds> initial = {},
               std::optional<Bounds> final = {});
  int addControl(const std::string& name, Bounds path, std::optional<Bounds> initial = {},
                 std::optional<Bounds> final = {});
  /// Declares one entry of the per-node constant data vector (see setNodeData).
  int addData(const std::string& name);
  /// Time bounds (equal bounds: fixed). Unset, t0 is fixed at 0 and tf at 1 — the transcription warns
  /// about an unset final time, since a free-time problem left at tf = 1 solves without a word.
  void setInitialTime(Bounds bounds) { initial_time_ = bounds; }
  void setFinalTime(Bounds bounds) {
    final_time_ = bounds;
    final_time_stated_ = true;
  }

  /// Declares a path constraint / integrand slot to be written by a general node function.
  int declarePathConstraint(const std::string& name, Bounds bounds);
  int declareIntegral(const std::string& name, double weight = 1.0);

  /// xdot = f(in): `f(const NodeInput<S>&, OutputView<S>& xdot)` (write it `auto& xdot`), xdot sized to
  /// the states.
  template <class F>
  void setDynamics(F f) {
    dynamics_set_ = true;
    node_functions_.push_back(
        {"dynamics (setDynamics)",
         [f](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) { f(in, out.dynamics); }});
  }

  /// Implicit dynamics: adds one control "der(<state>)" per state declared so far (the state derivatives,
  /// with `derivative_bounds`), the explicit dynamics xdot = der(x), and the residual path constraints
  /// `f(const NodeInput<S>&, const Vector<S>& xdot, OutputView<S>& residual) = 0`, named `residual_names`.
  template <class F>
  void setImplicitDynamics(const std::vector<std::string>& residual_names, F f,
                           Bounds derivative_bounds = {}) {
    const int nx = static_cast<int>(states_.size());
    if (nx == 0) throw ProblemError("phase '" + name_ + "': declare the states before setImplicitDynamics");
    if (residual_names.empty())
      throw ProblemError("phase '" + name_ + "': implicit dynamics without residuals");
    const int first_control = static_cast<int>(controls_.size());
    for (int i = 0; i < nx; ++i) addControl("der(" + states_[i].name + ")", derivative_bounds);
    const int first_path = declarePathConstraint(residual_names[0], Bounds::fixed(0.0));
    for (std::size_t i = 1; i < residual_names.size(); ++i)
      declarePathConstraint(residual_names[i], Bounds::fixed(0.0));
    const int count = static_cast<int>(residual_names.size());
    dynamics_set_ = true;
    node_functions_.push_back(
        {"implicit dynamics (setImplicitDynamics)",
         [f, nx, first_control, first_path, count](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) {
           const Vector<ADScalar> xdot = in.u.segment(first_control, nx);
           out.dynamics = xdot;
           OutputView<ADScalar> residual = out.path.segment(first_path, count);
           f(in, xdot, residual);
         }});
  }

  /// One path constraint `lower <= f(in) <= upper`, f returning the scalar.
  template <class F>
  void addPathConstraint(const std::string& name, Bounds bounds, F f) {
    const int index = declarePathConstraint(name, bounds);
    node_functions_.push_back(
        {"path constraint '" + name + "'",
         [f, index](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) { out.path[index] = f(in); }});
  }

  /// A group of path constraints computed together: `f(const NodeInput<S>&, OutputView<S>& c)`.
  template <class F>
  void addPathConstraints(const std::vector<std::string>& names, const std::vector<Bounds>& bounds, F f) {
    if (names.size() != bounds.size())
      throw ProblemError("phase '" + name_ + "': " + std::to_string(names.size()) +
                         " path constraint names but " + std::to_string(bounds.size()) + " bounds");
    if (names.empty()) throw ProblemError("phase '" + name_ + "': empty path constraint group");
    const int first = declarePathConstraint(names[0], bounds[0]);
    for (std::size_t i = 1; i < names.size(); ++i) declarePathConstraint(names[i], bounds[i]);
    const int count = static_cast<int>(names.size());
    node_functions_.push_back({"path constraints '" + names.front() + "'..'" + names.back() + "'",
                               [f, first, count](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) {
                                 OutputView<ADScalar> c = out.path.segment(first, count);
                                 f(in, c);
                               }});
  }

  /// An integral (Lagrange) objective term: weight * integral of f(in) dt.
  template <class F>
  void addIntegral(const std::string& name, F f, double weight = 1.0) {
    const int index = declareIntegral(name, weight);
    node_functions_.push_back(
        {"integral '" + name + "'", [f, index](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) {
           out.integrands[index] = f(in);
         }});
  }

  /// A general node function writing any declared slots at once (e.g. one inverse-dynamics call feeding
  /// several path constraints): `f(const NodeInput<S>&, NodeOutput<S>&)`. Counts as dynamics if it writes
  /// them.
  template <class F>
  void addNodeFunction(F f, bool writes_dynamics = false) {
    dynamics_set_ = dynamics_set_ || writes_dynamics;
    node_functions_.push_back(
        {"node function " + std::to_string(node_functions_.size()) + " (addNodeFunction)",
         [f](const NodeInput<ADScalar>& in, NodeOutput<ADScalar>& out) { f(in, out); }});
  }

  /// Per-node constant data (size = number of addData entries), evaluated for every node of every mesh.
  void setNodeData(NodeDataFunction f) { node_data_ = std::move(f); }
  /// Per-node bound overrides of states, controls and path constraints.
  void setNodeBounds(NodeBoundsFunction f) { node_bounds_ = std::move(f); }

  const std::string& name() const { return name_; }
  const std::vector<VariableSpec>& states() const { return states_; }
  const std::vector<VariableSpec>& controls() const { return controls_; }
  const std::vector<std::string>& dataNames() const { return data_names_; }
  const std::vector<ConstraintSpec>& pathConstraints() const { return path_; }
  const std::vector<ObjectiveTermSpec>& integrals() const { return integrals_; }
  Bounds initialTime() const { return initial_time_; }
  Bounds finalTime() const { return final_time_; }
  bool finalTimeStated() const { return final_time_stated_; }
  /// In the order they were added (counted from 0 in their names).
  const std::vector<NamedNodeFunction>& nodeFunctions() const { return node_functions_; }
  const NodeDataFunction& nodeData() const { return node_data_; }
  const NodeBoundsFunction& nodeBounds() const { return node_bounds_; }
  bool hasDynamics() const { return dynamics_set_; }
  int stateIndex(const std::string& name) const;
  int controlIndex(const std::string& name) const;
  int pathConstraintIndex(const std::string& name) const;
  int integralIndex(const std::string& name) const;
  /// Throws ProblemError for an inconsistent phase.
  void validate() const;

  static ADScalar nan() { return ADScalar(std::numeric_limits<double>::quiet_NaN()); }

 private:
  void checkNewName(const std::string& kind, const std::string& name) const;

  std::string name_;
  std::vector<VariableSpec> states_, controls_;
  std::vector<std::string> data_names_;
  std::vector<ConstraintSpec> path_;
  std::vector<ObjectiveTermSpec> integrals_;
  Bounds initial_time_ = Bounds::fixed(0.0);
  Bounds final_time_ = Bounds::fixed(1.0);
  bool final_time_stated_ = false;
  std::vector<NamedNodeFunction> node_functions_;
  NodeDataFunction node_data_;
  NodeBoundsFunction node_bounds_;
  bool dynamics_set_ = false;
};

/// Phases, static parameters (shared by all phases) and the endpoint functions: boundary constraints
/// (including linkages between phases) and Mayer objective terms.
class Problem {
 public:
  /// Phase references stay valid when more phases are added.
  Phase& addPhase(const std::string& name);
  int addParameter(const std::string& name, Bounds bounds);

  template <class F>
  void addBoundaryConstraint(const std::string& name, Bounds bounds, F f) {
    const int index = declareBoundaryConstraint(name, bounds);
    endpoint_functions_.push_back(
        {"boundary constraint '" + name + "'",
         [f, index](const EndpointInput<ADScalar>& in, EndpointOutput<ADScalar>& out) {
           out.constraints[index] = f(in);
         }});
  }
  template <class F>
  void addBoundaryConstraints(const std::vector<std::string>& names, const std::vector<Bounds>& bounds, F f) {
    if (names.size() != bounds.size() || names.empty())
      throw ProblemError("boundary constraint group: " + std::to_string(names.size()) + " names and " +
                         std::to_string(bounds.size()) + " bounds (expected equal, non-zero)");
    const int first = declareBoundaryConstraint(names[0], bounds[0]);
    for (std::size_t i = 1; i < names.size(); ++i) declareBoundaryConstraint(names[i], bounds[i]);
    const int count = static_cast<int>(names.size());
    endpoint_functions_.push_back(
        {"boundary constraints '" + names.front() + "'..'" + names.back() + "'",
         [f, first, count](const EndpointInput<ADScalar>& in, EndpointOutput<ADScalar>& out) {
           OutputView<ADScalar> c = out.constraints.segment(first, count);
           f(in, c);
         }});
  }
  /// An endpoint (Mayer) objective term: weight * f(endpoints).
  template <class F>
  void addMayer(const std::string& name, F f, double weight = 1.0) {
    const int index = declareMayer(name, weight);
    endpoint_functions_.push_back({"Mayer term '" + name + "'",
                                   [f, index](const EndpointInput<ADScalar>& in,
                                              EndpointOutput<ADScalar>& out) { out.mayer[index] = f(in); }});
  }
  /// Continuity from the end of phase `from` to the start of phase `to`: the named states (all states of
  /// `from`, matched by name in `to`, when empty) and, if `time`, tf(from) = t0(to).
  void addLinkage(int from, int to, std::vector<std::string> states = {}, bool time = true);

  int declareBoundaryConstraint(const std::string& name, Bounds bounds);
  int declareMayer(const std::string& name, double weight = 1.0);

  int phaseCount() const { return static_cast<int>(phases_.size()); }
  const Phase& phase(int i) const;
  Phase& phase(int i);
  const std::vector<ConstraintSpec>& parameters() const { return parameters_; }
  const std::vector<ConstraintSpec>& boundaryConstraints() const { return boundary_; }
  const std::vector<ObjectiveTermSpec>& mayerTerms() const { return mayer_; }
  const std::vector<NamedEndpointFunction>& endpointFunctions() const { return endpoint_functions_; }
  int parameterIndex(const std::string& name) const;
  void validate() const;

 private:
  std::deque<Phase> phases_;
  std::vector<ConstraintSpec> parameters_;  // name + bounds
  std::vector<ConstraintSpec> boundary_;
  std::vector<ObjectiveTermSpec> mayer_;
  std::vector<NamedEndpointFunction> endpoint_functions_;
};

}  // namespace crutchgait::ocp
