#include "crutchgait/transcription/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

#include "crutchgait/ocp/node_evaluation.hpp"
#include "crutchgait/transcription/lgr.hpp"
#include "crutchgait/transcription/taped_function.hpp"

namespace crutchgait::transcription {
namespace {

using ocp::Bounds;
using ocp::ProblemError;
using ADVector = TapedFunction::ADVector;

double midpoint(double lower, double upper) {
  const bool lf = std::isfinite(lower), uf = std::isfinite(upper);
  if (lf && uf) return 0.5 * (lower + upper);
  if (lf) return lower;
  if (uf) return upper;
  return 0.0;
}

double clip(double v, double lower, double upper) {
  return std::min(std::max(v, lower), upper);
}

/// Largest finite |bound| over the given bounds, or 0 when none is finite and nonzero.
double boundsMagnitude(std::initializer_list<Bounds> list) {
  double m = 0.0;
  for (const Bounds& b : list) {
    if (std::isfinite(b.lower)) m = std::max(m, std::fabs(b.lower));
    if (std::isfinite(b.upper)) m = std::max(m, std::fabs(b.upper));
  }
  return m;
}

/// Linear interpolation in a time series, held constant outside its range.
double interpolateLinear(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (t.size() == 1 || at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double a = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return (1.0 - a) * v[k - 1] + a * v[k];
}

bool isUnset(const ADScalar& v) {
  return CppAD::Constant(v) && std::isnan(CppAD::Value(v));
}

/// Sparse assembly program: global (row, col) pairs made unique once; each call sums block values into them.
struct Assembly {
  struct Entry {
    int row, col, source;
    double coeff;
  };
  std::vector<int> rows, cols, slot, source;
  std::vector<double> coeff;

  void build(std::vector<Entry> entries) {
    std::vector<std::size_t> order(entries.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return entries[a].row != entries[b].row ? entries[a].row < entries[b].row
                                              : entries[a].col < entries[b].col;
    });
    slot.assign(entries.size(), -1);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Entry& e = entries[order[k]];
      if (rows.empty() || rows.back() != e.row || cols.back() != e.col) {
        rows.push_back(e.row);
        cols.push_back(e.col);
      }
      slot[order[k]] = static_cast<int>(rows.size()) - 1;
    }
    source.resize(entries.size());
    coeff.resize(entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k) {
      source[k] = entries[k].source;
      coeff[k] = entries[k].coeff;
    }
  }
  void apply(const std::vector<double>& buffer, double* values) const {
    std::fill(values, values + rows.size(), 0.0);
    for (std::size_t k = 0; k < slot.size(); ++k)
      values[slot[k]] += source[k] < 0 ? coeff[k] : coeff[k] * buffer[source[k]];
  }
};

struct PhaseData {
  const ocp::Phase* spec = nullptr;
  Mesh mesh;
  int nx = 0, nu = 0, np = 0, nc = 0, nq = 0, nd = 0, M = 0;
  int var_offset = 0, con_offset = 0;
  std::vector<double> s;                 // M + 1 node fractions
  std::vector<int> interval;             // M + 1
  std::vector<double> quadrature;        // M: ds_k/2 * w_i
  std::vector<Eigen::VectorXd> dynamic;  // M: [s, data]
  std::unique_ptr<TapedFunction> tape;
  std::vector<int> z_index;                                  // M * nz
  std::vector<std::vector<std::pair<int, double>>> f_refs;   // node j -> (defect node, coeff on Y_j)
  std::vector<std::vector<std::pair<int, double>>> x_terms;  // defect node -> (state node, coeff)
  std::vector<double> y;                                     // M * ny cached values
  int jac_offset = 0, hes_offset = 0;

  int nz() const { return nx + nu + np + 2; }
  int ny() const { return nx + nc + nq; }
  int stateVar(int j, int r) const { return var_offset + 2 + j * (nx + nu) + r; }
  int controlVar(int j, int c) const { return var_offset + 2 + j * (nx + nu) + nx + c; }
  int variableCount() const { return 2 + (M + 1) * nx + M * nu; }
  int defectRow(int j, int r) const { return con_offset + j * (nx + nc) + r; }
  int pathRow(int j, int c) const { return con_offset + j * (nx + nc) + nx + c; }
  int constraintCount() const { return M * (nx + nc); }
};

}  // namespace

struct Transcription::Impl {
  ocp::Problem problem;
  TranscriptionOptions options;
  std::vector<PhaseData> phases;
  int np = 0, nb = 0, nm = 0;
  int param_offset = 0, boundary_offset = 0;
  int n = 0, m = 0;
  std::unique_ptr<TapedFunction> endpoint;
  std::vector<int> e_index;
  std::vector<double> ye;
  int endpoint_jac_offset = 0, endpoint_hes_offset = 0;
  Eigen::VectorXd x_lower, x_upper, g_lower, g_upper, x0, x_magnitude, g_magnitude;
  Assembly jacobian, hessian;
  std::vector<double> jac_buffer, hes_buffer;
  std::vector<double> cached_x;
  bool cache_valid = false;
  std::vector<double> z, w, grad;
  ScalingReport scaling;
  std::vector<std::string> warnings;
  std::map<int, LgrPoints> lgr_cache;

  const LgrPoints& lgr(int degree) {
    auto it = lgr_cache.find(degree);
    if (it == lgr_cache.end()) it = lgr_cache.emplace(degree, lgrPoints(degree)).first;
    return it->second;
  }

  void layout(std::vector<Mesh> meshes);
  void buildBounds();
  void warnAboutDefinition();
  void buildGuess(const ocp::Guess& guess);
  void recordTapes();
  void buildAssemblies();
  void buildScaling();
  void gather(const PhaseData& ph, int j, const double* x, double* zout) const {
    const int nz = ph.nz();
    for (int a = 0; a < nz; ++a) zout[a] = x[ph.z_index[j * nz + a]];
  }
  void gatherEndpoint(const double* x, double* zout) const {
    for (std::size_t a = 0; a < e_index.size(); ++a) zout[a] = x[e_index[a]];
  }
  void ensureValues(const double* x);
};

