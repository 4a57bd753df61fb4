#include "crutchgait/testing/test_problems.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace crutchgait::testing {

using namespace ocp;
namespace {

using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd r(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) r[i++] = x;
  return r;
}

/// A linear guess between two state vectors over [0, tf] (states only; controls from bounds midpoints).
PhaseGuess linearGuess(const std::vector<std::string>& names, const VectorXd& a, const VectorXd& b, double tf,
                       int samples = 11) {
  PhaseGuess g;
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    g.time.push_back(s * tf);
    for (std::size_t i = 0; i < names.size(); ++i) g.columns[names[i]].push_back(a[i] + s * (b[i] - a[i]));
  }
  return g;
}

/// x' = v, v' = u on [0, 1] from (0, 0) to (1, 0); min 1/2 int u^2: u = 6 - 12 t, J = 6.
TestProblem minEnergy() {
  TestProblem t;
  t.name = "min_energy";
  t.description = "double integrator, rest to rest in unit time, minimum control energy";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime(Bounds::fixed(1.0));
  ph.addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(1));
  ph.addState("v", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
  ph.addControl("u", {-50, 50});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.guess.phases.push_back(linearGuess({"x", "v"}, vec({0, 0}), vec({1, 0}), 1.0));
  t.objective = 6.0;
  t.final_time = 1.0;
  t.states = [](double s) { return vec({3 * s * s - 2 * s * s * s, 6 * s - 6 * s * s}); };
  t.controls = [](double s) { return vec({6 - 12 * s}); };
  return t;
}

/// x' = u, x(0) = 1, x(T) free, min 1/2 int (x^2 + u^2), T = 2: x = cosh(T - t)/cosh T, J = tanh(T)/2.
TestProblem lqr(bool with_parameter) {
  const double T = 2.0, c = 1.0;
  TestProblem t;
  t.name = with_parameter ? "lqr_parameter" : "lqr";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime(Bounds::fixed(T));
  ph.addControl("u", {-10, 10});
  double x0 = 1.0;
  if (with_parameter) {
    // x(0) = 1 + p is free at the price c p^2 / 2: p* = -tanh T / (tanh T + c).
    t.description =
        "scalar LQR whose initial state 1 + p is bought by a Mayer term c p^2/2 (static parameter)";
    ph.addState("x", {-10, 10});
    t.problem.addParameter("p", {-5, 5});
    t.problem.addBoundaryConstraint("initial_state", Bounds::fixed(1.0),
                                    [](const auto& e) { return e.phase(0).x0[0] - e.p[0]; });
    t.problem.addMayer("parameter_cost", [c](const auto& e) { return 0.5 * c * e.p[0] * e.p[0]; });
    const double p = -std::tanh(T) / (std::tanh(T) + c);
    x0 = 1.0 + p;
    t.parameters["p"] = p;
    t.objective = 0.5 * std::tanh(T) * x0 * x0 + 0.5 * c * p * p;
  } else {
    t.description = "scalar LQR with free final state: smooth exponential solution";
    ph.addState("x", {-10, 10}, Bounds::fixed(1.0));
    t.objective = 0.5 * std::tanh(T);
  }
  ph.setDynamics([](const auto& in, auto& xdot) { xdot[0] = in.u[0]; });
  ph.addIntegral("state", [](const auto& in) { return 0.5 * in.x[0] * in.x[0]; });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.guess.phases.push_back(linearGuess({"x"}, vec({1}), vec({0}), T));
  t.final_time = T;
  t.states = [T, x0](double s) { return vec({x0 * std::cosh(T - s) / std::cosh(T)}); };
  t.controls = [T, x0](double s) { return vec({-x0 * std::sinh(T - s) / std::cosh(T)}); };
  return t;
}

/// Bryson–Denham: x' = v, v' = u, (0, 1) -> (0, -1) on [0, 1], x <= l = 1/9 as a path constraint,
/// min 1/2 int u^2: J = 4 / (9 l) = 4 with the constraint active on [3l, 1 - 3l].
TestProblem brysonDenham() {
  const double l = 1.0 / 9.0;
  TestProblem t;
  t.name = "bryson_denham";
  t.description = "Bryson-Denham: double integrator with an active state path constraint x <= 1/9";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime(Bounds::fixed(1.0));
  ph.addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
  ph.addState("v", {-10, 10}, Bounds::fixed(1), Bounds::fixed(-1));
  ph.addControl("u", {-50, 50});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  ph.addPathConstraint("x_max", {-kInfinity, l}, [](const auto& in) { return in.x[0]; });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.guess.phases.push_back(linearGuess({"x", "v"}, vec({0, 1}), vec({0, -1}), 1.0));
  t.objective = 4.0 / (9.0 * l);
  t.final_time = 1.0;
  t.states = [l](double s) {
    if (s <= 3 * l) {
      const double r = 1 - s / (3 * l);
      return vec({l * (1 - r * r * r), r * r});
    }
    if (s >= 1 - 3 * l) {
      const double r = 1 - (1 - s) / (3 * l);
      return vec({l * (1 - r * r * r), -r * r});
    }
    return vec({l, 0});
  };
  t.controls = [l](double s) {
    if (s <= 3 * l) return vec({-2.0 / (3 * l) * (1 - s / (3 * l))});
    if (s >= 1 - 3 * l) return vec({-2.0 / (3 * l) * (1 - (1 - s) / (3 * l))});
    return vec({0});
  };
  return t;
}

