// Python bindings of the optimal-control engine: LGR data and the results of solves as numpy arrays (the
// analytic test problems that produce them from Python are in the test-support module).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/transcription/lgr.hpp"

namespace py = pybind11;

namespace crutchgait::python {
namespace {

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
}

}  // namespace crutchgait::python