void Transcription::Impl::layout(std::vector<Mesh> meshes) {
  problem.validate();
  const int P = problem.phaseCount();
  if (meshes.size() == 1 && P > 1) meshes.assign(P, meshes[0]);
  if (static_cast<int>(meshes.size()) != P)
    throw std::invalid_argument("transcription: " + std::to_string(meshes.size()) + " meshes for " +
                                std::to_string(P) + " phases (expected one per phase, or one for all)");
  np = static_cast<int>(problem.parameters().size());
  nb = static_cast<int>(problem.boundaryConstraints().size());
  nm = static_cast<int>(problem.mayerTerms().size());
  phases.resize(P);
  int var = 0, con = 0;
  for (int p = 0; p < P; ++p) {
    PhaseData& ph = phases[p];
    ph.spec = &problem.phase(p);
    ph.mesh = meshes[p];
    ph.mesh.validate("mesh of phase '" + ph.spec->name() + "'");
    ph.nx = static_cast<int>(ph.spec->states().size());
    ph.nu = static_cast<int>(ph.spec->controls().size());
    ph.np = np;
    ph.nc = static_cast<int>(ph.spec->pathConstraints().size());
    ph.nq = static_cast<int>(ph.spec->integrals().size());
    ph.nd = static_cast<int>(ph.spec->dataNames().size());
    ph.M = ph.mesh.collocationPoints();
    ph.var_offset = var;
    ph.con_offset = con;
    var += ph.variableCount();
    con += ph.constraintCount();

    ph.s.assign(ph.M + 1, 1.0);
    ph.interval.assign(ph.M + 1, ph.mesh.intervals() - 1);
    ph.quadrature.assign(ph.M, 0.0);
    ph.f_refs.assign(ph.M, {});
    ph.x_terms.assign(ph.M, {});
    int b = 0;
    for (int k = 0; k < ph.mesh.intervals(); ++k) {
      const LgrPoints& L = lgr(ph.mesh.degrees[k]);
      const int N = L.degree;
      const double h = 0.5 * (ph.mesh.breaks[k + 1] - ph.mesh.breaks[k]);
      for (int i = 0; i < N; ++i) {
        const int j = b + i;
        ph.s[j] = ph.mesh.breaks[k] + (L.points[i] + 1.0) * h;
        ph.interval[j] = k;
        ph.quadrature[j] = h * L.weights[i];
        if (options.form == CollocationForm::Differentiation) {
          for (int l = 0; l <= N; ++l) ph.x_terms[j].push_back({b + l, L.differentiation(i, l)});
          ph.f_refs[j].push_back({j, -h});
        } else {
          ph.x_terms[j] = {{b + i + 1, 1.0}, {b, -1.0}};
          for (int l = 0; l < N; ++l) ph.f_refs[b + l].push_back({j, -h * L.integration(i, l)});
        }
      }
      b += N;
    }
    // z = [x, u, p, t0, tf] at each collocation node
    ph.z_index.resize(static_cast<std::size_t>(ph.M) * ph.nz());
    for (int j = 0; j < ph.M; ++j) {
      int* zi = &ph.z_index[static_cast<std::size_t>(j) * ph.nz()];
      for (int r = 0; r < ph.nx; ++r) *zi++ = ph.stateVar(j, r);
      for (int c = 0; c < ph.nu; ++c) *zi++ = ph.controlVar(j, c);
      for (int i = 0; i < np; ++i) *zi++ = -1 - i;  // patched below (parameters come after all phases)
      *zi++ = ph.var_offset;
      *zi++ = ph.var_offset + 1;
    }
  }
  param_offset = var;
  n = var + np;
  boundary_offset = con;
  m = con + nb;
  for (auto& ph : phases)
    for (int& zi : ph.z_index)
      if (zi < 0) zi = param_offset + (-1 - zi);
  e_index.clear();
  for (const auto& ph : phases) {
    e_index.push_back(ph.var_offset);
    for (int r = 0; r < ph.nx; ++r) e_index.push_back(ph.stateVar(0, r));
    e_index.push_back(ph.var_offset + 1);
    for (int r = 0; r < ph.nx; ++r) e_index.push_back(ph.stateVar(ph.M, r));
  }
  for (int i = 0; i < np; ++i) e_index.push_back(param_offset + i);

  // Node data as dynamic parameters [s, data].
  for (int p = 0; p < P; ++p) {
    PhaseData& ph = phases[p];
    ph.dynamic.resize(ph.M);
    for (int j = 0; j < ph.M; ++j) {
      Eigen::VectorXd d(1 + ph.nd);
      d[0] = ph.s[j];
      if (ph.nd > 0) {
        const ocp::NodeInfo info{p, j, ph.interval[j], ph.M, ph.s[j]};
        const Eigen::VectorXd data = ph.spec->nodeData()(info);
        if (data.size() != ph.nd)
          throw ProblemError("phase '" + ph.spec->name() + "': node data function returned " +
                             std::to_string(data.size()) + " values at node " + std::to_string(j) +
                             ", expected " + std::to_string(ph.nd));
        if (!data.allFinite())
          throw ProblemError("phase '" + ph.spec->name() + "': node data at node " + std::to_string(j) +
                             " is not finite");
        d.tail(ph.nd) = data;
      }
      ph.dynamic[j] = d;
    }
  }
}

