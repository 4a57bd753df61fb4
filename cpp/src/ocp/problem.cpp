#include "crutchgait/ocp/problem.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace crutchgait::ocp {
namespace {

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void checkBounds(const std::string& what, Bounds b) {
  if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper || b.lower == kInfinity ||
      b.upper == -kInfinity)
    throw ProblemError(what + ": bounds [" + str(b.lower) + ", " + str(b.upper) +
                       "] are invalid (expected lower <= upper, not NaN)");
}

template <class T>
int findByName(const std::vector<T>& items, const std::string& name, const std::string& kind,
               const std::string& owner) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const auto& item : items) known += (known.empty() ? "" : ", ") + item.name;
  throw ProblemError(owner + ": no " + kind + " named '" + name + "' (known: " + known + ")");
}

}  // namespace

void Phase::checkNewName(const std::string& kind, const std::string& name) const {
  if (name.empty()) throw ProblemError("phase '" + name_ + "': empty " + kind + " name");
  const auto clash = [&](const auto& list) {
    return std::any_of(list.begin(), list.end(), [&](const auto& v) { return v.name == name; });
  };
  if (clash(states_) || clash(controls_) || clash(path_) || clash(integrals_) ||
      std::find(data_names_.begin(), data_names_.end(), name) != data_names_.end())
    throw ProblemError("phase '" + name_ + "': " + kind + " name '" + name + "' is already used");
}

int Phase::addState(const std::string& name, Bounds path, std::optional<Bounds> initial,
                    std::optional<Bounds> final) {
  checkNewName("state", name);
  checkBounds("state '" + name + "' path", path);
  if (initial) checkBounds("state '" + name + "' initial", *initial);
  if (final) checkBounds("state '" + name + "' final", *final);
  states_.push_back({name, path, initial, final});
  return static_cast<int>(states_.size()) - 1;
}

int Phase::addControl(const std::string& name, Bounds path, std::optional<Bounds> initial,
                      std::optional<Bounds> final) {
  checkNewName("control", name);
  checkBounds("control '" + name + "' path", path);
  if (initial) checkBounds("control '" + name + "' initial", *initial);
  if (final) checkBounds("control '" + name + "' final", *final);
  controls_.push_back({name, path, initial, final});
  return static_cast<int>(controls_.size()) - 1;
}

int Phase::addData(const std::string& name) {
  checkNewName("data", name);
  data_names_.push_back(name);
  return static_cast<int>(data_names_.size()) - 1;
}

int Phase::declarePathConstraint(const std::string& name, Bounds bounds) {
  checkNewName("path constraint", name);
  checkBounds("path constraint '" + name + "'", bounds);
  path_.push_back({name, bounds});
  return static_cast<int>(path_.size()) - 1;
}

int Phase::declareIntegral(const std::string& name, double weight) {
  checkNewName("integral", name);
  if (!std::isfinite(weight))
    throw ProblemError("integral '" + name + "': weight " + str(weight) + " is not finite");
  integrals_.push_back({name, weight});
  return static_cast<int>(integrals_.size()) - 1;
}

int Phase::stateIndex(const std::string& name) const {
  return findByName(states_, name, "state", "phase '" + name_ + "'");
}
int Phase::controlIndex(const std::string& name) const {
  return findByName(controls_, name, "control", "phase '" + name_ + "'");
}
int Phase::pathConstraintIndex(const std::string& name) const {
  return findByName(path_, name, "path constraint", "phase '" + name_ + "'");
}
int Phase::integralIndex(const std::string& name) const {
  return findByName(integrals_, name, "integral", "phase '" + name_ + "'");
}

void Phase::validate() const {
  const std::string who = "phase '" + name_ + "'";
  if (states_.empty()) throw ProblemError(who + ": has no states (expected at least one)");
  if (!dynamics_set_)
    throw ProblemError(who + ": no dynamics (call setDynamics or addNodeFunction(f, true))");
  checkBounds(who + " initial time", initial_time_);
  checkBounds(who + " final time", final_time_);
  if (final_time_.upper <= initial_time_.lower)
    throw ProblemError(who + ": final time upper bound " + str(final_time_.upper) +
                       " must exceed the initial time lower bound " + str(initial_time_.lower));
  if (!data_names_.empty() && !node_data_)
    throw ProblemError(who + ": declares " + std::to_string(data_names_.size()) +
                       " node data entries but no setNodeData function");
}

Phase& Problem::addPhase(const std::string& name) {
  for (const auto& p : phases_)
    if (p.name() == name) throw ProblemError("phase name '" + name + "' is already used");
  phases_.emplace_back(name);
  return phases_.back();
}

const Phase& Problem::phase(int i) const {
  if (i < 0 || i >= phaseCount())
    throw ProblemError("phase index " + std::to_string(i) + " out of range (have " +
                       std::to_string(phaseCount()) + ")");
  return phases_[i];
}
Phase& Problem::phase(int i) {
  return const_cast<Phase&>(static_cast<const Problem&>(*this).phase(i));
}

int Problem::addParameter(const std::string& name, Bounds bounds) {
  if (name.empty()) throw ProblemError("empty parameter name");
  for (const auto& p : parameters_)
    if (p.name == name) throw ProblemError("parameter name '" + name + "' is already used");
  checkBounds("parameter '" + name + "'", bounds);
  parameters_.push_back({name, bounds});
  return static_cast<int>(parameters_.size()) - 1;
}

int Problem::parameterIndex(const std::string& name) const {
  return findByName(parameters_, name, "parameter", "problem");
}

int Problem::declareBoundaryConstraint(const std::string& name, Bounds bounds) {
  if (name.empty()) throw ProblemError("empty boundary constraint name");
  for (const auto& c : boundary_)
    if (c.name == name) throw ProblemError("boundary constraint name '" + name + "' is already used");
  checkBounds("boundary constraint '" + name + "'", bounds);
  boundary_.push_back({name, bounds});
  return static_cast<int>(boundary_.size()) - 1;
}

int Problem::declareMayer(const std::string& name, double weight) {
  if (name.empty()) throw ProblemError("empty Mayer term name");
  for (const auto& c : mayer_)
    if (c.name == name) throw ProblemError("Mayer term name '" + name + "' is already used");
  if (!std::isfinite(weight))
    throw ProblemError("Mayer term '" + name + "': weight " + str(weight) + " is not finite");
  mayer_.push_back({name, weight});
  return static_cast<int>(mayer_.size()) - 1;
}

void Problem::addLinkage(int from, int to, std::vector<std::string> states, bool time) {
  const Phase& a = phase(from);
  const Phase& b = phase(to);
  if (states.empty())
    for (const auto& s : a.states()) states.push_back(s.name);
  const std::string prefix = "link(" + a.name() + "->" + b.name() + ")";
  for (const auto& name : states) {
    const int ia = a.stateIndex(name), ib = b.stateIndex(name);
    addBoundaryConstraint(prefix + "." + name, Bounds::fixed(0.0), [from, to, ia, ib](const auto& e) {
      return e.phase(to).x0[ib] - e.phase(from).xf[ia];
    });
  }
  if (time)
    addBoundaryConstraint(prefix + ".t", Bounds::fixed(0.0),
                          [from, to](const auto& e) { return e.phase(to).t0 - e.phase(from).tf; });
}

void Problem::validate() const {
  if (phases_.empty()) throw ProblemError("problem has no phases (expected at least one)");
  for (const auto& p : phases_) p.validate();
}

}  // namespace crutchgait::ocp
