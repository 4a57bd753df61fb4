// Python view of the run layer: the one configuration validator (TOML in, normalized TOML out — Python
// reads that with tomllib), its schema and the result-folder naming rule.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "crutchgait/nlp/ipopt_solver.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/result_folder.hpp"

namespace py = pybind11;

namespace crutchgait::python {

namespace {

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
  m.attr("RESULT_FORMAT_VERSION") = run::kResultFormatVersion;
  m.attr("MODELS_DIR") = CRUTCHGAIT_MODELS_DIR;  // the source tree's models/ (a fallback for info)
  m.def("available_linear_solvers", &availableLinearSolvers,
        "Linear solvers this Ipopt can use here (MUMPS always; HSL/Pardiso when their libraries load).");
  m.def("ipopt_version", &nlp::ipoptVersion, "The version of the Ipopt the engine is built with.");
}

}  // namespace crutchgait::python