void Transcription::Impl::buildBounds() {
  x_lower.setConstant(n, -ocp::kInfinity);
  x_upper.setConstant(n, ocp::kInfinity);
  g_lower.setZero(m);
  g_upper.setZero(m);
  for (int p = 0; p < static_cast<int>(phases.size()); ++p) {
    PhaseData& ph = phases[p];
    const ocp::Phase& spec = *ph.spec;
    x_lower[ph.var_offset] = spec.initialTime().lower;
    x_upper[ph.var_offset] = spec.initialTime().upper;
    x_lower[ph.var_offset + 1] = spec.finalTime().lower;
    x_upper[ph.var_offset + 1] = spec.finalTime().upper;
    for (int j = 0; j <= ph.M; ++j) {
      ocp::NodeBounds nb_;
      const auto fill = [&](const std::vector<ocp::VariableSpec>& vars, Eigen::VectorXd& lo,
                            Eigen::VectorXd& up, bool first, bool last) {
        lo.resize(vars.size());
        up.resize(vars.size());
        for (std::size_t i = 0; i < vars.size(); ++i) {
          const Bounds b = first ? vars[i].initialBounds() : last ? vars[i].finalBounds() : vars[i].path;
          lo[i] = b.lower;
          up[i] = b.upper;
        }
      };
      fill(spec.states(), nb_.state_lower, nb_.state_upper, j == 0, j == ph.M);
      if (j < ph.M) {
        fill(spec.controls(), nb_.control_lower, nb_.control_upper, j == 0, j == ph.M - 1 && j > 0);
        nb_.path_lower.resize(ph.nc);
        nb_.path_upper.resize(ph.nc);
        for (int c = 0; c < ph.nc; ++c) {
          nb_.path_lower[c] = spec.pathConstraints()[c].bounds.lower;
          nb_.path_upper[c] = spec.pathConstraints()[c].bounds.upper;
        }
      }
      if (spec.nodeBounds()) {
        const ocp::NodeInfo info{p, j, ph.interval[j], ph.M, ph.s[j]};
        spec.nodeBounds()(info, nb_);
        const auto check = [&](const Eigen::VectorXd& lo, const Eigen::VectorXd& up, std::size_t size,
                               const std::string& what) {
          if (static_cast<std::size_t>(lo.size()) != size || static_cast<std::size_t>(up.size()) != size)
            throw ProblemError("phase '" + spec.name() + "': node bounds callback changed the size of the " +
                               what + " bounds at node " + std::to_string(j));
          for (std::size_t i = 0; i < size; ++i)
            if (!(lo[i] <= up[i]))
              throw ProblemError("phase '" + spec.name() + "': node " + std::to_string(j) + " " + what +
                                 " bounds [" + std::to_string(lo[i]) + ", " + std::to_string(up[i]) +
                                 "] at entry " + std::to_string(i) + " have lower > upper");
        };
        check(nb_.state_lower, nb_.state_upper, ph.nx, "state");
        check(nb_.control_lower, nb_.control_upper, j < ph.M ? ph.nu : 0, "control");
        check(nb_.path_lower, nb_.path_upper, j < ph.M ? ph.nc : 0, "path constraint");
      }
      for (int r = 0; r < ph.nx; ++r) {
        x_lower[ph.stateVar(j, r)] = nb_.state_lower[r];
        x_upper[ph.stateVar(j, r)] = nb_.state_upper[r];
      }
      if (j < ph.M) {
        for (int c = 0; c < ph.nu; ++c) {
          x_lower[ph.controlVar(j, c)] = nb_.control_lower[c];
          x_upper[ph.controlVar(j, c)] = nb_.control_upper[c];
        }
        for (int c = 0; c < ph.nc; ++c) {
          g_lower[ph.pathRow(j, c)] = nb_.path_lower[c];
          g_upper[ph.pathRow(j, c)] = nb_.path_upper[c];
        }
      }
    }
  }
  for (int i = 0; i < np; ++i) {
    x_lower[param_offset + i] = problem.parameters()[i].bounds.lower;
    x_upper[param_offset + i] = problem.parameters()[i].bounds.upper;
  }
  for (int i = 0; i < nb; ++i) {
    g_lower[boundary_offset + i] = problem.boundaryConstraints()[i].bounds.lower;
    g_upper[boundary_offset + i] = problem.boundaryConstraints()[i].bounds.upper;
  }
}

/// Definitions that solve but rarely mean what their author wanted: said in `warnings`, not errors.
void Transcription::Impl::warnAboutDefinition() {
  bool has_objective = nm > 0;
  for (const PhaseData& ph : phases) {
    const ocp::Phase& spec = *ph.spec;
    has_objective = has_objective || ph.nq > 0;
    if (!spec.finalTimeStated())
      warnings.push_back("phase '" + spec.name() +
                         "': final time not set, so fixed at tf = 1 (call setFinalTime with fixed or free "
                         "bounds)");
    for (int c = 0; c < ph.nu; ++c) {
      bool bounded = false;
      for (int j = 0; j < ph.M && !bounded; ++j)
        bounded = std::isfinite(x_lower[ph.controlVar(j, c)]) || std::isfinite(x_upper[ph.controlVar(j, c)]);
      if (!bounded)
        warnings.push_back("phase '" + spec.name() + "': control '" + spec.controls()[c].name +
                           "' has no finite bound at any node (Ipopt may diverge unless the objective or "
                           "constraints bound it)");
    }
  }
  if (!has_objective)
    warnings.push_back(
        "the problem has no objective (no integral or Mayer term): the solve stops at the "
        "first feasible point");
}

void Transcription::Impl::buildGuess(const ocp::Guess& guess) {
  x0.setZero(n);
  if (guess.phases.size() > phases.size())
    warnings.push_back("guess has " + std::to_string(guess.phases.size()) + " phases for a problem of " +
                       std::to_string(phases.size()) + ": guess phases " + std::to_string(phases.size()) +
                       ".." + std::to_string(guess.phases.size() - 1) + " ignored");
  for (int p = 0; p < static_cast<int>(phases.size()); ++p) {
    PhaseData& ph = phases[p];
    const ocp::Phase& spec = *ph.spec;
    const ocp::PhaseGuess empty;
    const ocp::PhaseGuess& g = p < static_cast<int>(guess.phases.size()) ? guess.phases[p] : empty;
    const std::string who = "guess for phase '" + spec.name() + "'";
    for (std::size_t k = 1; k < g.time.size(); ++k)
      if (!(g.time[k] > g.time[k - 1]))
        throw std::invalid_argument(who + ": time[" + std::to_string(k) + "] = " + std::to_string(g.time[k]) +
                                    " is not greater than the previous time");
    for (const auto& [name, col] : g.columns)
      if (col.size() != g.time.size() || col.empty())
        throw std::invalid_argument(who + ": column '" + name + "' has " + std::to_string(col.size()) +
                                    " values for " + std::to_string(g.time.size()) + " times");
    const Bounds t0b = spec.initialTime(), tfb = spec.finalTime();
    double t0 = std::isfinite(g.t0) ? g.t0
                : !g.time.empty()   ? g.time.front()
                                    : midpoint(t0b.lower, t0b.upper);
    t0 = clip(t0, t0b.lower, t0b.upper);
    double tf = std::isfinite(g.tf) ? g.tf : !g.time.empty() ? g.time.back() : midpoint(tfb.lower, tfb.upper);
    if (!std::isfinite(tfb.lower) && !std::isfinite(tfb.upper) && !std::isfinite(g.tf) && g.time.empty())
      tf = t0 + 1.0;
    tf = clip(tf, tfb.lower, tfb.upper);
    x0[ph.var_offset] = t0;
    x0[ph.var_offset + 1] = tf;
    std::vector<std::string> missing;
    const auto fillVariables = [&](const std::vector<ocp::VariableSpec>& vars, bool controls) {
      const int nodes = controls ? ph.M : ph.M + 1;
      for (std::size_t i = 0; i < vars.size(); ++i) {
        const auto col = g.columns.find(vars[i].name);
        const Bounds path = vars[i].path, b0 = vars[i].initialBounds(), b1 = vars[i].finalBounds();
        const double a = clip(midpoint(b0.lower, b0.upper), path.lower, path.upper);
        const double e = clip(midpoint(b1.lower, b1.upper), path.lower, path.upper);
        if (col == g.columns.end()) missing.push_back(vars[i].name);
        for (int j = 0; j < nodes; ++j) {
          const int var =
              controls ? ph.controlVar(j, static_cast<int>(i)) : ph.stateVar(j, static_cast<int>(i));
          const double t = t0 + ph.s[j] * (tf - t0);
          const double v =
              col != g.columns.end() ? interpolateLinear(g.time, col->second, t) : a + (e - a) * ph.s[j];
          x0[var] = v;
        }
      }
    };
    fillVariables(spec.states(), false);
    fillVariables(spec.controls(), true);
    if (!missing.empty()) {
      std::string list;
      for (const auto& s : missing) list += (list.empty() ? "" : ", ") + s;
      warnings.push_back(who + " has no column for: " + list + " (filled from bounds midpoints)");
    }
    std::string ignored;
    for (const auto& [name, col] : g.columns) {
      const auto known = [&](const std::vector<ocp::VariableSpec>& v) {
        return std::any_of(v.begin(), v.end(), [&](const auto& s) { return s.name == name; });
      };
      if (!known(spec.states()) && !known(spec.controls())) ignored += (ignored.empty() ? "" : ", ") + name;
    }
    if (!ignored.empty())
      warnings.push_back(who + ": ignored columns that are no state or control: " + ignored);
  }
  std::string missing_params;
  for (int i = 0; i < np; ++i) {
    const auto& spec = problem.parameters()[i];
    const auto it = guess.parameters.find(spec.name);
    if (it == guess.parameters.end()) missing_params += (missing_params.empty() ? "" : ", ") + spec.name;
    x0[param_offset + i] =
        it != guess.parameters.end() ? it->second : midpoint(spec.bounds.lower, spec.bounds.upper);
  }
  if (!missing_params.empty())
    warnings.push_back("guess has no value for parameters: " + missing_params +
                       " (filled from bounds midpoints)");
  for (const auto& [name, value] : guess.parameters) {
    (void)value;
    problem.parameterIndex(name);  // throws naming an unknown parameter
  }
  for (int i = 0; i < n; ++i) x0[i] = clip(x0[i], x_lower[i], x_upper[i]);
}

