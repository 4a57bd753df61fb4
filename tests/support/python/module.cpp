// The Python module crutchgait_test_support: the test fixtures for the Python tests and benchmarks (random
// models, the analytic optimal control problems, a synthetic result folder). Built with the tests only and
// never installed. Its results are crutchgait._core's own types (a Model, an OcpResult), so it imports that
// module first.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <iostream>

#include "crutchgait/io/model_file.hpp"
#include "crutchgait/nlp/derivative_check.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/testing/random_model.hpp"
#include "crutchgait/testing/synthetic_result.hpp"
#include "crutchgait/testing/test_problems.hpp"

namespace py = pybind11;

namespace crutchgait::testing {
namespace {

/// Python option values → typed Ipopt options (bool → "yes"/"no").
nlp::IpoptOptions ipoptOptions(const py::dict& options) {
  nlp::IpoptOptions out;
  for (const auto& [key, value] : options) {
    const std::string name = py::cast<std::string>(key);
    if (py::isinstance<py::bool_>(value))
      out.set(name, py::cast<bool>(value) ? "yes" : "no");
    else if (py::isinstance<py::int_>(value))
      out.set(name, py::cast<int>(value));
    else if (py::isinstance<py::float_>(value))
      out.set(name, py::cast<double>(value));
    else if (py::isinstance<py::str>(value))
      out.set(name, py::cast<std::string>(value));
    else
      throw py::type_error("Ipopt option '" + name + "': expected str, int, float or bool");
  }
  return out;
}

transcription::CollocationForm formOf(const std::string& form) {
  if (form == "differentiation") return transcription::CollocationForm::Differentiation;
  if (form == "integration") return transcription::CollocationForm::Integration;
  throw py::value_error("form '" + form + "': expected 'differentiation' or 'integration'");
}

transcription::ScalingMode scalingOf(const std::string& s) {
  if (s == "bounds") return transcription::ScalingMode::Bounds;
  if (s == "guess") return transcription::ScalingMode::Guess;
  if (s == "none") return transcription::ScalingMode::None;
  throw py::value_error("scaling '" + s + "': expected 'bounds', 'guess' or 'none'");
}

py::dict seriesDict(const gait::TimeSeries& s) {
  py::dict d;
  for (size_t c = 0; c < s.names.size(); ++c)
    d[py::str(s.names[c])] = Eigen::VectorXd(s.values.col(static_cast<Eigen::Index>(c)));
  return d;
}

/// The trajectories of a GaitResult by name, as the Python Result exposes them (SI units).
py::dict resultArrays(const gait::GaitResult& r) {
  py::dict d;
  d["time"] = r.time;
  d["coordinates"] = seriesDict(r.coordinates);
  d["speeds"] = seriesDict(r.speeds);
  d["accelerations"] = seriesDict(r.accelerations);
  d["torques_id"] = seriesDict(r.joint_torques_id);
  d["torques_actuator"] = seriesDict(r.joint_torques_actuator);
  d["residuals"] = seriesDict(r.residuals);
  d["activations"] = seriesDict(r.activations);
  d["mtg_components"] = seriesDict(r.mtg_components);
  py::dict grf;
  for (const gait::ContactTrajectory& c : r.contacts) {
    py::dict one;
    one["force"] = Eigen::MatrixXd(c.force);
    one["point"] = Eigen::MatrixXd(c.point);
    one["torque"] = Eigen::MatrixXd(c.torque);
    grf[py::str(c.name)] = one;
  }
  d["grf"] = grf;
  d["body_weight_n"] = r.body_weight_n;
  d["system_weight_n"] = r.system_weight_n;
  d["objective"] = r.ocp.objective;
  return d;
}

void bindRandomModel(py::module_& m) {
  m.def(
      "random_model",
      [](unsigned seed, int bodies) {
        const multibody::ModelSpec spec = randomModelSpec(seed, bodies);
        return py::module_::import("crutchgait._core")
            .attr("model_from_toml")(io::modelToToml(spec), spec.name);
      },
      py::arg("seed"), py::arg("bodies"),
      "A reproducible random kinematic tree as a crutchgait Model (through its model file text, which reads "
      "back exactly).");
}

void bindTestProblems(py::module_& m) {
  m.def(
      "test_problems",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& n : testProblemNames()) out.emplace_back(n, makeTestProblem(n).description);
        return out;
      },
      "Names and descriptions of the optimal control problems with analytic solutions.");

