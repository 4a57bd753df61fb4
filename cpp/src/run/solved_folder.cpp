#include "crutchgait/run/solved_folder.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::run {

namespace fs = std::filesystem;

namespace {

fs::path requireFile(const fs::path& folder, const std::string& name) {
  const fs::path path = folder / name;
  if (!fs::is_regular_file(path))
    throw UserError(folder.string(), "", name, "a result folder holding " + name + " (written by a solve)");
  return path;
}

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
  SolvedCycle c{gait::buildGaitProblem(config, folder.string()), {}};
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

gait::GaitPhysics gaitPhysicsOfFolder(const std::string& folder) {
  const fs::path config = requireFile(folder, "config.toml");
  return gait::GaitPhysics(gait::buildGaitProblem(readConfigFile(config.string()), folder));
}

}  // namespace crutchgait::run