void Transcription::Impl::recordTapes() {
  std::vector<double> zs;
  for (PhaseData& ph : phases) {
    const ocp::Phase& spec = *ph.spec;
    const int nx = ph.nx, nu = ph.nu, nc = ph.nc, nq = ph.nq, nd = ph.nd, npp = np;
    const auto record = [&spec, nx, nu, nc, nq, nd, npp](const ADVector& z, const ADVector& dyn,
                                                         ADVector& y) {
      ocp::NodeInput<ADScalar> in;
      in.x = z.segment(0, nx);
      in.u = z.segment(nx, nu);
      in.p = z.segment(nx + nu, npp);
      in.t0 = z[nx + nu + npp];
      in.tf = z[nx + nu + npp + 1];
      in.data = dyn.segment(1, nd);
      in.t = in.t0 + dyn[0] * (in.tf - in.t0);
      const ocp::NodeValues v = ocp::evaluateNodeFunctions(spec, in);
      const ADVector &dynamics = v.dynamics, &path = v.path, &integrands = v.integrands;
      for (int r = 0; r < nx; ++r)
        if (isUnset(dynamics[r]))
          throw ProblemError("phase '" + spec.name() + "': the dynamics of state '" + spec.states()[r].name +
                             "' were never written (or are NaN)");
      for (int c = 0; c < nc; ++c)
        if (isUnset(path[c]))
          throw ProblemError("phase '" + spec.name() + "': path constraint '" +
                             spec.pathConstraints()[c].name + "' was never written (or is NaN)");
      for (int q = 0; q < nq; ++q)
        if (isUnset(integrands[q]))
          throw ProblemError("phase '" + spec.name() + "': integral '" + spec.integrals()[q].name +
                             "' was never written (or is NaN)");
      const ADScalar duration = in.tf - in.t0;
      y.resize(nx + nc + nq);
      y << duration * dynamics, path, duration * integrands;
    };
    Eigen::VectorXd zsample(ph.nz());
    gather(ph, 0, x0.data(), zsample.data());
    ph.tape = std::make_unique<TapedFunction>(record, zsample, ph.dynamic[0], ph.ny());
    ph.y.assign(static_cast<std::size_t>(ph.M) * ph.ny(), 0.0);
  }
  if (nb + nm > 0) {
    std::vector<int> nxs;
    for (const auto& ph : phases) nxs.push_back(ph.nx);
    const ocp::Problem& prob = problem;
    const int nbb = nb, nmm = nm, npp = np;
    const auto record = [&prob, nxs, nbb, nmm, npp](const ADVector& e, const ADVector&, ADVector& y) {
      ocp::EndpointInput<ADScalar> in;
      int k = 0;
      for (int nx : nxs) {
        ocp::PhaseEndpoint<ADScalar> pe;
        pe.t0 = e[k++];
        pe.x0 = e.segment(k, nx);
        k += nx;
        pe.tf = e[k++];
        pe.xf = e.segment(k, nx);
        k += nx;
        in.phases.push_back(pe);
      }
      in.p = e.segment(k, npp);
      ADVector constraints = ADVector::Constant(nbb, ocp::Phase::nan());
      ADVector mayer = ADVector::Constant(nmm, ocp::Phase::nan());
      std::string writer;
      ocp::EndpointOutput<ADScalar> out{{constraints, "boundary constraints", &writer},
                                        {mayer, "Mayer terms", &writer}};
      for (const auto& f : prob.endpointFunctions()) {
        writer = f.name;
        f.function(in, out);
      }
      for (int i = 0; i < nbb; ++i)
        if (isUnset(constraints[i]))
          throw ProblemError("boundary constraint '" + prob.boundaryConstraints()[i].name +
                             "' was never written");
      for (int i = 0; i < nmm; ++i)
        if (isUnset(mayer[i]))
          throw ProblemError("Mayer term '" + prob.mayerTerms()[i].name + "' was never written");
      y.resize(nbb + nmm);
      y << constraints, mayer;
    };
    Eigen::VectorXd es(e_index.size());
    gatherEndpoint(x0.data(), es.data());
    endpoint = std::make_unique<TapedFunction>(record, es, Eigen::VectorXd(), nb + nm);
    ye.assign(nb + nm, 0.0);
  }
}