/// Brachistochrone from rest at the origin to (2, 1) (y downwards), g = 9.81, minimum time (free tf).
/// Solution: a cycloid x = R(phi - sin phi), y = R(1 - cos phi), phi = sqrt(g/R) t, theta = phi/2.
TestProblem brachistochrone() {
  const double g = 9.81, xf = 2.0, yf = 1.0;
  double phi = M_PI;  // solve (phi - sin phi) = (xf/yf)(1 - cos phi) by Newton
  for (int it = 0; it < 50; ++it) {
    const double f = phi - std::sin(phi) - xf / yf * (1 - std::cos(phi));
    const double df = 1 - std::cos(phi) - xf / yf * std::sin(phi);
    phi -= f / df;
  }
  const double R = yf / (1 - std::cos(phi));
  const double omega = std::sqrt(g / R);
  TestProblem t;
  t.name = "brachistochrone";
  t.description = "brachistochrone to (2, 1): free final time, nonlinear dynamics";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime({0.1, 10.0});
  ph.addState("x", {0, 10}, Bounds::fixed(0), Bounds::fixed(xf));
  ph.addState("y", {0, 10}, Bounds::fixed(0), Bounds::fixed(yf));
  ph.addState("v", {0, 20}, Bounds::fixed(0));
  ph.addControl("theta", {0, M_PI});
  ph.setDynamics([g](const auto& in, auto& xdot) {
    using std::cos;
    using std::sin;
    xdot[0] = in.x[2] * sin(in.u[0]);
    xdot[1] = in.x[2] * cos(in.u[0]);
    xdot[2] = g * cos(in.u[0]);
  });
  t.problem.addMayer("time", [](const auto& e) { return e.phase(0).tf; });
  t.guess.phases.push_back(
      linearGuess({"x", "y", "v"}, vec({0, 0, 0}), vec({xf, yf, std::sqrt(2 * g * yf)}), 1.0));
  t.guess.phases[0].columns["theta"] = std::vector<double>(t.guess.phases[0].time.size(), 1.0);
  t.final_time = phi / omega;
  t.objective = t.final_time;
  t.states = [R, omega, g](double s) {
    const double p = omega * s;
    return vec({R * (p - std::sin(p)), R * (1 - std::cos(p)), 2 * std::sqrt(g * R) * std::sin(p / 2)});
  };
  t.controls = [omega](double s) { return vec({omega * s / 2}); };
  return t;
}

/// Double integrator rest to rest whose control gain is per-node data: v' = (1 + s) u, min 1/2 int u^2.
/// Optimality gives a = (1 + t)^2 (c1 + c2 t) with c from int a = 0, int (1 - t) a = 1.
TestProblem dataGain() {
  TestProblem t;
  t.name = "data_gain";
  t.description = "double integrator with a time-varying control gain passed as per-node data";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime(Bounds::fixed(1.0));
  ph.addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(1));
  ph.addState("v", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
  ph.addControl("u", {-50, 50});
  ph.addData("gain");
  ph.setNodeData([](const NodeInfo& node) { return vec({1.0 + node.s}); });
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.data[0] * in.u[0];
  });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.guess.phases.push_back(linearGuess({"x", "v"}, vec({0, 0}), vec({1, 0}), 1.0));
  // Moments m_k = int_0^1 (1+t)^2 t^k dt = 1/(k+1) + 2/(k+2) + 1/(k+3).
  const auto m = [](int k) { return 1.0 / (k + 1) + 2.0 / (k + 2) + 1.0 / (k + 3); };
  // int a = c1 m0 + c2 m1 = 0;  int (1 - t) a = c1 (m0 - m1) + c2 (m1 - m2) = 1.
  Eigen::Matrix2d A;
  A << m(0), m(1), m(0) - m(1), m(1) - m(2);
  const Eigen::Vector2d c = A.inverse() * Eigen::Vector2d(0, 1);
  // J = 1/2 int a^2 / g^2 = 1/2 int (1+t)^2 (c1 + c2 t)^2.
  t.objective = 0.5 * (c[0] * c[0] * m(0) + 2 * c[0] * c[1] * m(1) + c[1] * c[1] * m(2));
  t.final_time = 1.0;
  // Antiderivatives of a = (1 + 2t + t^2)(c1 + c2 t) = sum_k a_k t^k.
  const double a0 = c[0], a1 = 2 * c[0] + c[1], a2 = c[0] + 2 * c[1], a3 = c[1];
  t.states = [=](double s) {
    const double v = a0 * s + a1 * s * s / 2 + a2 * std::pow(s, 3) / 3 + a3 * std::pow(s, 4) / 4;
    const double x =
        a0 * s * s / 2 + a1 * std::pow(s, 3) / 6 + a2 * std::pow(s, 4) / 12 + a3 * std::pow(s, 5) / 20;
    return vec({x, v});
  };
  t.controls = [c](double s) { return vec({(1 + s) * (c[0] + c[1] * s)}); };
  return t;
}

