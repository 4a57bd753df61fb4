// Initial guesses of the crutch-gait problem: the built-in parametric crutch-gait guess (kinematics
// consistent with the contact schedule by inverse kinematics, plus a static split of the weight between the
// feet and crutches), a previous solution, or a motion file.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "crutchgait/nlp/warm_start.hpp"
#include "crutchgait/ocp/guess.hpp"

namespace crutchgait::gait {

struct GaitProblem;

/// A motion over one cycle: coordinates (radians, metres) at normalized times s in [0, 1], and the vertical
/// force of every contact (in contact order).
struct CycleMotion {
  Eigen::VectorXd s;    ///< strictly increasing from 0 to 1
  Eigen::MatrixXd q;    ///< samples x nq
  Eigen::MatrixXd grf;  ///< samples x contacts, vertical force [N]
};

/// Kinematics that follow the schedule: stance contacts stay put on the ground, swing contacts clear it.
CycleMotion parametricMotion(const GaitProblem& problem);

/// Static split of the system weight between the contacts in stance at s.
Eigen::VectorXd staticWeightSplit(const GaitProblem& problem, double s);

/// A complete guess (states and controls by name) from a motion: speeds and accelerations by periodic
/// differences, torques by inverse dynamics under the static weight split, MTG activations from those
/// torques.
ocp::Guess guessFromMotion(const GaitProblem& problem, const CycleMotion& motion);

/// A previous result (its folder or result.json), on any mesh, stretched onto this cycle's duration: the
/// states and controls of its tables, interpolated. The primal start wherever solutionIterate maps nothing.
ocp::Guess solutionGuess(const GaitProblem& problem, const std::string& file);

/// The final NLP iterate of a previous result (the nlp_iterate.csv of its folder), its forward translation
/// stretched onto this configuration's stride: the warm start of a solution guess (on the same mesh every
/// value and multiplier, see nlp/warm_start.hpp). None for a folder written without the file.
std::optional<nlp::NlpIterate> solutionIterate(const GaitProblem& problem, const std::string& file);

/// The iterate's forward translation stretched from its own stride onto `stride` (a neighbour's iterate as
/// the start of another stride).
void stretchStride(nlp::NlpIterate& iterate, double stride);

/// A recorded motion (.mot/.sto/.csv, columns named after coordinates) preprocessed toward crutch gait. A
/// value that is not finite, or an angle beyond one turn (degrees in a file without inDegrees=yes), is a
/// UserError naming its row and column.
CycleMotion motionFileMotion(const GaitProblem& problem, const std::string& path);

/// The guess the configuration asks for (guess.type: parametric, solution, motion).
ocp::Guess initialGuess(const GaitProblem& problem, const std::string& base_dir);

/// The iterate the configuration starts from: solutionIterate for guess.type = "solution", else none.
std::optional<nlp::NlpIterate> initialIterate(const GaitProblem& problem, const std::string& base_dir);

}  // namespace crutchgait::gait
