#include "crutchgait/gait/replay.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "crutchgait/gait/physical_dynamics.hpp"
#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/transcription/lgr.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

fs::path requireFile(const fs::path& folder, const std::string& name) {
  const fs::path path = folder / name;
  if (!fs::is_regular_file(path))
    throw UserError(folder.string(), "", name, "a result folder holding " + name + " (written by a solve)");
  return path;
}

/// The control at time t of the whole cycle: the polynomial of the interval containing t.
struct ControlPolynomials {
  const nlp::PhaseSolution& phase;
  std::vector<transcription::LgrPoints> lgr;
  std::vector<int> first;
  explicit ControlPolynomials(const nlp::PhaseSolution& p) : phase(p) {
    for (int k = 0, f = 0; k < p.mesh.intervals(); f += p.mesh.degrees[k], ++k) {
      lgr.push_back(transcription::lgrPoints(p.mesh.degrees[k]));
      first.push_back(f);
    }
  }
  Eigen::VectorXd at(int k, double t) const {
    const double span = phase.tf - phase.t0;
    const double a = phase.t0 + span * phase.mesh.breaks[k], b = phase.t0 + span * phase.mesh.breaks[k + 1];
    return transcription::lagrangeInterpolate(lgr[k].points,
                                              phase.controls.middleRows(first[k], phase.mesh.degrees[k]),
                                              2.0 * (t - a) / (b - a) - 1.0)
        .transpose();
  }
};

/// The mesh a result.json records (results written before it did: none, the configured one applies).
std::optional<transcription::Mesh> resultMesh(const fs::path& result_json) {
  std::ifstream in(result_json);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded())
    throw UserError(result_json.string(), "", "", "a result.json written by a solve (it is not JSON)");
  if (!doc.contains("mesh") || doc["mesh"].is_null()) return std::nullopt;
  transcription::Mesh mesh;
  try {
    mesh.breaks = doc["mesh"].at("breaks").get<std::vector<double>>();
    mesh.degrees = doc["mesh"].at("degrees").get<std::vector<int>>();
    mesh.validate("result.json mesh");
  } catch (const std::exception& e) {
    throw UserError(result_json.string(), "mesh", "",
                    std::string("breaks and degrees of a mesh (") + e.what() + ")");
  }
  return mesh;
}

}  // namespace

SolvedCycle loadSolvedCycle(const std::string& folder_text) {
  const fs::path folder(folder_text);
  const gait::GaitConfig config = run::readConfigFile(requireFile(folder, "config.toml").string());
  const nlp::NlpIterate iterate = io::readNlpIterateFile(requireFile(folder, io::kNlpIterateFile).string());
  SolvedCycle c{buildGaitProblem(config, folder.string()), {}};
  if (std::optional<transcription::Mesh> mesh = resultMesh(requireFile(folder, "result.json")))
    c.problem->mesh = std::move(*mesh);  // a refined mesh is not the configured one
  transcription::TranscriptionOptions options;
  options.scaling = c.problem->scaling;
  transcription::Transcription tr(c.problem->ocp, {c.problem->mesh}, c.problem->guess, options);
  const nlp::WarmStart start = nlp::warmStartFrom(tr, iterate);
  if (start.mapped_variables != start.variables)
    throw UserError(folder.string(), "", io::kNlpIterateFile,
                    "the iterate of the folder's own configuration (" + start.describe() + ")");
  nlp::NlpSolution solution;
  solution.x = start.x;
  solution.g.resize(tr.constraintCount());
  tr.constraints(solution.x.data(), solution.g.data());
  solution.constraint_multipliers = Eigen::VectorXd::Zero(tr.constraintCount());
  solution.lower_bound_multipliers = solution.upper_bound_multipliers =
      Eigen::VectorXd::Zero(tr.variableCount());
  solution.status_text = "loaded from " + folder.string();
  c.result = nlp::collectResult(tr, solution);
  return c;
}

CycleReplay replayCycle(const GaitProblem& g, const nlp::OcpResult& result) {
  const nlp::PhaseSolution& phase = result.phases.at(0);
  const int nq = g.layout.nq, nodes = static_cast<int>(phase.time.size());
  CycleReplay r;
  r.time = phase.time;
  for (const auto& c : g.model->coordinates()) r.coordinates.push_back(c.name);
  r.q = r.qd = Eigen::MatrixXd::Constant(nodes, nq, kNaN);
  r.q_solution = phase.states.middleCols(g.layout.q, nq);
  r.intervals = meshErrors(g, result);

  const auto dynamics =
      physicalDynamics(g, phase.states.row(0).transpose(), phase.controls.row(0).transpose());
  const ControlPolynomials controls(phase);
  Eigen::VectorXd x = phase.states.row(0).transpose();
  r.q.row(0) = x.segment(g.layout.q, nq).transpose();
  r.qd.row(0) = x.segment(g.layout.qd, nq).transpose();
  numerics::OdeOptions options;
  for (int k = 0, node = 0; k < phase.mesh.intervals() && r.failure.empty();
       node += phase.mesh.degrees[k], ++k) {
    Eigen::VectorXd u;
    const numerics::OdeFunction f = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
      u = controls.at(k, t);
      dynamics(t, y, u, ydot);
    };
    std::vector<double> outputs;
    for (int j = 1; j <= phase.mesh.degrees[k]; ++j) outputs.push_back(phase.time[node + j]);
    numerics::OdeStatistics stats;
    const Eigen::MatrixXd y = numerics::integrate(f, phase.time[node], x, outputs, options, stats);
    r.integrator_steps += stats.steps;
    r.failure = stats.failure;
    for (int j = 1; j <= phase.mesh.degrees[k]; ++j) {
      r.q.row(node + j) = y.col(j - 1).segment(g.layout.q, nq).transpose();
      r.qd.row(node + j) = y.col(j - 1).segment(g.layout.qd, nq).transpose();
    }
    x = y.col(phase.mesh.degrees[k] - 1);
  }
  const Eigen::MatrixXd deviation = (r.q - r.q_solution).cwiseAbs();
  r.drift.resize(nq);
  r.departure_time = Eigen::VectorXd::Constant(nq, kNaN);
  for (int i = 0; i < nq; ++i) {
    const bool rotation = g.model->coordinates()[i].type == multibody::MotionType::Rotation;
    const double threshold = rotation ? M_PI / 180.0 : 0.01;
    r.drift[i] = 0.0;
    for (int j = 0; j < nodes; ++j) {
      const double d = deviation(j, i);  // NaN past a failure: the drift is that of the part integrated
      if (!std::isfinite(d)) continue;
      r.drift[i] = std::max(r.drift[i], d);
      if (d > threshold && std::isnan(r.departure_time[i])) r.departure_time[i] = r.time[j];
    }
  }
  return r;
}

}  // namespace crutchgait::gait
