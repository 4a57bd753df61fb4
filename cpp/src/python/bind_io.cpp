// Python view of the io layer: the one configuration validator (TOML in, normalized TOML out — Python
// reads that with tomllib), its schema, the result-folder naming rule, and a synthetic result writer for
// tests of the Python readers, plots and CLI without a solver.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "crutchgait/nlp/ipopt_solver.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/run/synthetic_result.hpp"

namespace py = pybind11;

namespace crutchgait::python {

namespace {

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

std::vector<std::string> availableLinearSolvers() {
  std::vector<std::string> out;
  for (const char* name : {"mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso"}) {
    try {
      nlp::checkLinearSolverAvailable(name);
      out.push_back(name);
    } catch (const UserError&) {
    }
  }
  return out;
}

}  // namespace

void bindIo(py::module_& m) {
  m.def(
      "parse_config",
      [](const std::string& text, const std::string& source) {
        return run::configToToml(run::parseConfigToml(text, source));
      },
      py::arg("text"), py::arg("source") = "<python>",
      "Validate configuration TOML; returns the complete configuration (every key) as TOML.");
  m.def(
      "read_config", [](const std::string& path) { return run::configToToml(run::readConfigFile(path)); },
      py::arg("path"), "Read and validate a configuration file; returns the complete configuration as TOML.");
  m.def("default_config_toml", [] { return run::configToToml(gait::GaitConfig{}); });
  m.def("config_schema", [] {
    py::list out;
    for (const run::ConfigKeyInfo& k : run::configSchema()) {
      py::dict d;
      d["path"] = k.path;
      d["type"] = k.type;
      d["default"] = k.default_value;
      d["expected"] = k.expected;
      d["doc"] = k.doc;
      out.append(d);
    }
    return out;
  });
  m.def("unique_result_folder", &run::uniqueResultFolder, py::arg("requested"), py::arg("overwrite") = false);
  m.attr("RESULT_FORMAT_VERSION") = run::kResultFormatVersion;
  m.attr("MODELS_DIR") = CRUTCHGAIT_MODELS_DIR;  // the source tree's models/ (a fallback for info)
  m.def("available_linear_solvers", &availableLinearSolvers,
        "Linear solvers this Ipopt can use here (MUMPS always; HSL/Pardiso when their libraries load).");
  m.def(
      "_write_synthetic_result",
      [](const std::string& dir, const std::string& dimension, bool mtg, bool success, int nodes) {
        run::SyntheticResultOptions options;
        options.dimension = dimension;
        options.mtg = mtg;
        options.success = success;
        options.nodes = nodes;
        const gait::GaitResult r = run::syntheticGaitResult(options);
        run::writeResultFolder(r, dir);
        return resultArrays(r);
      },
      py::arg("dir"), py::arg("dimension") = "2d", py::arg("mtg") = false, py::arg("success") = true,
      py::arg("nodes") = 41,
      "Write the result folder of a synthetic GaitResult (sine motion of a reference model, forces that "
      "carry "
      "it; run/synthetic_result.hpp) and return its arrays in SI units (for tests).");
}

}  // namespace crutchgait::python
