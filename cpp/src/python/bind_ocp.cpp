// Python bindings of the optimal-control engine: LGR data, the built-in analytic test problems, solves with
// results as numpy arrays, and the derivative checker.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <iostream>

#include "bindings.hpp"
#include "crutchgait/nlp/derivative_check.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/ocp/test_problems.hpp"
#include "crutchgait/transcription/lgr.hpp"

namespace py = pybind11;

namespace crutchgait::python {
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

py::dict columns(const std::vector<std::string>& names, const Eigen::MatrixXd& m) {
  py::dict d;
  for (std::size_t i = 0; i < names.size(); ++i)
    d[py::str(names[i])] = Eigen::VectorXd(m.col(static_cast<int>(i)));
  return d;
}

py::dict history(const nlp::NlpSolution& s) {
  const std::size_t n = s.history.size();
  Eigen::VectorXd obj(n), pr(n), du(n), mu(n), d(n), rg(n), adu(n), apr(n);
  Eigen::VectorXi iter(n), ls(n), resto(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& h = s.history[k];
    iter[k] = h.iteration, obj[k] = h.objective, pr[k] = h.primal_infeasibility, du[k] = h.dual_infeasibility;
    mu[k] = h.barrier_parameter, d[k] = h.step_norm, rg[k] = h.regularization, adu[k] = h.dual_step;
    apr[k] = h.primal_step, ls[k] = h.line_search_trials, resto[k] = h.restoration;
  }
  py::dict out;
  out["iteration"] = iter, out["objective"] = obj, out["primal_infeasibility"] = pr;
  out["dual_infeasibility"] = du, out["barrier_parameter"] = mu, out["step_norm"] = d;
  out["regularization"] = rg, out["dual_step"] = adu, out["primal_step"] = apr;
  out["line_search_trials"] = ls, out["restoration"] = resto;
  return out;
}

}  // namespace

void bindOcp(py::module_& m) {
  py::module_ ocp = m.def_submodule("ocp", "Generic optimal control engine (LGR collocation + Ipopt)");

  ocp.def(
      "lgr",
      [](int degree) {
        const auto l = transcription::lgrPoints(degree);
        py::dict d;
        d["points"] = l.points, d["support"] = l.support, d["weights"] = l.weights;
        d["differentiation"] = l.differentiation, d["integration"] = l.integration;
        return d;
      },
      py::arg("degree"), "LGR points, weights, differentiation (N x N+1) and integration (N x N) matrices.");

  ocp.def(
      "test_problems",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& n : ocp::testProblemNames())
          out.emplace_back(n, ocp::makeTestProblem(n).description);
        return out;
      },
      "Names and descriptions of the built-in problems with analytic solutions.");

  py::class_<nlp::PhaseSolution>(ocp, "PhaseSolution")
      .def_readonly("name", &nlp::PhaseSolution::name)
      .def_readonly("t0", &nlp::PhaseSolution::t0)
      .def_readonly("tf", &nlp::PhaseSolution::tf)
      .def_readonly("time", &nlp::PhaseSolution::time)
      .def_readonly("control_time", &nlp::PhaseSolution::control_time)
      .def_readonly("state_matrix", &nlp::PhaseSolution::states)
      .def_readonly("control_matrix", &nlp::PhaseSolution::controls)
      .def_readonly("state_names", &nlp::PhaseSolution::state_names)
      .def_readonly("control_names", &nlp::PhaseSolution::control_names)
      .def_property_readonly("states",
                             [](const nlp::PhaseSolution& p) { return columns(p.state_names, p.states); })
      .def_property_readonly("controls",
                             [](const nlp::PhaseSolution& p) { return columns(p.control_names, p.controls); })
      .def_property_readonly("path",
                             [](const nlp::PhaseSolution& p) { return columns(p.path_names, p.path); })
      .def("state_at", &nlp::PhaseSolution::stateAt, py::arg("t"))
      .def("control_at", &nlp::PhaseSolution::controlAt, py::arg("t"));

  py::class_<nlp::OcpResult>(ocp, "OcpResult", py::dynamic_attr())
      .def_readonly("status", &nlp::OcpResult::status_text)
      .def_readonly("success", &nlp::OcpResult::success)
      .def_readonly("objective", &nlp::OcpResult::objective)
      .def_readonly("iterations", &nlp::OcpResult::iterations)
      .def_readonly("phases", &nlp::OcpResult::phases)
      .def_readonly("parameters", &nlp::OcpResult::parameters)
      .def_readonly("max_violation", &nlp::OcpResult::max_violation)
      .def_readonly("warnings", &nlp::OcpResult::warnings)
      .def_readonly("variables", &nlp::OcpResult::variables)
      .def_readonly("constraints", &nlp::OcpResult::constraints)
      .def_property_readonly("objective_terms",
                             [](const nlp::OcpResult& r) {
                               py::dict d;
                               for (const auto& t : r.objective_terms) d[py::str(t.name)] = t.value;
                               return d;
                             })
      .def_property_readonly("worst_violations",
                             [](const nlp::OcpResult& r) {
                               py::list l;
                               for (const auto& v : r.worst_violations)
                                 l.append(py::dict(py::arg("name") = v.name, py::arg("value") = v.value,
                                                   py::arg("lower") = v.lower, py::arg("upper") = v.upper,
                                                   py::arg("violation") = v.violation));
                               return l;
                             })
      .def_property_readonly("history", [](const nlp::OcpResult& r) { return history(r.nlp); })
      .def_property_readonly("timing",
                             [](const nlp::OcpResult& r) {
                               const auto& t = r.nlp.timing;
                               return py::dict(py::arg("total") = t.total,
                                               py::arg("nlp_evaluation") = t.nlp_evaluation,
                                               py::arg("solver") = t.solver);
                             })
      .def_property_readonly("linear_solver", [](const nlp::OcpResult& r) { return r.nlp.linear_solver; })
      .def_property_readonly("stop_reason", [](const nlp::OcpResult& r) { return r.nlp.stop_reason; })
      .def_property_readonly("x", [](const nlp::OcpResult& r) { return r.nlp.x; })
      .def_property_readonly("scaling",
                             [](const nlp::OcpResult& r) {
                               py::dict v, c;
                               for (const auto& e : r.scaling.variables) v[py::str(e.name)] = e.magnitude;
                               for (const auto& e : r.scaling.constraints) c[py::str(e.name)] = e.magnitude;
                               return py::dict(py::arg("mode") = r.scaling.mode, py::arg("variables") = v,
                                               py::arg("constraints") = c);
                             })
      .def("summary", &nlp::OcpResult::summary);

  ocp.def(
      "solve_test_problem",
      [](const std::string& name, int intervals, int degree, const std::string& form,
         const std::string& scaling, const py::dict& ipopt_options, bool progress,
         const std::string& stop_file) {
        const auto t = ocp::makeTestProblem(name);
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
        const auto e =
            ocp::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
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
      "Solve a built-in test problem on a uniform mesh; the result carries `analytic` errors.");

  ocp.def(
      "transcribe_test_problem",
      [](const std::string& name, int intervals, int degree, const std::string& scaling) {
        const auto t = ocp::makeTestProblem(name);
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

  ocp.def(
      "check_test_problem_derivatives",
      [](const std::string& name, int intervals, int degree) {
        const auto t = ocp::makeTestProblem(name);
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

}  // namespace crutchgait::python
