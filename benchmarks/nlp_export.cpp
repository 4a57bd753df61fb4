// Writes the transcribed NLP of a crutch-gait configuration, exactly as crutchgait-solve hands it to Ipopt,
// as one JSON file that another modelling tool can rebuild it from (benchmarks/bench_casadi_gait.py does,
// in CasADi): node functions as CppAD JSON AD graphs, their variable and data maps, the linear assembly of
// constraints and objective, bounds, start point, scaling and Ipopt options; plus objective and
// constraint values at the start point, to check the rebuilt problem.
// Usage: crutchgait-nlp-export CONFIG.toml OUT.json
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/transcription/transcription.hpp"

using namespace crutchgait;
using Json = nlohmann::json;

namespace {

Json triplets(const transcription::NlpStructure::Triplets& t) {
  return {{"rows", t.rows}, {"cols", t.cols}, {"values", t.values}};
}

std::vector<double> values(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

Json ipoptOptions(const gait::GaitConfig& config) {
  Json o = Json::object();
  const nlp::IpoptOptions ipopt = gait::ipoptOptionsFor(config);
  for (const auto& [k, v] : ipopt.strings()) o[k] = v;
  for (const auto& [k, v] : ipopt.integers()) o[k] = v;
  for (const auto& [k, v] : ipopt.numbers()) o[k] = v;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: crutchgait-nlp-export CONFIG.toml OUT.json\n";
    return 2;
  }
  const gait::GaitConfig config = run::readConfigFile(argv[1]);
  const auto problem = gait::buildGaitProblem(config, ".");
  transcription::TranscriptionOptions options;
  options.scaling = problem->scaling;
  transcription::Transcription nlp(problem->ocp, {problem->mesh}, problem->guess, options);
  const transcription::NlpStructure st = nlp.structure();
  Json out;
  out["variables"] = st.variables;
  out["constraints"] = st.constraints;
  out["phases"] = Json::array();
  for (const auto& p : st.phases)
    out["phases"].push_back({{"graph", Json::parse(p.function->recording().to_json())},
                             {"inputs", p.inputs},
                             {"outputs", p.outputs},
                             {"nodes", p.nodes},
                             {"dynamics", p.dynamics},
                             {"z_index", p.z_index},
                             {"dynamic", p.dynamic},
                             {"linear_y", triplets(p.linear_y)},
                             {"objective_y", p.objective_y}});
  out["linear_x"] = triplets(st.linear_x);
  out["endpoint"] = st.endpoint ? Json::parse(st.endpoint->recording().to_json()) : Json();
  out["endpoint_index"] = st.endpoint_index;
  out["linear_endpoint"] = triplets(st.linear_endpoint);
  out["objective_endpoint"] = st.objective_endpoint;
  out["x_lower"] = values(nlp.variableLower());
  out["x_upper"] = values(nlp.variableUpper());
  out["g_lower"] = values(nlp.constraintLower());
  out["g_upper"] = values(nlp.constraintUpper());
  out["x0"] = values(nlp.initialPoint());
  out["x_scaling"] = values(nlp.variableScaling());
  out["g_scaling"] = values(nlp.constraintScaling());
  out["objective_scaling"] = nlp.objectiveScaling();
  Eigen::VectorXd g0(nlp.constraintCount());
  nlp.constraints(nlp.initialPoint().data(), g0.data());
  out["objective_at_x0"] = nlp.objective(nlp.initialPoint().data());
  out["constraints_at_x0"] = values(g0);
  out["ipopt_options"] = ipoptOptions(config);
  std::ofstream(argv[2]) << out.dump();
  std::cout << "wrote " << argv[2] << ": " << st.variables << " variables, " << st.constraints
            << " constraints\n";
  return 0;
}
