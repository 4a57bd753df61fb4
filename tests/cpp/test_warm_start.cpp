// Warm starts of OCP solves from a previous iterate (nlp/warm_start.hpp): the same problem restarts at its
// optimum only with the multipliers, they map by name and node time, the dual start is checked, and the
// iterate file of the result folder reads back the very same doubles.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/testing/test_problems.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait;
namespace fs = std::filesystem;

namespace {

/// Options with an objective magnitude and variable magnitudes away from 1, so that multipliers in Ipopt's
/// scaled space differ from the NLP's own by factors of 10 and more.
nlp::OcpSolveOptions scaledOptions() {
  nlp::OcpSolveOptions o;
  o.solver.ipopt.set("tol", 1e-8);
  o.solver.ipopt.set("mu_strategy", "adaptive");
  o.transcription.scaling.objective_magnitude = 10.0;
  o.transcription.scaling.variable_magnitudes = {{"x", 0.1}, {"theta", 20.0}};
  return o;
}

nlp::OcpResult solve(const testing::TestProblem& t, int intervals, const nlp::OcpSolveOptions& o) {
  return nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, 4)}, t.guess, o);
}

std::string text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// The brachistochrone: nonlinear dynamics, so the Hessian of the Lagrangian depends on the multipliers and a
// start with the primal optimum alone is not a Newton step away from the optimum.
TEST_CASE("the same problem restarted with its multipliers stops at once; without them it does not") {
  const auto t = testing::makeTestProblem("brachistochrone");
  const nlp::OcpResult cold = solve(t, 10, scaledOptions());
  REQUIRE(cold.status_text == "optimal");
  REQUIRE(cold.iterations > 5);

  {  // The multipliers Ipopt returns are in the NLP's own units: grad f + J' lambda - z_L + z_U = 0 unscaled.
    transcription::Transcription tr(t.problem, {transcription::Mesh::uniform(10, 4)}, t.guess,
                                    scaledOptions().transcription);
    const nlp::NlpIterate& it = cold.iterate;
    Eigen::VectorXd stationarity(tr.variableCount()), jacobian(tr.jacobianRows().size());
    tr.objectiveGradient(it.x.data(), stationarity.data());
    tr.jacobianValues(it.x.data(), jacobian.data());
    for (std::size_t k = 0; k < tr.jacobianRows().size(); ++k)
      stationarity[tr.jacobianCols()[k]] += jacobian[k] * it.constraint_multipliers[tr.jacobianRows()[k]];
    stationarity += it.upper_bound_multipliers - it.lower_bound_multipliers;
    double worst = 0.0;  // over the free variables (Ipopt takes fixed ones out, giving them no multiplier)
    for (int i = 0; i < tr.variableCount(); ++i)
      if (tr.variableLower()[i] < tr.variableUpper()[i]) worst = std::max(worst, std::fabs(stationarity[i]));
    CHECK(worst < 1e-6);
  }

  nlp::OcpSolveOptions warm_options = scaledOptions();
  warm_options.warm_start = cold.iterate;
  const nlp::OcpResult warm = solve(t, 10, warm_options);
  INFO(warm.summary());
  CHECK(warm.warm_start.find("with its multipliers") != std::string::npos);
  CHECK(warm.status_text == "optimal");
  CHECK(warm.iterations <= 2);
  CHECK(warm.objective == doctest::Approx(cold.objective).epsilon(1e-8));

  nlp::OcpSolveOptions primal_options = scaledOptions();
  primal_options.solver.initial_point = cold.nlp.x;
  const nlp::OcpResult primal = solve(t, 10, primal_options);
  CHECK(primal.status_text == "optimal");
  CHECK(primal.iterations > 2 * std::max(warm.iterations, 1));
  CHECK(primal.objective == doctest::Approx(cold.objective).epsilon(1e-6));
  // Get_starting_point takes them in the same units: multipliers off by the objective magnitude (what a
  // start in the scaled space would be) restart slower.
  for (double factor : {10.0, 0.1}) {
    CAPTURE(factor);
    nlp::OcpSolveOptions off = scaledOptions();
    off.warm_start = cold.iterate;
    off.warm_start->constraint_multipliers *= factor;
    off.warm_start->lower_bound_multipliers *= factor;
    off.warm_start->upper_bound_multipliers *= factor;
    CHECK(solve(t, 10, off).iterations > warm.iterations);
  }
}