void Transcription::Impl::buildAssemblies() {
  std::vector<Assembly::Entry> jac, hes;
  int jac_size = 0, hes_size = 0;
  for (PhaseData& ph : phases) {
    TapedFunction& tape = *ph.tape;
    const int J = static_cast<int>(tape.jacobianRows().size());
    const int H = static_cast<int>(tape.hessianRows().size());
    ph.jac_offset = jac_size;
    ph.hes_offset = hes_size;
    jac_size += J * ph.M;
    hes_size += H * ph.M;
    const int nz = ph.nz();
    for (int j = 0; j < ph.M; ++j) {
      for (int r = 0; r < ph.nx; ++r)
        for (const auto& [node, c] : ph.x_terms[j])
          jac.push_back({ph.defectRow(j, r), ph.stateVar(node, r), -1, c});
      const int* zi = &ph.z_index[static_cast<std::size_t>(j) * nz];
      for (int k = 0; k < J; ++k) {
        const int o = static_cast<int>(tape.jacobianRows()[k]);
        const int col = zi[tape.jacobianCols()[k]];
        const int src = ph.jac_offset + j * J + k;
        if (o < ph.nx) {
          for (const auto& [row_node, c] : ph.f_refs[j])
            jac.push_back({ph.defectRow(row_node, o), col, src, c});
        } else if (o < ph.nx + ph.nc) {
          jac.push_back({ph.pathRow(j, o - ph.nx), col, src, 1.0});
        }
      }
      for (int k = 0; k < H; ++k) {
        const int ga = zi[tape.hessianRows()[k]], gb = zi[tape.hessianCols()[k]];
        if (ga >= gb) hes.push_back({ga, gb, ph.hes_offset + j * H + k, 1.0});
      }
    }
  }
  if (endpoint) {
    const int J = static_cast<int>(endpoint->jacobianRows().size());
    const int H = static_cast<int>(endpoint->hessianRows().size());
    endpoint_jac_offset = jac_size;
    endpoint_hes_offset = hes_size;
    jac_size += J;
    hes_size += H;
    for (int k = 0; k < J; ++k) {
      const int o = static_cast<int>(endpoint->jacobianRows()[k]);
      if (o < nb)
        jac.push_back(
            {boundary_offset + o, e_index[endpoint->jacobianCols()[k]], endpoint_jac_offset + k, 1.0});
    }
    for (int k = 0; k < H; ++k) {
      const int ga = e_index[endpoint->hessianRows()[k]], gb = e_index[endpoint->hessianCols()[k]];
      if (ga >= gb) hes.push_back({ga, gb, endpoint_hes_offset + k, 1.0});
    }
  }
  jacobian.build(std::move(jac));
  hessian.build(std::move(hes));
  jac_buffer.assign(jac_size, 0.0);
  hes_buffer.assign(hes_size, 0.0);
}

void Transcription::Impl::buildScaling() {
  const ScalingOptions& so = options.scaling;
  x_magnitude.setOnes(n);
  g_magnitude.setOnes(m);
  scaling = ScalingReport{};
  scaling.mode = so.mode == ScalingMode::None ? "none" : so.mode == ScalingMode::Bounds ? "bounds" : "guess";
  scaling.objective_magnitude = so.mode == ScalingMode::None ? 1.0 : so.objective_magnitude;
  if (!(scaling.objective_magnitude > 0.0) || !std::isfinite(scaling.objective_magnitude))
    throw std::invalid_argument("scaling: objective magnitude " + std::to_string(so.objective_magnitude) +
                                " (expected a positive finite number)");
  const bool multi = phases.size() > 1;
  std::map<std::string, int> used_variable_keys, used_constraint_keys;
  const auto lookup = [&](const std::map<std::string, double>& user, std::map<std::string, int>& used,
                          const std::string& phase, const std::string& name, double& magnitude) {
    for (const std::string& key : {phase + "." + name, name}) {
      const auto it = user.find(key);
      if (it != user.end()) {
        if (!(it->second > 0.0) || !std::isfinite(it->second))
          throw std::invalid_argument("scaling: magnitude of '" + key + "' is " + std::to_string(it->second) +
                                      " (expected a positive finite number)");
        magnitude = it->second;
        ++used[key];
        return true;
      }
    }
    return false;
  };
  const auto decide = [&](const std::string& phase, const std::string& name, double bounds_mag,
                          double guess_mag, bool constraint) {
    ScaleEntry e{phase.empty() ? name : phase + "." + name, 1.0, "default"};
    if (so.mode == ScalingMode::None) return e;
    if (lookup(constraint ? so.constraint_magnitudes : so.variable_magnitudes,
               constraint ? used_constraint_keys : used_variable_keys, phase, name, e.magnitude)) {
      e.source = "user";
    } else if (!constraint && so.mode == ScalingMode::Guess && guess_mag > 1e-8) {
      e.magnitude = guess_mag;
      e.source = "guess";
    } else if (bounds_mag > 0.0) {
      e.magnitude = bounds_mag;
      e.source = "bounds";
    }
    e.magnitude = std::min(std::max(e.magnitude, 1e-6), 1e6);
    return e;
  };
  (void)multi;
  for (PhaseData& ph : phases) {
    const ocp::Phase& spec = *ph.spec;
    const std::string pn = spec.name();
    const double tbounds = boundsMagnitude({spec.finalTime(), spec.initialTime()});
    const double tguess = std::max(std::fabs(x0[ph.var_offset]), std::fabs(x0[ph.var_offset + 1]));
    for (int which = 0; which < 2; ++which) {
      ScaleEntry e = decide(pn, which == 0 ? "t0" : "tf", tbounds, tguess, false);
      x_magnitude[ph.var_offset + which] = e.magnitude;
      scaling.variables.push_back(e);
    }
    std::vector<double> state_mag(ph.nx);
    for (int r = 0; r < ph.nx; ++r) {
      const auto& v = spec.states()[r];
      double gm = 0.0;
      for (int j = 0; j <= ph.M; ++j) gm = std::max(gm, std::fabs(x0[ph.stateVar(j, r)]));
      ScaleEntry e =
          decide(pn, v.name, boundsMagnitude({v.path, v.initialBounds(), v.finalBounds()}), gm, false);
      state_mag[r] = e.magnitude;
      for (int j = 0; j <= ph.M; ++j) x_magnitude[ph.stateVar(j, r)] = e.magnitude;
      scaling.variables.push_back(e);
    }
    for (int c = 0; c < ph.nu; ++c) {
      const auto& v = spec.controls()[c];
      double gm = 0.0;
      for (int j = 0; j < ph.M; ++j) gm = std::max(gm, std::fabs(x0[ph.controlVar(j, c)]));
      ScaleEntry e =
          decide(pn, v.name, boundsMagnitude({v.path, v.initialBounds(), v.finalBounds()}), gm, false);
      for (int j = 0; j < ph.M; ++j) x_magnitude[ph.controlVar(j, c)] = e.magnitude;
      scaling.variables.push_back(e);
    }
    for (int r = 0; r < ph.nx; ++r) {
      for (int j = 0; j < ph.M; ++j) g_magnitude[ph.defectRow(j, r)] = state_mag[r];
      scaling.constraints.push_back({pn + ".defect(" + spec.states()[r].name + ")", state_mag[r],
                                     so.mode == ScalingMode::None ? "default" : "state"});
    }
    for (int c = 0; c < ph.nc; ++c) {
      const auto& spec_c = spec.pathConstraints()[c];
      ScaleEntry e = decide(pn, spec_c.name, boundsMagnitude({spec_c.bounds}), 0.0, true);
      for (int j = 0; j < ph.M; ++j) g_magnitude[ph.pathRow(j, c)] = e.magnitude;
      scaling.constraints.push_back(e);
    }
  }
  for (int i = 0; i < np; ++i) {
    const auto& spec = problem.parameters()[i];
    ScaleEntry e =
        decide("", spec.name, boundsMagnitude({spec.bounds}), std::fabs(x0[param_offset + i]), false);
    x_magnitude[param_offset + i] = e.magnitude;
    scaling.variables.push_back(e);
  }
  for (int i = 0; i < nb; ++i) {
    const auto& spec = problem.boundaryConstraints()[i];
    ScaleEntry e = decide("", spec.name, boundsMagnitude({spec.bounds}), 0.0, true);
    g_magnitude[boundary_offset + i] = e.magnitude;
    scaling.constraints.push_back(e);
  }
  // A user key that matched nothing is a typo: say so.
  const auto unused = [&](const std::map<std::string, double>& user, const std::map<std::string, int>& used,
                          const std::string& kind) {
    for (const auto& [key, value] : user)
      if (!used.count(key)) {
        (void)value;
        throw std::invalid_argument("scaling: " + kind + " magnitude given for '" + key +
                                    "', which names no " + kind + " of the problem");
      }
  };
  if (so.mode != ScalingMode::None) {
    unused(so.variable_magnitudes, used_variable_keys, "variable");
    unused(so.constraint_magnitudes, used_constraint_keys, "constraint");
  }
}