/// Double integrator rest to rest in unit time with the control forced to zero for s >= 1/2 by per-node
/// overrides — of a path constraint ("force") or of the control bounds. Equivalent to reaching x = 1 at
/// t = 1/2 at rest: J = 6 d^2 / T^3 = 48.
TestProblem swing(bool by_path) {
  TestProblem t;
  t.name = by_path ? "swing_path" : "swing_control";
  t.description = by_path ? "rest to rest, a path constraint on the control forced to zero in the second half"
                          : "rest to rest, the control bounds forced to zero in the second half";
  Phase& ph = t.problem.addPhase("main");
  ph.setFinalTime(Bounds::fixed(1.0));
  ph.addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(1));
  ph.addState("v", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
  ph.addControl("u", {-100, 100});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  if (by_path) {
    ph.addPathConstraint("force", {-100, 100}, [](const auto& in) { return in.u[0]; });
    ph.setNodeBounds([](const NodeInfo& node, NodeBounds& b) {
      if (!node.isFinal() && node.s >= 0.5 - 1e-12) b.path_lower[0] = b.path_upper[0] = 0.0;
    });
  } else {
    ph.setNodeBounds([](const NodeInfo& node, NodeBounds& b) {
      if (!node.isFinal() && node.s >= 0.5 - 1e-12) b.control_lower[0] = b.control_upper[0] = 0.0;
    });
  }
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.guess.phases.push_back(linearGuess({"x", "v"}, vec({0, 0}), vec({1, 0}), 1.0));
  t.objective = 48.0;
  t.final_time = 1.0;
  t.states = [](double s) {
    if (s >= 0.5) return vec({1, 0});
    const double r = 2 * s;
    return vec({3 * r * r - 2 * r * r * r, 2 * (6 * r - 6 * r * r)});
  };
  t.controls = [](double s) { return vec({s >= 0.5 ? 0.0 : 4 * (6 - 12 * 2 * s)}); };
  return t;
}

}  // namespace

std::vector<std::string> testProblemNames() {
  return {"min_energy",      "lqr",       "lqr_parameter", "bryson_denham",
          "brachistochrone", "data_gain", "swing_path",    "swing_control"};
}

TestProblem makeTestProblem(const std::string& name) {
  if (name == "min_energy") return minEnergy();
  if (name == "lqr") return lqr(false);
  if (name == "lqr_parameter") return lqr(true);
  if (name == "bryson_denham") return brysonDenham();
  if (name == "brachistochrone") return brachistochrone();
  if (name == "data_gain") return dataGain();
  if (name == "swing_path") return swing(true);
  if (name == "swing_control") return swing(false);
  std::string known;
  for (const auto& n : testProblemNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown test problem '" + name + "' (known: " + known + ")");
}

AnalyticError analyticError(const TestProblem& problem, const Eigen::VectorXd& state_time,
                            const Eigen::MatrixXd& states, const Eigen::VectorXd& control_time,
                            const Eigen::MatrixXd& controls, double objective, double final_time) {
  AnalyticError e;
  e.objective = std::fabs(objective - problem.objective);
  e.final_time = std::fabs(final_time - problem.final_time);
  for (int j = 0; j < state_time.size(); ++j)
    e.states =
        std::max(e.states, (states.row(j).transpose() - problem.states(state_time[j])).cwiseAbs().maxCoeff());
  for (int j = 1; j < control_time.size(); ++j)
    e.controls = std::max(
        e.controls, (controls.row(j).transpose() - problem.controls(control_time[j])).cwiseAbs().maxCoeff());
  return e;
}

}  // namespace crutchgait::testing
