// Python view of the crutch-gait layer: solve a validated configuration and write its result folder.
#include <pybind11/iostream.h>
#include <pybind11/stl.h>

#include <iostream>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "crutchgait/gait/actuation/weakness_groups.hpp"
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/result_folder.hpp"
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
                     const std::string& output, bool overwrite, bool progress) {
  const gait::GaitConfig config = run::parseConfigToml(toml, source);
  const std::string folder = run::uniqueResultFolder(output.empty() ? config.output.folder : output,
                                                     overwrite || config.output.overwrite);
  PythonLineStream buffer;
  std::ostream lines(&buffer);
  gait::GaitSolveOptions options;
  options.base_dir = base_dir;
  options.progress = progress ? &lines : nullptr;
  gait::GaitResult result;
  {
    py::gil_scoped_release release;  // Ctrl-C reaches the solver's own SIGINT handler: a clean "interrupted"
    result = gait::solveGait(config, options);
    run::writeResultFolder(result, folder);
  }
  lines.flush();
  py::dict out;
  out["folder"] = folder;
  out["success"] = result.success();
  out["status"] = result.status();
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
  m.def("gait_patterns", &gaitPatterns, py::arg("injured_side") = "right",
        "Every gait pattern with its contact schedule (swing windows per contact, fractions of the cycle).");
  m.def("weakness_names", &weaknessNames, py::arg("toml"), py::arg("source"), py::arg("base_dir"),
        "(muscle group, generator) of every MTG generator of the configuration's model: the names "
        "[actuation.weakness] accepts.");
  m.def("solve_config", &solveConfig, py::arg("toml"), py::arg("source"), py::arg("base_dir"),
        py::arg("output"), py::arg("overwrite"), py::arg("progress"),
        "Validate, solve and write the result folder of a configuration given as TOML text.");
}

}  // namespace crutchgait::python