  m.def(
      "solve_test_problem",
      [](const std::string& name, int intervals, int degree, const std::string& form,
         const std::string& scaling, const py::dict& ipopt_options, bool progress,
         const std::string& stop_file) {
        const auto t = makeTestProblem(name);
        nlp::OcpSolveOptions options;
        options.transcription.form = formOf(form);
        options.transcription.scaling.mode = scalingOf(scaling);
        options.solver.ipopt = ipoptOptions(ipopt_options);
        options.solver.progress = progress ? &std::cout : nullptr;
        options.solver.stop_file = stop_file;
        nlp::OcpResult r;
        {
          py::gil_scoped_release release;
          r = nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
        }
        const auto& ph = r.phases[0];
        const auto e = analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
        py::object result = py::cast(std::move(r));
        result.attr("analytic") =
            py::dict(py::arg("objective") = t.objective, py::arg("final_time") = t.final_time,
                     py::arg("objective_error") = e.objective, py::arg("final_time_error") = e.final_time,
                     py::arg("state_error") = e.states, py::arg("control_error") = e.controls);
        return result;
      },
      py::arg("name"), py::arg("intervals") = 10, py::arg("degree") = 3, py::arg("form") = "differentiation",
      py::arg("scaling") = "bounds", py::arg("ipopt_options") = py::dict(), py::arg("progress") = false,
      py::arg("stop_file") = "",
      "Solve a test problem on a uniform mesh; the result (a crutchgait._core.ocp.OcpResult) carries "
      "`analytic` errors.");

  m.def(
      "transcribe_test_problem",
      [](const std::string& name, int intervals, int degree, const std::string& scaling) {
        const auto t = makeTestProblem(name);
        transcription::TranscriptionOptions options;
        options.scaling.mode = scalingOf(scaling);
        transcription::Transcription tr(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess,
                                        options);
        std::vector<std::string> vnames, cnames;
        for (int i = 0; i < tr.variableCount(); ++i) vnames.push_back(tr.variableName(i));
        for (int i = 0; i < tr.constraintCount(); ++i) cnames.push_back(tr.constraintName(i));
        return py::dict(py::arg("x0") = tr.initialPoint(), py::arg("x_lower") = tr.variableLower(),
                        py::arg("x_upper") = tr.variableUpper(), py::arg("g_lower") = tr.constraintLower(),
                        py::arg("g_upper") = tr.constraintUpper(), py::arg("variable_names") = vnames,
                        py::arg("constraint_names") = cnames, py::arg("node_fractions") = tr.nodeFractions(0),
                        py::arg("jacobian_nonzeros") = tr.jacobianRows().size(),
                        py::arg("hessian_nonzeros") = tr.hessianRows().size());
      },
      py::arg("name"), py::arg("intervals") = 10, py::arg("degree") = 3, py::arg("scaling") = "bounds",
      "The NLP of a test problem: start point, bounds and names (to rebuild it elsewhere, e.g. in CasADi).");

  m.def(
      "check_test_problem_derivatives",
      [](const std::string& name, int intervals, int degree) {
        const auto t = makeTestProblem(name);
        transcription::Transcription tr(t.problem, {transcription::Mesh::uniform(intervals, degree)},
                                        t.guess);
        const auto rep = nlp::checkDerivatives(tr);
        return py::dict(py::arg("passed") = rep.passed(), py::arg("gradient_error") = rep.gradient_error,
                        py::arg("jacobian_error") = rep.jacobian_error,
                        py::arg("hessian_error") = rep.hessian_error,
                        py::arg("checked_entries") = rep.checked_entries, py::arg("report") = rep.format());
      },
      py::arg("name"), py::arg("intervals") = 3, py::arg("degree") = 3,
      "Finite-difference check of the exact derivatives of a test problem at its guess.");
}

void bindSyntheticResult(py::module_& m) {
  m.def(
      "write_synthetic_result",
      [](const std::string& dir, const std::string& dimension, bool mtg, bool success, int nodes) {
        SyntheticResultOptions options;
        options.dimension = dimension;
        options.mtg = mtg;
        options.success = success;
        options.nodes = nodes;
        const gait::GaitResult r = syntheticGaitResult(options);
        run::writeResultFolder(r, dir);
        return resultArrays(r);
      },
      py::arg("dir"), py::arg("dimension") = "2d", py::arg("mtg") = false, py::arg("success") = true,
      py::arg("nodes") = 41,
      "Write the result folder of a synthetic GaitResult (sine motion of a reference model, forces that "
      "carry "
      "it; crutchgait/testing/synthetic_result.hpp) and return its arrays in SI units.");
}

}  // namespace
}  // namespace crutchgait::testing

PYBIND11_MODULE(crutchgait_test_support, m) {
  m.doc() = "crutchgait test fixtures (built with the tests, not installed)";
  py::module_::import("crutchgait._core");  // registers the result types returned here
  crutchgait::testing::bindRandomModel(m);
  crutchgait::testing::bindTestProblems(m);
  crutchgait::testing::bindSyntheticResult(m);
}