void Transcription::Impl::ensureValues(const double* x) {
  if (cache_valid && std::memcmp(cached_x.data(), x, sizeof(double) * n) == 0) return;
  for (PhaseData& ph : phases) {
    z.resize(ph.nz());
    for (int j = 0; j < ph.M; ++j) {
      gather(ph, j, x, z.data());
      ph.tape->setDynamic(ph.dynamic[j]);
      ph.tape->values(z.data(), &ph.y[static_cast<std::size_t>(j) * ph.ny()]);
    }
  }
  if (endpoint) {
    z.resize(e_index.size());
    gatherEndpoint(x, z.data());
    endpoint->values(z.data(), ye.data());
  }
  cached_x.assign(x, x + n);
  cache_valid = true;
}

Transcription::Transcription(const ocp::Problem& problem, std::vector<Mesh> meshes, const ocp::Guess& guess,
                             TranscriptionOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->problem = problem;
  impl_->options = std::move(options);
  impl_->layout(std::move(meshes));
  impl_->buildBounds();
  impl_->warnAboutDefinition();
  impl_->buildGuess(guess);
  impl_->recordTapes();
  impl_->buildAssemblies();
  impl_->buildScaling();
}

Transcription::~Transcription() = default;

int Transcription::variableCount() const {
  return impl_->n;
}
int Transcription::constraintCount() const {
  return impl_->m;
}
const Eigen::VectorXd& Transcription::variableLower() const {
  return impl_->x_lower;
}
const Eigen::VectorXd& Transcription::variableUpper() const {
  return impl_->x_upper;
}
const Eigen::VectorXd& Transcription::constraintLower() const {
  return impl_->g_lower;
}
const Eigen::VectorXd& Transcription::constraintUpper() const {
  return impl_->g_upper;
}
const Eigen::VectorXd& Transcription::initialPoint() const {
  return impl_->x0;
}
void Transcription::setInitialPoint(const Eigen::VectorXd& x) {
  if (x.size() != impl_->n)
    throw std::invalid_argument("initial point has " + std::to_string(x.size()) + " entries, expected " +
                                std::to_string(impl_->n));
  impl_->x0 = x;
}

double Transcription::objective(const double* x) {
  Impl& d = *impl_;
  d.ensureValues(x);
  double f = 0.0;
  for (const PhaseData& ph : d.phases)
    for (int j = 0; j < ph.M; ++j)
      for (int q = 0; q < ph.nq; ++q)
        f += ph.quadrature[j] * ph.spec->integrals()[q].weight *
             ph.y[static_cast<std::size_t>(j) * ph.ny() + ph.nx + ph.nc + q];
  for (int i = 0; i < d.nm; ++i) f += d.problem.mayerTerms()[i].weight * d.ye[d.nb + i];
  return f;
}

std::vector<TermValue> Transcription::objectiveTerms(const double* x) {
  Impl& d = *impl_;
  d.ensureValues(x);
  std::vector<TermValue> terms;
  for (const PhaseData& ph : d.phases)
    for (int q = 0; q < ph.nq; ++q) {
      double v = 0.0;
      for (int j = 0; j < ph.M; ++j)
        v += ph.quadrature[j] * ph.y[static_cast<std::size_t>(j) * ph.ny() + ph.nx + ph.nc + q];
      const auto& spec = ph.spec->integrals()[q];
      terms.push_back({d.phases.size() > 1 ? ph.spec->name() + "." + spec.name : spec.name, spec.weight * v});
    }
  for (int i = 0; i < d.nm; ++i)
    terms.push_back({d.problem.mayerTerms()[i].name, d.problem.mayerTerms()[i].weight * d.ye[d.nb + i]});
  return terms;
}

