// The LGR transcription of an ocp::Problem into a SparseNlp with named variables and constraints.
//
// Per phase p with mesh intervals k (degree N_k, normalized length ds_k) and collocation nodes j = 0..M-1
// (M = sum N_k; state node M is the final time):
//   variables   t0, tf, then node-major X_0 U_0 X_1 U_1 ... X_{M-1} U_{M-1} X_M; after all phases the
//               static parameters;
//   constraints node-major [defects (nx), path (nc)] for j = 0..M-1; after all phases the boundary
//               constraints (including linkages).
// One tape per phase records y = [(tf - t0) f, c, (tf - t0) L] as a function of z = [x, u, p, t0, tf]
// with dynamic parameters [s, data]; t = t0 + s (tf - t0). Defects, differentiation form:
//   sum_l D_il X_{b+l} - ds_k/2 * Y_{b+i} = 0;  integration form: X_{b+i+1} - X_b - ds_k/2 sum_l I_il Y_{b+l}
//   = 0.
// The objective is sum_j ds_k/2 w_i weight_q (tf - t0) L_q + sum Mayer weight_m phi_m.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"
#include "crutchgait/transcription/mesh.hpp"
#include "crutchgait/transcription/sparse_nlp.hpp"
#include "crutchgait/transcription/taped_function.hpp"

namespace crutchgait::transcription {

enum class CollocationForm { Differentiation, Integration };

/// How variable magnitudes are chosen (scale factor = 1 / magnitude). Constraint magnitudes always come
/// from their bounds (defects use their state's magnitude, so the dynamics scale with the state and time
/// scales). User magnitudes override either mode; keys are a name ("x", "t0", "tf", a parameter or a
/// constraint) or a phase-qualified name ("stance.x").
enum class ScalingMode { None, Bounds, Guess };

struct ScalingOptions {
  ScalingMode mode = ScalingMode::Bounds;
  std::map<std::string, double> variable_magnitudes;
  std::map<std::string, double> constraint_magnitudes;
  double objective_magnitude = 1.0;
};

struct ScaleEntry {
  std::string name;    ///< "phase.name"
  double magnitude;    ///< scaled value = value / magnitude
  std::string source;  ///< "bounds", "guess", "user", "state", "default"
};

struct ScalingReport {
  std::string mode;
  std::vector<ScaleEntry> variables, constraints;
  double objective_magnitude = 1.0;
  std::string format() const;
};

struct TranscriptionOptions {
  CollocationForm form = CollocationForm::Differentiation;
  ScalingOptions scaling;
};

struct TermValue {
  std::string name;
  double value;
};

/// The NLP written out for another modelling tool (e.g. to rebuild the very same problem in CasADi):
/// every node function as its CppAD tape (benchmarks/nlp_export.cpp writes it as a CppAD JSON AD graph),
/// which node gets which variables
/// and data, and the linear assembly of constraints and objective from variables and node outputs.
/// With Y_p = [y_p(0); ...; y_p(M_p - 1)] the stacked node outputs of phase p, y_p(j) = f_p(x[z_index_p(j)];
/// dynamic_p(j)), and ye = e(x[endpoint_index]):
///   g = sum over triplets of (row, column, value) of x (linear_x), Y_p (linear_y) and ye (linear_endpoint);
///   objective = objective_y_p . Y_p + objective_endpoint . ye.
struct NlpStructure {
  struct Triplets {
    std::vector<int> rows, cols;
    std::vector<double> values;
  };
  struct PhaseTape {
    const TapedFunction* function = nullptr;  ///< y = f(z; dynamic), owned by the Transcription
    int inputs = 0, outputs = 0, nodes = 0;
    std::vector<int> z_index;     ///< nodes x inputs (row-major): variables of each node
    std::vector<double> dynamic;  ///< nodes x dynamic parameters (row-major)
    int dynamics = 0;
    Triplets linear_y;                ///< constraint rows from Y (column = j * outputs + r)
    std::vector<double> objective_y;  ///< nodes * outputs
  };
  int variables = 0, constraints = 0;
  std::vector<PhaseTape> phases;
  Triplets linear_x;
  const TapedFunction* endpoint = nullptr;  ///< null when the problem has no endpoint function
  std::vector<int> endpoint_index;
  Triplets linear_endpoint;
  std::vector<double> objective_endpoint;
};

class Transcription final : public SparseNlp {
 public:
  /// `meshes` has one mesh per phase, or a single mesh used for every phase.
  Transcription(const ocp::Problem& problem, std::vector<Mesh> meshes, const ocp::Guess& guess = {},
                TranscriptionOptions options = {});
  ~Transcription() override;
  Transcription(const Transcription&) = delete;
  Transcription& operator=(const Transcription&) = delete;

  int variableCount() const override;
  int constraintCount() const override;
  const Eigen::VectorXd& variableLower() const override;
  const Eigen::VectorXd& variableUpper() const override;
  const Eigen::VectorXd& constraintLower() const override;
  const Eigen::VectorXd& constraintUpper() const override;
  const Eigen::VectorXd& initialPoint() const override;
  double objective(const double* x) override;
  void objectiveGradient(const double* x, double* gradient) override;
  void constraints(const double* x, double* g) override;
  const std::vector<int>& jacobianRows() const override;
  const std::vector<int>& jacobianCols() const override;
  void jacobianValues(const double* x, double* values) override;
  const std::vector<int>& hessianRows() const override;
  const std::vector<int>& hessianCols() const override;
  void hessianValues(const double* x, double objective_factor, const double* lambda, double* values) override;
  std::string variableName(int i) const override;
  std::string constraintName(int i) const override;
  Eigen::VectorXd variableScaling() const override;
  Eigen::VectorXd constraintScaling() const override;
  double objectiveScaling() const override;

  const ocp::Problem& problem() const;
  const Mesh& mesh(int phase) const;
  int collocationPoints(int phase) const;
  int t0Variable(int phase) const;
  int tfVariable(int phase) const;
  int stateVariable(int phase, int node, int state) const;
  int controlVariable(int phase, int node, int control) const;
  int parameterVariable(int parameter) const;
  int defectConstraint(int phase, int node, int state) const;
  int pathConstraint(int phase, int node, int constraint) const;
  int boundaryConstraint(int index) const;
  /// Normalized times s of the M + 1 state nodes of a phase.
  const std::vector<double>& nodeFractions(int phase) const;
  /// Every integral term (per phase) and Mayer term at x; their sum is the objective.
  std::vector<TermValue> objectiveTerms(const double* x);
  const ScalingReport& scaling() const;
  /// Warnings from building the guess (missing/ignored columns) and scaling.
  const std::vector<std::string>& warnings() const;
  /// The problem for another modelling tool (see NlpStructure); bounds, start and scaling as above.
  NlpStructure structure() const;
  /// Set the starting point (e.g. a previous iterate of the same transcription).
  void setInitialPoint(const Eigen::VectorXd& x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crutchgait::transcription
