// Python view of the crutch-gait layer: solve a validated configuration and write its result folder.
#include <pybind11/iostream.h>
#include <pybind11/stl.h>

#include <iostream>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "crutchgait/gait/actuation/weakness_groups.hpp"
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/gait_run.hpp"
#include "crutchgait/user_error.hpp"

namespace py = pybind11;

namespace crutchgait::python {

namespace {

/// Progress lines go to Python's sys.stdout (so notebooks show them) in whole lines.
class PythonLineStream : public std::stringbuf {
 public:
  int sync() override {
    const std::string text = str();
    str("");
    if (!text.empty()) {
      py::gil_scoped_acquire gil;
      py::module_::import("sys").attr("stdout").attr("write")(text);
      py::module_::import("sys").attr("stdout").attr("flush")();
    }
    return 0;
  }
};

py::dict solveConfig(const std::string& toml, const std::string& source, const std::string& base_dir,
                     const std::string& output, bool overwrite, bool progress, const std::string& stop_file) {
  const gait::GaitConfig config = run::parseConfigToml(toml, source);
  PythonLineStream buffer;
  std::ostream lines(&buffer);
  run::RunRequest request;
  request.config_file = source;
  request.base_dir = base_dir;
  request.output = output;
  request.output_key = "output";
  request.overwrite = overwrite;
  request.stop_file = stop_file;
  request.stop_file_key = "stop_file";
  request.progress = progress ? &lines : nullptr;
  run::RunOutcome outcome;
  {
    // Without the GIL, SIGINT and SIGTERM reach run::runGait's handlers: a clean "interrupted" run.
    py::gil_scoped_release release;
    outcome = run::runGait(config, request);
  }
  lines.flush();
  const gait::GaitResult& result = outcome.result;
  py::dict out;
  out["folder"] = outcome.folder;
  out["success"] = result.success();
  out["status"] = result.status();
  out["interrupted"] = outcome.interrupted;
  out["iterations"] = result.totalIterations();
  out["objective"] = result.ocp.objective;
  out["solve_time_s"] = result.totalSolveSeconds();
  return out;
}

/// (muscle group, generator) of every MTG generator of the model a configuration builds.
std::vector<std::pair<std::string, std::string>> weaknessNames(const std::string& toml,
                                                               const std::string& source,
                                                               const std::string& base_dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const gait::WeaknessGroup& g : gait::weaknessGroupsFor(run::parseConfigToml(toml, source), base_dir))
    out.emplace_back(g.name, g.generator);
  return out;
}

/// Every gait pattern: its name, description and, for an injured side, the swing windows of each contact.
py::list gaitPatterns(const std::string& injured_side) {
  const std::optional<gait::Side> side = gait::choiceNamed<gait::Side>(injured_side);
  if (!side) throw UserError("", "injured_side", "'" + injured_side + "'", "'right' or 'left'");
  py::list out;
  for (const gait::GaitPattern* p : gait::registeredPatterns()) {
    const gait::ContactSchedule schedule = p->schedule(*side);
    py::dict swing, bears;
    for (gait::Limb limb : gait::kLimbs) {
      const std::string contact = gait::limbName(limb);
      py::list windows;
      for (const gait::Window& w : schedule.swing(limb)) windows.append(py::make_tuple(w.start, w.end));
      swing[py::str(contact)] = windows;
      bears[py::str(contact)] = schedule.bearsWeight(limb);
    }
    py::dict d;
    d["name"] = p->name();
    d["description"] = p->description();
    d["swing"] = swing;
    d["bears_weight"] = bears;
    out.append(d);
  }
  return out;
}

}  // namespace

void bindGait(py::module_& m) {
  m.def("config_file_of", &run::configFileOf, py::arg("path"),
        "The configuration file a run's argument names: itself, or a result folder's (or its result.json's) "
        "config.toml (run::configFileOf).");
  m.def(
      "check_config",
      [](const std::string& toml, const std::string& source, const std::string& base_dir) {
        return run::checkRun(run::parseConfigToml(toml, source), source, base_dir);
      },
      py::arg("toml"), py::arg("source"), py::arg("base_dir"),
      "Validate a configuration and everything a solve of it reads and uses, without solving "
      "(run::checkRun); the warnings a solve would print before it starts.");
  m.def("gait_patterns", &gaitPatterns, py::arg("injured_side") = "right",
        "Every gait pattern with its contact schedule (swing windows per contact, fractions of the cycle).");
  m.def("weakness_names", &weaknessNames, py::arg("toml"), py::arg("source"), py::arg("base_dir"),
        "(muscle group, generator) of every MTG generator of the configuration's model: the names "
        "[actuation.weakness] accepts.");
  m.def("solve_config", &solveConfig, py::arg("toml"), py::arg("source"), py::arg("base_dir"),
        py::arg("output"), py::arg("overwrite"), py::arg("progress"), py::arg("stop_file") = "",
        "Validate, claim the result folder, solve and write it, for a configuration given as TOML text "
        "(run::runGait).");
}

}  // namespace crutchgait::python