void Transcription::objectiveGradient(const double* x, double* gradient) {
  Impl& d = *impl_;
  std::fill(gradient, gradient + d.n, 0.0);
  for (PhaseData& ph : d.phases) {
    if (ph.nq == 0) continue;
    d.z.resize(ph.nz());
    d.w.assign(ph.ny(), 0.0);
    d.grad.resize(ph.nz());
    for (int j = 0; j < ph.M; ++j) {
      d.gather(ph, j, x, d.z.data());
      ph.tape->setDynamic(ph.dynamic[j]);
      for (int q = 0; q < ph.nq; ++q)
        d.w[ph.nx + ph.nc + q] = ph.quadrature[j] * ph.spec->integrals()[q].weight;
      ph.tape->gradient(d.z.data(), d.w.data(), d.grad.data());
      const int* zi = &ph.z_index[static_cast<std::size_t>(j) * ph.nz()];
      for (int a = 0; a < ph.nz(); ++a) gradient[zi[a]] += d.grad[a];
    }
  }
  if (d.endpoint && d.nm > 0) {
    d.z.resize(d.e_index.size());
    d.gatherEndpoint(x, d.z.data());
    d.w.assign(d.nb + d.nm, 0.0);
    for (int i = 0; i < d.nm; ++i) d.w[d.nb + i] = d.problem.mayerTerms()[i].weight;
    d.grad.resize(d.e_index.size());
    d.endpoint->gradient(d.z.data(), d.w.data(), d.grad.data());
    for (std::size_t a = 0; a < d.e_index.size(); ++a) gradient[d.e_index[a]] += d.grad[a];
  }
}

void Transcription::constraints(const double* x, double* g) {
  Impl& d = *impl_;
  d.ensureValues(x);
  for (const PhaseData& ph : d.phases)
    for (int j = 0; j < ph.M; ++j) {
      const double* y = &ph.y[static_cast<std::size_t>(j) * ph.ny()];
      for (int r = 0; r < ph.nx; ++r) {
        double v = 0.0;
        for (const auto& [node, c] : ph.x_terms[j]) v += c * x[ph.stateVar(node, r)];
        g[ph.defectRow(j, r)] = v;
      }
      for (int c = 0; c < ph.nc; ++c) g[ph.pathRow(j, c)] = y[ph.nx + c];
    }
  // Y contributions to defects (a node's Y feeds several rows in the integration form).
  for (const PhaseData& ph : d.phases)
    for (int j = 0; j < ph.M; ++j) {
      const double* y = &ph.y[static_cast<std::size_t>(j) * ph.ny()];
      for (const auto& [row_node, c] : ph.f_refs[j])
        for (int r = 0; r < ph.nx; ++r) g[ph.defectRow(row_node, r)] += c * y[r];
    }
  for (int i = 0; i < d.nb; ++i) g[d.boundary_offset + i] = d.ye[i];
}

const std::vector<int>& Transcription::jacobianRows() const {
  return impl_->jacobian.rows;
}
const std::vector<int>& Transcription::jacobianCols() const {
  return impl_->jacobian.cols;
}
const std::vector<int>& Transcription::hessianRows() const {
  return impl_->hessian.rows;
}
const std::vector<int>& Transcription::hessianCols() const {
  return impl_->hessian.cols;
}

void Transcription::jacobianValues(const double* x, double* values) {
  Impl& d = *impl_;
  for (PhaseData& ph : d.phases) {
    d.z.resize(ph.nz());
    const int J = static_cast<int>(ph.tape->jacobianRows().size());
    for (int j = 0; j < ph.M; ++j) {
      d.gather(ph, j, x, d.z.data());
      ph.tape->setDynamic(ph.dynamic[j]);
      ph.tape->jacobian(d.z.data(), &d.jac_buffer[ph.jac_offset + static_cast<std::size_t>(j) * J]);
    }
  }
  if (d.endpoint) {
    d.z.resize(d.e_index.size());
    d.gatherEndpoint(x, d.z.data());
    d.endpoint->jacobian(d.z.data(), &d.jac_buffer[d.endpoint_jac_offset]);
  }
  d.jacobian.apply(d.jac_buffer, values);
}

void Transcription::hessianValues(const double* x, double objective_factor, const double* lambda,
                                  double* values) {
  Impl& d = *impl_;
  for (PhaseData& ph : d.phases) {
    d.z.resize(ph.nz());
    d.w.assign(ph.ny(), 0.0);
    const int H = static_cast<int>(ph.tape->hessianRows().size());
    if (H == 0) continue;
    for (int j = 0; j < ph.M; ++j) {
      std::fill(d.w.begin(), d.w.end(), 0.0);
      for (const auto& [row_node, c] : ph.f_refs[j])
        for (int r = 0; r < ph.nx; ++r) d.w[r] += c * lambda[ph.defectRow(row_node, r)];
      for (int c = 0; c < ph.nc; ++c) d.w[ph.nx + c] = lambda[ph.pathRow(j, c)];
      for (int q = 0; q < ph.nq; ++q)
        d.w[ph.nx + ph.nc + q] = objective_factor * ph.quadrature[j] * ph.spec->integrals()[q].weight;
      d.gather(ph, j, x, d.z.data());
      ph.tape->setDynamic(ph.dynamic[j]);
      ph.tape->hessian(d.z.data(), d.w.data(),
                       &d.hes_buffer[ph.hes_offset + static_cast<std::size_t>(j) * H]);
    }
  }
  if (d.endpoint && !d.endpoint->hessianRows().empty()) {
    d.w.assign(d.nb + d.nm, 0.0);
    for (int i = 0; i < d.nb; ++i) d.w[i] = lambda[d.boundary_offset + i];
    for (int i = 0; i < d.nm; ++i) d.w[d.nb + i] = objective_factor * d.problem.mayerTerms()[i].weight;
    d.z.resize(d.e_index.size());
    d.gatherEndpoint(x, d.z.data());
    d.endpoint->hessian(d.z.data(), d.w.data(), &d.hes_buffer[d.endpoint_hes_offset]);
  }
  d.hessian.apply(d.hes_buffer, values);
}