TEST_CASE("an iterate maps by name and node time: completely on the same mesh, else t0/tf and parameters") {
  const auto t = testing::makeTestProblem("lqr_parameter");
  const nlp::OcpResult r = solve(t, 8, {});
  REQUIRE(r.success);
  const nlp::NlpIterate& it = r.iterate;
  CHECK(it.variableCount() == r.variables);
  CHECK(it.constraintCount() == r.constraints);
  CHECK(it.variable_names[0] == "t0[0]");
  CHECK(std::isnan(it.variable_times[0]));
  CHECK(it.variable_names[2] == "x[0, 0]");
  CHECK(it.variable_times[2] == 0.0);
  CHECK(it.variable_names.back() == "p");
  CHECK(it.constraint_names[0] == "defect(x)[0, 0]");

  {
    transcription::Transcription same(t.problem, {transcription::Mesh::uniform(8, 4)}, t.guess);
    const nlp::WarmStart w = nlp::warmStartFrom(same, it);
    CHECK(w.mapped_variables == r.variables);
    CHECK(w.mapped_constraints == r.constraints);
    REQUIRE(w.dual);
    CHECK(w.x == r.nlp.x);
    CHECK(w.dual->constraint_multipliers == r.nlp.constraint_multipliers);
  }
  {  // Another mesh: node j > 0 lies elsewhere, so only t0, tf, the parameter, the boundary constraint and
     // the entries of node 0 (s = 0 on every mesh: x, u and the defect there) map.
    transcription::Transcription other(t.problem, {transcription::Mesh::uniform(6, 4)}, t.guess);
    const nlp::WarmStart w = nlp::warmStartFrom(other, it);
    CHECK(w.mapped_variables == 5);
    CHECK(w.mapped_constraints == 2);
    CHECK_FALSE(w.dual);
    CHECK(w.x[other.parameterVariable(0)] == r.parameters.at("p"));
    CHECK(w.x[other.stateVariable(0, 3, 0)] == other.initialPoint()[other.stateVariable(0, 3, 0)]);
    CHECK(w.describe().find("primal only") != std::string::npos);
  }
}

TEST_CASE("a dual start of the wrong size or with a negative bound multiplier is refused, naming it") {
  const auto t = testing::makeTestProblem("min_energy");
  transcription::Transcription tr(t.problem, {transcription::Mesh::uniform(4, 3)}, t.guess);
  const int n = tr.variableCount(), m = tr.constraintCount();
  nlp::SolverOptions o;
  o.dual_start =
      nlp::DualStart{Eigen::VectorXd::Zero(m + 1), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  CHECK_THROWS_WITH_AS(nlp::solveNlp(tr, o),
                       ("dual start: constraint multipliers has " + std::to_string(m + 1) +
                        " entries, expected " + std::to_string(m) + " (one per constraint of the NLP)")
                           .c_str(),
                       std::invalid_argument);
  o.dual_start->constraint_multipliers.setZero(m);
  o.dual_start->upper_bound_multipliers[1] = -1.0;
  CHECK_THROWS_WITH_AS(
      nlp::solveNlp(tr, o),
      "dual start: upper bound multipliers[1] is -1.000000, expected a bound multiplier >= 0",
      std::invalid_argument);

  nlp::SolverOptions asked;  // Ipopt's warm start without multipliers to start from
  asked.ipopt.set("warm_start_init_point", "yes");
  CHECK_THROWS_AS(nlp::solveNlp(tr, asked), UserError);
}

TEST_CASE("the iterate file reads back the same names and doubles, and names the line of a mistake") {
  const auto t = testing::makeTestProblem("lqr_parameter");
  const nlp::OcpResult r = solve(t, 8, {});
  const fs::path dir = crutchgait::testing::scratchPath("crutchgait_test_warm_start");
  fs::create_directories(dir);
  const fs::path file = dir / io::kNlpIterateFile;
  std::ofstream(file) << io::nlpIterateCsv(r.iterate);
  const nlp::NlpIterate back = io::readNlpIterateFile(file.string());
  CHECK(back.variable_names == r.iterate.variable_names);
  CHECK(back.constraint_names == r.iterate.constraint_names);
  CHECK(back.x == r.iterate.x);  // bit for bit
  CHECK(back.lower_bound_multipliers == r.iterate.lower_bound_multipliers);
  CHECK(back.upper_bound_multipliers == r.iterate.upper_bound_multipliers);
  CHECK(back.g == r.iterate.g);
  CHECK(back.constraint_multipliers == r.iterate.constraint_multipliers);
  CHECK(back.constraint_times.size() == r.iterate.constraint_times.size());
  for (Eigen::Index i = 0; i < back.variable_times.size(); ++i)
    CHECK((back.variable_times[i] == r.iterate.variable_times[i] ||
           (std::isnan(back.variable_times[i]) && std::isnan(r.iterate.variable_times[i]))));
  const std::string csv = text(file);
  CHECK(csv.rfind("kind,name,s,value,lambda,z_L,z_U\nvariable,t0[0],,", 0) == 0);
  CHECK(csv.find("\nvariable,\"x[0, 1]\",") != std::string::npos);

  const auto readError = [&](const std::string& content) {
    std::ofstream(file) << content;
    try {
      io::readNlpIterateFile(file.string());
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string f = file.string();
  CHECK(readError("kind,name\n") ==
        f + ": line 1: value 'kind,name': expected the header " + "'kind,name,s,value,lambda,z_L,z_U'");
  CHECK(readError("kind,name,s,value,lambda,z_L,z_U\nvariable,\"x[0, 1]\",0.5,abc,,0,0\n") ==
        f + ": line 2, column value: value 'abc': expected a number");
  CHECK(readError("kind,name,s,value,lambda,z_L,z_U\nconstraint,c,,0,1,2,\n") ==
        f + ": line 2, column z_L: value '2': expected nothing (a constraint has no bound multipliers)");
  CHECK(readError("kind,name,s,value,lambda,z_L,z_U\nparameter,p,,0,,0,0\n") ==
        f + ": line 2, column kind: value 'parameter': expected 'variable' or 'constraint'");
  fs::remove_all(dir);
}
