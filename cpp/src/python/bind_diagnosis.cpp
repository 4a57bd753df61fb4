// Python view of the diagnosis of a result folder or configuration (run/diagnosis.hpp): the report both
// command-line programs print, and its figures.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "crutchgait/run/diagnosis.hpp"

namespace py = pybind11;

namespace crutchgait::python {
namespace {

py::list dependentRows(const nlp::ActiveSetDiagnosis& a) {
  py::list rows;
  for (const nlp::DependentRow& r : a.dependent) {
    py::list terms;
    for (const nlp::CombinationTerm& t : r.terms) terms.append(py::make_tuple(t.name, t.coefficient));
    rows.append(py::dict(py::arg("name") = r.name, py::arg("kind") = nlp::activeKindName(r.kind),
                         py::arg("multiplier") = r.multiplier, py::arg("terms") = terms,
                         py::arg("terms_total") = r.terms_total, py::arg("norm") = r.norm,
                         py::arg("residual") = r.residual));
  }
  return rows;
}

py::dict activeBounds(const nlp::ActiveSetDiagnosis& a) {
  py::dict bounds;
  for (const nlp::ActiveBoundGroup& b : a.bounds)
    bounds[py::str(b.name)] =
        py::dict(py::arg("lower") = b.lower, py::arg("upper") = b.upper, py::arg("fixed") = b.fixed);
  return bounds;
}

py::dict diagnose(const std::string& path, bool derivatives) {
  run::DiagnoseOptions options;
  options.derivatives = derivatives;
  run::Diagnosis d;
  {
    py::gil_scoped_release release;
    d = run::diagnose(path, options);
  }
  const nlp::ActiveSetDiagnosis& a = d.active_set;
  py::list violations;
  for (const nlp::Violation& v : d.violations.worst)
    violations.append(py::dict(py::arg("name") = v.name, py::arg("value") = v.value,
                               py::arg("lower") = v.lower, py::arg("upper") = v.upper,
                               py::arg("violation") = v.violation));
  py::dict out;
  out["text"] = d.format();
  out["point"] = d.point;
  out["objective"] = d.objective;
  out["max_violation"] = d.violations.max_violation;
  out["worst_violations"] = violations;
  out["variables"] = a.variables;
  out["active_rows"] = a.active_rows;
  out["rank"] = a.rank;
  out["degrees_of_freedom"] = a.degrees_of_freedom;
  out["dependent_count"] = a.dependent_count;
  out["dependent"] = dependentRows(a);
  out["active_bounds"] = activeBounds(a);
  out["derivatives_passed"] = d.derivatives ? py::object(py::bool_(d.derivatives->passed())) : py::none();
  return out;
}

}  // namespace

void bindDiagnosis(py::module_& m) {
  m.def("diagnose", &diagnose, py::arg("path"), py::arg("derivatives") = false,
        "Diagnose a result folder (at its final iterate) or a configuration file (at its initial guess): "
        "worst violations, rank of the active constraints, dependent rows and active bounds by name, and "
        "with derivatives=True the derivative check. 'text' is the report the command lines print.");
}

}  // namespace crutchgait::python