NlpStructure Transcription::structure() const {
  const Impl& d = *impl_;
  NlpStructure out;
  out.variables = d.n;
  out.constraints = d.m;
  const auto add = [](NlpStructure::Triplets& t, int row, int col, double value) {
    t.rows.push_back(row);
    t.cols.push_back(col);
    t.values.push_back(value);
  };
  for (const PhaseData& ph : d.phases) {
    NlpStructure::PhaseTape p;
    p.function = ph.tape.get();
    p.inputs = ph.nz();
    p.outputs = ph.ny();
    p.nodes = ph.M;
    p.z_index = ph.z_index;
    p.dynamics = ph.nd;
    for (const Eigen::VectorXd& dyn : ph.dynamic)
      p.dynamic.insert(p.dynamic.end(), dyn.data(), dyn.data() + dyn.size());
    p.objective_y.assign(static_cast<std::size_t>(ph.M) * ph.ny(), 0.0);
    // The same assembly as constraints() and objective().
    for (int j = 0; j < ph.M; ++j) {
      for (int r = 0; r < ph.nx; ++r)
        for (const auto& [node, c] : ph.x_terms[j])
          add(out.linear_x, ph.defectRow(j, r), ph.stateVar(node, r), c);
      for (int c = 0; c < ph.nc; ++c) add(p.linear_y, ph.pathRow(j, c), j * ph.ny() + ph.nx + c, 1.0);
      for (const auto& [row_node, c] : ph.f_refs[j])
        for (int r = 0; r < ph.nx; ++r) add(p.linear_y, ph.defectRow(row_node, r), j * ph.ny() + r, c);
      for (int q = 0; q < ph.nq; ++q)
        p.objective_y[static_cast<std::size_t>(j) * ph.ny() + ph.nx + ph.nc + q] =
            ph.quadrature[j] * ph.spec->integrals()[q].weight;
    }
    out.phases.push_back(std::move(p));
  }
  if (d.endpoint) {
    out.endpoint = d.endpoint.get();
    out.endpoint_index = d.e_index;
    for (int i = 0; i < d.nb; ++i) add(out.linear_endpoint, d.boundary_offset + i, i, 1.0);
    out.objective_endpoint.assign(d.nb + d.nm, 0.0);
    for (int i = 0; i < d.nm; ++i) out.objective_endpoint[d.nb + i] = d.problem.mayerTerms()[i].weight;
  }
  return out;
}

std::string Transcription::variableName(int i) const {
  const Impl& d = *impl_;
  if (i < 0 || i >= d.n) return "x[" + std::to_string(i) + "]";
  if (i >= d.param_offset) return d.problem.parameters()[i - d.param_offset].name;
  for (std::size_t p = 0; p < d.phases.size(); ++p) {
    const PhaseData& ph = d.phases[p];
    if (i >= ph.var_offset + ph.variableCount()) continue;
    const int local = i - ph.var_offset;
    const std::string ps = std::to_string(p);
    if (local == 0) return "t0[" + ps + "]";
    if (local == 1) return "tf[" + ps + "]";
    const int node = (local - 2) / (ph.nx + ph.nu), k = (local - 2) % (ph.nx + ph.nu);
    const std::string name = k < ph.nx ? ph.spec->states()[k].name : ph.spec->controls()[k - ph.nx].name;
    return name + "[" + ps + ", " + std::to_string(node) + "]";
  }
  return "x[" + std::to_string(i) + "]";
}

std::string Transcription::constraintName(int i) const {
  const Impl& d = *impl_;
  if (i < 0 || i >= d.m) return "g[" + std::to_string(i) + "]";
  if (i >= d.boundary_offset) return d.problem.boundaryConstraints()[i - d.boundary_offset].name;
  for (std::size_t p = 0; p < d.phases.size(); ++p) {
    const PhaseData& ph = d.phases[p];
    if (i >= ph.con_offset + ph.constraintCount()) continue;
    const int local = i - ph.con_offset;
    const int node = local / (ph.nx + ph.nc), k = local % (ph.nx + ph.nc);
    const std::string name =
        k < ph.nx ? "defect(" + ph.spec->states()[k].name + ")" : ph.spec->pathConstraints()[k - ph.nx].name;
    return name + "[" + std::to_string(p) + ", " + std::to_string(node) + "]";
  }
  return "g[" + std::to_string(i) + "]";
}

Eigen::VectorXd Transcription::variableScaling() const {
  if (impl_->options.scaling.mode == ScalingMode::None) return {};
  return impl_->x_magnitude.cwiseInverse();
}
Eigen::VectorXd Transcription::constraintScaling() const {
  if (impl_->options.scaling.mode == ScalingMode::None) return {};
  return impl_->g_magnitude.cwiseInverse();
}
double Transcription::objectiveScaling() const {
  return 1.0 / impl_->scaling.objective_magnitude;
}

const ocp::Problem& Transcription::problem() const {
  return impl_->problem;
}
const Mesh& Transcription::mesh(int phase) const {
  return impl_->phases.at(phase).mesh;
}
int Transcription::collocationPoints(int phase) const {
  return impl_->phases.at(phase).M;
}
int Transcription::t0Variable(int phase) const {
  return impl_->phases.at(phase).var_offset;
}
int Transcription::tfVariable(int phase) const {
  return impl_->phases.at(phase).var_offset + 1;
}
int Transcription::stateVariable(int phase, int node, int state) const {
  return impl_->phases.at(phase).stateVar(node, state);
}
int Transcription::controlVariable(int phase, int node, int control) const {
  return impl_->phases.at(phase).controlVar(node, control);
}
int Transcription::parameterVariable(int parameter) const {
  return impl_->param_offset + parameter;
}
int Transcription::defectConstraint(int phase, int node, int state) const {
  return impl_->phases.at(phase).defectRow(node, state);
}
int Transcription::pathConstraint(int phase, int node, int constraint) const {
  return impl_->phases.at(phase).pathRow(node, constraint);
}
int Transcription::boundaryConstraint(int index) const {
  return impl_->boundary_offset + index;
}
const std::vector<double>& Transcription::nodeFractions(int phase) const {
  return impl_->phases.at(phase).s;
}
const ScalingReport& Transcription::scaling() const {
  return impl_->scaling;
}
const std::vector<std::string>& Transcription::warnings() const {
  return impl_->warnings;
}

std::string ScalingReport::format() const {
  std::ostringstream os;
  os << "scaling mode: " << mode << ", objective magnitude " << objective_magnitude << "\n";
  os << "  variables (magnitude, source):\n";
  for (const auto& e : variables) os << "    " << e.name << "  " << e.magnitude << "  " << e.source << "\n";
  os << "  constraints (magnitude, source):\n";
  for (const auto& e : constraints) os << "    " << e.name << "  " << e.magnitude << "  " << e.source << "\n";
  return os.str();
}

}  // namespace crutchgait::transcription
