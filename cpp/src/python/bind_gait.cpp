// Python view of the crutch-gait layer: solve a validated configuration and write its result folder.
#include <pybind11/eigen.h>
#include <pybind11/iostream.h>
#include <pybind11/stl.h>

#include <iostream>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "crutchgait/gait/actuation/weakness_groups.hpp"
#include "crutchgait/gait/gait_physics.hpp"
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/replay.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/config_overrides.hpp"
#include "crutchgait/run/gait_run.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/run/run_summary.hpp"
#include "crutchgait/run/solved_folder.hpp"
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
                     const std::string& output, bool overwrite, bool progress, const std::string& stop_file,
                     int progress_every) {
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
  request.progress_every = progress_every;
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

/// The intervals with result.json's fields (NaN as None, as there).
py::object intervalErrorList(const std::vector<nlp::IntervalError>& errors) {
  return py::module_::import("json").attr("loads")(run::intervalErrorsJson(errors));
}

/// The forward simulation of a result folder's solution (gait::replayCycle) as plain Python values.
py::dict replayFolder(const std::string& folder) {
  gait::CycleReplay r;
  {
    py::gil_scoped_release release;
    const run::SolvedCycle cycle = run::loadSolvedCycle(folder);
    r = gait::replayCycle(*cycle.problem, cycle.result);
  }
  py::dict drift, departure;
  for (size_t i = 0; i < r.coordinates.size(); ++i) {
    drift[py::str(r.coordinates[i])] = r.drift[static_cast<int>(i)];
    departure[py::str(r.coordinates[i])] = r.departure_time[static_cast<int>(i)];
  }
  py::dict out;
  out["time"] = r.time;
  out["coordinates"] = r.coordinates;
  out["q"] = r.q;
  out["qd"] = r.qd;
  out["q_solution"] = r.q_solution;
  out["drift"] = drift;
  out["departure_time_s"] = departure;
  out["intervals"] = intervalErrorList(r.intervals);
  out["integrator_steps"] = r.integrator_steps;
  out["failure"] = r.failure;
  return out;
}

void bindGaitPhysics(py::module_& m) {
  py::class_<gait::GaitPhysics>(
      m, "GaitPhysics",
      "The physics of a gait problem at any state: the contact laws' forces and the "
      "state derivative with forward dynamics under them (gait::GaitPhysics).")
      .def_static("of_folder", &run::gaitPhysicsOfFolder, py::arg("folder"),
                  "The problem of a result folder's config.toml.")
      .def_static(
          "of_config",
          [](const std::string& toml, const std::string& source, const std::string& base_dir) {
            return gait::GaitPhysics(gait::buildGaitProblem(run::parseConfigToml(toml, source), base_dir));
          },
          py::arg("toml"), py::arg("source"), py::arg("base_dir"),
          "The problem of a configuration (TOML text).")
      .def_property_readonly("state_names", &gait::GaitPhysics::stateNames)
      .def_property_readonly("control_names", &gait::GaitPhysics::controlNames)
      .def_property_readonly("contact_names", &gait::GaitPhysics::contactNames)
      .def("state_derivative", &gait::GaitPhysics::stateDerivative, py::arg("x"), py::arg("u"),
           "x' = f(x, u): q'' from the forward dynamics with the contact laws, the other states as declared.")
      .def("contact_forces", &gait::GaitPhysics::contactForces, py::arg("q"), py::arg("qd"),
           "Per contact (rows, in contact_names order) the laws' resultant force [N] in ground axes.");
}

}  // namespace

void bindGait(py::module_& m) {
  bindGaitPhysics(m);
  m.def("replay", &replayFolder, py::arg("folder"),
        "Forward simulation of a result folder's solution with the model's contact laws: interval by "
        "interval (the mesh error) and over the whole cycle from the initial state (the drift) "
        "(gait::replayCycle).");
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
        py::arg("progress_every") = 10,
        "Validate, claim the result folder, solve and write it, for a configuration given as TOML text "
        "(run::runGait); a progress line every `progress_every` iterations.");
  m.def(
      "run_summary", [](const std::string& folder) { return run::runSummary(folder); }, py::arg("folder"),
      "The summary both CLIs print when a run ends, from the folder's result.json (run::runSummary).");
  m.def("config_with_overrides", &run::withOverrides, py::arg("toml"), py::arg("assignments"),
        py::arg("source"),
        "The TOML text with each 'key=value' (--set) set, each checked as a configuration key "
        "(run::withOverrides).");
}

}  // namespace crutchgait::python
