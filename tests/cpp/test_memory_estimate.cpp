// The memory estimate of a run: the NLP's size extrapolated from two small meshes is the size of the
// transcribed mesh itself, and only a run estimated above 2 GB is warned about.
#include <doctest/doctest.h>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/memory_estimate.hpp"
#include "crutchgait/transcription/transcription.hpp"

using namespace crutchgait;

namespace {

run::NlpSize transcribed(const gait::GaitConfig& config) {
  const auto problem = gait::buildGaitProblem(config, ".");
  transcription::TranscriptionOptions options;
  options.scaling = problem->scaling;
  const transcription::Transcription nlp(problem->ocp, {problem->mesh}, problem->guess, options);
  return {static_cast<double>(nlp.variableCount()), static_cast<double>(nlp.constraintCount()),
          static_cast<double>(nlp.jacobianRows().size()), static_cast<double>(nlp.hessianRows().size())};
}

}  // namespace

TEST_CASE("the NLP's size extrapolated from two small meshes is exactly that of the mesh transcribed") {
  for (const std::string text : {"[mesh]\nintervals = 75\ndegree = 4\n",
                                 "[mesh]\nintervals = 61\n[model]\ndimension = \"2.5d\"\n[actuation]\ntype = "
                                 "\"mtg\"\n[gait]\npattern = \"four-point\"\n"}) {
    CAPTURE(text);
    const gait::GaitConfig config = run::parseConfigToml(text, "test.toml");
    REQUIRE(config.mesh.intervals > run::kExactIntervals);  // extrapolated, not transcribed
    const run::NlpSize estimate = run::nlpSizeOf(config, "."), exact = transcribed(config);
    CHECK(estimate.variables == exact.variables);
    CHECK(estimate.constraints == exact.constraints);
    CHECK(estimate.jacobian_nonzeros == exact.jacobian_nonzeros);
    CHECK(estimate.hessian_nonzeros == exact.hessian_nonzeros);
  }
}

TEST_CASE("the bound from the problem's sizes alone is never below the transcribed size") {
  for (const std::string text :
       {"[mesh]\nintervals = 12\n",
        "[mesh]\nintervals = 9\ndegree = 5\n[actuation]\ntype = \"torque_jerk\"\n",
        "[mesh]\nintervals = 12\n[model]\ndimension = \"2.5d\"\n[actuation]\ntype = \"mtg\"\n[gait]\npattern "
        "= "
        "\"four-point\"\n",
        "[mesh]\nintervals = 8\n[model]\ndimension = \"3d\"\n[actuation]\ntype = \"mtg\"\n[gait]\npattern = "
        "\"three-point\"\n"}) {
    CAPTURE(text);
    const gait::GaitConfig config = run::parseConfigToml(text, "test.toml");
    const run::NlpSize exact = transcribed(config);
    const run::NlpSize bound = run::nlpSizeBound(gait::buildGaitProblem(config, ".")->ocp,
                                                 config.mesh.intervals, config.mesh.degree);
    CHECK(bound.variables >= exact.variables);
    CHECK(bound.constraints >= exact.constraints);
    CHECK(bound.jacobian_nonzeros >= exact.jacobian_nonzeros);
    CHECK(bound.hessian_nonzeros >= exact.hessian_nonzeros);
    MESSAGE("bound / exact nonzeros: ", (bound.jacobian_nonzeros + bound.hessian_nonzeros) /
                                            (exact.jacobian_nonzeros + exact.hessian_nonzeros));
  }
}

TEST_CASE("only a run estimated to need more than 2 GB is warned about") {
  CHECK(run::memoryWarning(run::parseConfigToml("", "default.toml"), ".").empty());
  const gait::GaitConfig huge = run::parseConfigToml("[mesh]\nintervals = 2000\ndegree = 10\n", "huge.toml");
  const run::NlpSize size = run::nlpSizeOf(huge, ".");
  CHECK(run::estimatedPeakBytes(size) > run::kMemoryWarningBytes);
  const std::string warning = run::memoryWarning(huge, ".");
  CHECK(warning.find("this run is estimated to need ") == 0);
  CHECK(warning.find("mesh.intervals = 2000 x mesh.degree = 10") != std::string::npos);
  // The measured runs the estimate is calibrated with (memory_estimate.cpp): within 30 %, never below.
  const double measured_200x10 = 1198144e3;
  const double estimate = run::estimatedPeakBytes({170051, 158048, 2436096, 1160000});
  CHECK(estimate >= measured_200x10);
  CHECK(estimate < 1.3 * measured_200x10);
}
