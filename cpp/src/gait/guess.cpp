#include "crutchgait/gait/guess.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/inverse_kinematics.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/io/storage_file.hpp"
#include "crutchgait/io/xml_text.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

namespace {

constexpr int kSamples = 120;
constexpr double kFootLift = 0.06, kCrutchLift = 0.08;
constexpr double kInjuredFootClearance = 0.08;   // m: the non-weight-bearing foot, well above the ground
constexpr double kMinStancePenetration = 0.002;  // m: a contact in stance touches the ground (a few newtons)

/// Position along the walking direction of a contact group with one swing window [a, b]: it stays where it
/// landed during stance, so the pelvis passes over it mid-stance, and moves smoothly in swing.
/// Returns (x, lift fraction in [0, 1]).
std::pair<double, double> groupTravel(const Window& swing, double s, double stride, double lead) {
  const double a = swing.start, b = swing.end;
  const double landing =
      stride * (0.5 * (b + a + 1.0)) + lead;  // stance from b to a + 1, mid-stance under the pelvis
  if (s >= b) return {landing, 0.0};
  if (s <= a) return {landing - stride, 0.0};
  const double u = (s - a) / (b - a);
  const double blend = u - std::sin(2.0 * M_PI * u) / (2.0 * M_PI);
  return {landing - stride + stride * blend, std::sin(M_PI * u)};
}

int coordinate(const multibody::Model& m, const std::string& name) {
  return m.hasCoordinate(name) ? m.coordinateIndex(name) : -1;
}

void addIfPresent(std::vector<int>& list, int index) {
  if (index >= 0) list.push_back(index);
}

/// Penetration at which a contact at rest carries `load` [N] vertically, by its contact law: a guess whose
/// contact-model forces carry the weight needs no vertical residual force to stand (fixed penetrations gave
/// 0.4 BW under the foot and 0.6 BW on the crutches for 1 BW to carry). At least kMinStancePenetration.
double penetrationForLoad(const Contact& contact, double load) {
  if (load <= 0.0) return kMinStancePenetration;
  return std::max(kMinStancePenetration, contact.law->penetrationForLoad(contact.spheres, load));
}

}  // namespace

Eigen::VectorXd staticWeightSplit(const GaitProblem& g, double s) {
  return g.pattern->staticWeightSplit(g, s);
}

namespace {

/// The non-weight-bearing foot held clear: its spheres lifted to kInjuredFootClearance by its hip, knee and
/// ankle (within the pattern's ranges of the injured leg).
void liftInjuredFoot(const GaitProblem& g, const PointInverseKinematics& ik, Eigen::VectorXd& q,
                     const Eigen::VectorXd& reference) {
  const multibody::Model& m = *g.model;
  const Contact& foot = g.injuredFoot();
  const std::string s = suffix(g.injuredSide());
  std::vector<int> free;
  for (const char* j : {"hip_flexion", "knee_angle", "ankle_angle"}) addIfPresent(free, coordinate(m, j + s));
  std::vector<PointTarget> targets;
  for (const ContactSphere& sphere : foot.spheres)
    targets.push_back(
        {sphere.point, Eigen::Vector3d(0.0, sphere.radius + kInjuredFootClearance, 0.0), {0, 1, 0}});
  ik.solve(q, free, targets, reference, 1e-3, 80);
}

}  // namespace

CycleMotion parametricMotion(const GaitProblem& g) {
  const multibody::Model& m = *g.model;
  const PointInverseKinematics ik(m);
  const double stride = g.config.gait.stride;
  const bool planar = g.sagittal;

  Eigen::VectorXd reference = m.defaultConfiguration();
  const double standing = reference[m.coordinateIndex("pelvis_ty")];
  reference[m.coordinateIndex("pelvis_ty")] = 0.95 * standing;
  auto set = [&](const std::string& name, double value) {
    if (m.hasCoordinate(name)) reference[m.coordinateIndex(name)] = value;
  };
  set("lumbar_extension", -0.15);  // crutch users lean forward
  for (const char* s : {"_r", "_l"}) {
    set(std::string("knee_angle") + s, -0.3);
    set(std::string("arm_flex") + s, 0.2);
    set(std::string("elbow_flex") + s, 0.35);
    set(std::string("arm_add") + s, -0.25);
  }
  g.pattern->guessPose(m, g.injuredSide(), reference);
  const bool injured_in_air = !g.schedule.bearsWeight(footOf(g.injuredSide()));

  CycleMotion motion;
  motion.s = Eigen::VectorXd::LinSpaced(kSamples + 1, 0.0, 1.0);
  motion.q.resize(kSamples + 1, m.nq());
  motion.grf.resize(kSamples + 1, static_cast<int>(g.contacts.contacts.size()));
  const int tx = m.coordinateIndex("pelvis_tx");
  // Each sample's inverse kinematics starts from the previous one.
  Eigen::VectorXd q = reference;
  for (int k = 0; k <= kSamples; ++k) {
    const double s = motion.s[k];
    q[tx] = stride * s;
    std::vector<int> free;
    std::vector<PointTarget> targets;
    const Eigen::VectorXd split = staticWeightSplit(g, s);
    for (int ci = 0; ci < static_cast<int>(g.contacts.contacts.size()); ++ci) {
      const Contact& c = g.contacts.contacts[ci];
      if (!g.schedule.bearsWeight(c.limb)) continue;
      const Window& swing = g.schedule.swing(c.limb).front();
      const bool crutch = c.kind == ContactKind::Crutch;
      const std::string s_ = suffix(c.side);
      const auto [x, lift] = groupTravel(swing, s, stride, 0.0);
      const double height_offset =
          lift * (crutch ? kCrutchLift : kFootLift) - penetrationForLoad(c, split[ci]);
      const int anchor = crutch ? -1 : m.pointIndex("ankle_centre" + s_);
      for (const ContactSphere& sphere : c.spheres) {
        // Feet: every sphere at its place under a flat foot whose ankle is at x; crutches: the tip at x.
        const double dx =
            crutch ? 0.0 : m.points()[sphere.point].location.x() - m.points()[anchor].location.x();
        PointTarget t{sphere.point, Eigen::Vector3d(x + dx, sphere.radius + height_offset, 0.0), {1, 1, 0}};
        if (!planar && crutch) t.target.z() = c.side == Side::Right ? 0.3 : -0.3, t.weight.z() = 1.0;
        targets.push_back(t);
      }
      if (crutch) {
        addIfPresent(free, coordinate(m, "arm_flex" + s_));
        addIfPresent(free, coordinate(m, "elbow_flex" + s_));
        if (!planar) addIfPresent(free, coordinate(m, "arm_add" + s_));
      } else {
        for (const char* j : {"hip_flexion", "knee_angle", "ankle_angle"})
          addIfPresent(free, coordinate(m, j + s_));
      }
    }
    ik.solve(q, free, targets, reference, 1e-4, 80);
    if (injured_in_air) liftInjuredFoot(g, ik, q, reference);
    motion.q.row(k) = q.transpose();
    motion.grf.row(k) = split.transpose();
  }
  return motion;
}

namespace {

/// Periodic central differences of samples over a cycle [0, 1] (the last sample repeats the first, but for
/// the forward translation, which advances by `advance`).
Eigen::MatrixXd cyclicDerivative(const Eigen::MatrixXd& v, double duration,
                                 const Eigen::RowVectorXd& advance) {
  const int n = static_cast<int>(v.rows()) - 1;  // distinct samples
  const double h = duration / n;
  Eigen::MatrixXd d(n + 1, v.cols());
  for (int k = 0; k < n; ++k) {
    const Eigen::RowVectorXd next =
        k + 1 <= n ? Eigen::RowVectorXd(v.row(k + 1)) : Eigen::RowVectorXd(v.row(1) + advance);
    const Eigen::RowVectorXd prev =
        k > 0 ? Eigen::RowVectorXd(v.row(k - 1)) : Eigen::RowVectorXd(v.row(n - 1) - advance);
    d.row(k) = (next - prev) / (2.0 * h);
  }
  d.row(n) = d.row(0);
  return d;
}

}  // namespace

ocp::Guess guessFromMotion(const GaitProblem& g, const CycleMotion& motion) {
  const multibody::Model& m = *g.model;
  const VariableLayout& l = g.layout;
  const int n = static_cast<int>(motion.s.size());
  Eigen::RowVectorXd advance = Eigen::RowVectorXd::Zero(m.nq());
  advance[m.coordinateIndex("pelvis_tx")] = g.config.gait.stride;
  GuessTrajectories t;
  t.q = motion.q;
  t.qd = cyclicDerivative(motion.q, g.duration, advance);
  t.qdd = cyclicDerivative(t.qd, g.duration, Eigen::RowVectorXd::Zero(m.nq()));
  t.jerk = cyclicDerivative(t.qdd, g.duration, Eigen::RowVectorXd::Zero(m.nq()));

  // Contact forces from the contact laws at the guessed kinematics (so the GRF states match them), and
  // torques by inverse dynamics under those forces (so the dynamics constraints hold at the samples); only
  // the residuals are left to the solver.
  const int na = static_cast<int>(g.actuated.size());
  const int nc = static_cast<int>(g.contacts.contacts.size());
  const int nr = static_cast<int>(g.root.size());
  Eigen::MatrixXd grf(n, nc), grf_x(n, nc), grf_z(n, nc), residual(n, nr);
  t.tau.resize(n, na);
  multibody::Data<double> data(m);
  ContactState<double> contact;
  const double max_torque = g.config.actuation.max_torque;
  const std::vector<ocp::Bounds> torque_bounds = g.config.actuation.type == Actuation::Mtg
                                                     ? std::vector<ocp::Bounds>(na, {-max_torque, max_torque})
                                                     : idealTorqueBounds(g.config, m);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = motion.q.row(k).transpose(), v = t.qd.row(k).transpose();
    multibody::forwardKinematics<double>(m, data, q, v, Eigen::VectorXd::Zero(m.nq()));
    evaluateContacts(m, data, g.contacts, contact);
    for (int c = 0; c < nc; ++c) {
      grf(k, c) = contact.resultant[c].y();
      grf_x(k, c) = contact.resultant[c].x();
      grf_z(k, c) = contact.resultant[c].z();
    }
    const Eigen::VectorXd tau =
        multibody::inverseDynamics<double>(m, data, q, v, t.qdd.row(k).transpose(), contact.external);
    for (int a = 0; a < na; ++a)
      t.tau(k, a) = std::clamp(tau[g.actuated[a]], torque_bounds[a].lower, torque_bounds[a].upper);
    for (int r = 0; r < nr; ++r) residual(k, r) = tau[g.root[r]];
  }
  const Eigen::MatrixXd grf_rate = cyclicDerivative(grf, g.duration, Eigen::RowVectorXd::Zero(nc));
  t.tau_rate = cyclicDerivative(t.tau, g.duration, Eigen::RowVectorXd::Zero(na));

  ocp::PhaseGuess p;
  for (int k = 0; k < n; ++k) p.time.push_back(motion.s[k] * g.duration);
  const auto& coords = m.coordinates();
  for (int i = 0; i < m.nq(); ++i) {
    setGuessColumn(p, coords[i].name, motion.q, i);
    setGuessColumn(p, coords[i].name + "_speed", t.qd, i);
    setGuessColumn(p, coords[i].name + "_accel", t.qdd, i);
  }
  std::visit([&](const auto& a) { a.guessColumns(t, p); }, g.actuation);
  // The residual controls at the guess's own inverse dynamics (Ipopt moves them inside their bounds).
  for (int r = 0; r < nr; ++r) setGuessColumn(p, coords[g.root[r]].name + "_residual", residual, r);
  for (int c = 0; c < nc; ++c) {
    const std::string& name = g.contacts.contacts[c].name;
    setGuessColumn(p, name + "_fy", grf, c);
    setGuessColumn(p, name + "_fy_rate", grf_rate, c);
    if (l.grf_x) setGuessColumn(p, name + "_fx", grf_x, c);
    if (l.grf_z) setGuessColumn(p, name + "_fz", grf_z, c);
  }
  ocp::Guess guess;
  guess.phases.push_back(p);
  return guess;
}

namespace {

/// Linear interpolation of column `c` of a table at time t (held constant beyond its ends).
double interpolate(const io::StorageTable& table, int c, double t) {
  const Eigen::VectorXd time = table.time();
  const int n = static_cast<int>(time.size());
  if (t <= time[0]) return table.values(0, c);
  if (t >= time[n - 1]) return table.values(n - 1, c);
  const int k = static_cast<int>(std::upper_bound(time.data(), time.data() + n, t) - time.data()) - 1;
  const double a = (t - time[k]) / (time[k + 1] - time[k]);
  return (1.0 - a) * table.values(k, c) + a * table.values(k + 1, c);
}

}  // namespace

namespace {

std::filesystem::path resultFolder(const std::string& file) {
  std::filesystem::path folder(file);
  if (folder.filename() == "result.json") folder = folder.parent_path();
  if (!std::filesystem::is_directory(folder))
    throw UserError("", "guess.file", "'" + file + "'", "a result folder or its result.json");
  return folder;
}

/// The variables of the forward translation, "pelvis_tx[phase, node]", in node order.
std::vector<int> forwardTranslation(const nlp::NlpIterate& it) {
  std::vector<int> out;
  for (int i = 0; i < it.variableCount(); ++i)
    if (it.variable_names[i].rfind("pelvis_tx[", 0) == 0) out.push_back(i);
  std::sort(out.begin(), out.end(),
            [&](int a, int b) { return it.variable_times[a] < it.variable_times[b]; });
  return out;
}

}  // namespace

void stretchStride(nlp::NlpIterate& it, double stride) {
  const std::vector<int> tx = forwardTranslation(it);
  if (tx.size() < 2) return;
  const double front = it.x[tx.front()], old_stride = it.x[tx.back()] - front;
  if (old_stride == stride || old_stride == 0.0) return;
  for (int i : tx) it.x[i] = (it.x[i] - front) * stride / old_stride;
}

std::optional<nlp::NlpIterate> solutionIterate(const GaitProblem& g, const std::string& file) {
  const std::filesystem::path path = resultFolder(file) / io::kNlpIterateFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  nlp::NlpIterate it = io::readNlpIterateFile(path.string());
  stretchStride(it, g.config.gait.stride);
  return it;
}

ocp::Guess solutionGuess(const GaitProblem& g, const std::string& file) {
  const std::filesystem::path folder = resultFolder(file);
  const io::StorageTable states = io::readStorageFile((folder / "states.sto").string());
  const io::StorageTable controls = io::readStorageFile((folder / "controls.sto").string());
  // The previous cycle is stretched onto this one's duration (any mesh, any duration).
  const double old_duration = states.time()[states.values.rows() - 1];
  const double stretch = g.duration / old_duration;
  ocp::PhaseGuess p;
  for (int k = 0; k < states.values.rows(); ++k) p.time.push_back(states.values(k, 0) * stretch);
  for (size_t c = 1; c < states.names.size(); ++c) {
    std::vector<double> v(states.values.rows());
    for (int k = 0; k < states.values.rows(); ++k) v[k] = states.values(k, static_cast<int>(c));
    p.columns[states.names[c]] = v;
  }
  for (size_t c = 1; c < controls.names.size(); ++c) {
    std::vector<double> v(p.time.size());
    for (size_t k = 0; k < p.time.size(); ++k)
      v[k] = interpolate(controls, static_cast<int>(c), p.time[k] / stretch);
    p.columns[controls.names[c]] = v;
  }
  // The forward translation follows this configuration's stride.
  if (auto it = p.columns.find("pelvis_tx"); it != p.columns.end()) {
    const double old_stride = it->second.back() - it->second.front();
    for (double& x : it->second) x = (x - p.columns["pelvis_tx"].front()) * g.config.gait.stride / old_stride;
  }
  ocp::Guess guess;
  guess.phases.push_back(p);
  return guess;
}

std::optional<nlp::NlpIterate> initialIterate(const GaitProblem& g, const std::string& base_dir) {
  if (g.config.guess.type != GuessType::Solution) return std::nullopt;
  return solutionIterate(g, resolveConfigPath(g.config.guess.file, base_dir));
}

namespace {

/// Every value of a motion's coordinate column is finite and, for a rotation, within one turn once in
/// radians: a larger one is degrees in a file that says inDegrees=no, or no angle at all.
void checkMotionColumn(const io::StorageTable& table, int c, const std::string& coordinate, bool rotation,
                       double to_radians, const std::string& path) {
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    const double v = table.values(r, c);
    const std::string key = "data row " + std::to_string(r + 1) + ", column '" + coordinate + "'";
    if (!std::isfinite(v)) throw UserError(path, key, io::detail::number(v), "a finite number");
    if (rotation && std::abs(to_radians * v) > 2.0 * M_PI)
      throw UserError(path, key, io::detail::number(v),
                      table.in_degrees ? "an angle within 360 degrees"
                                       : "an angle within 2 pi radians (the header says inDegrees=no; a "
                                         "file in degrees says inDegrees=yes)");
  }
}

}  // namespace

CycleMotion motionFileMotion(const GaitProblem& g, const std::string& path) {
  // A recorded motion (e.g. normal gait) preprocessed toward crutch gait as in the earlier MATLAB/GPOPS-II
  // formulation (docs/sources.md): its legs, pelvis and trunk over one cycle, the arms placed on the crutches
  // by inverse kinematics (parametric guess), and the load shared with the crutches by the static split.
  const io::StorageTable table = io::readStorageFile(path);
  CycleMotion motion = parametricMotion(g);
  const multibody::Model& m = *g.model;
  const double t0 = table.time()[0], t1 = table.time()[table.values.rows() - 1];
  std::vector<std::string> used;
  for (int i = 0; i < m.nq(); ++i) {
    const auto& coord = m.coordinates()[i];
    const int c = table.column(coord.name);
    if (c < 0 || coord.name.rfind("arm_", 0) == 0 || coord.name.rfind("elbow_", 0) == 0) continue;
    used.push_back(coord.name);
    const bool rotation = coord.type == multibody::MotionType::Rotation;
    const double scale = table.in_degrees && rotation ? M_PI / 180.0 : 1.0;
    checkMotionColumn(table, c, coord.name, rotation, scale, path);
    for (int k = 0; k < motion.s.size(); ++k)
      motion.q(k, i) = scale * interpolate(table, c, t0 + motion.s[k] * (t1 - t0));
  }
  if (used.empty()) throw UserError(path, "guess.file", "", "a column named after a coordinate of the model");
  // The motion's own forward travel is replaced by this configuration's stride.
  const int tx = m.coordinateIndex("pelvis_tx");
  for (int k = 0; k < motion.s.size(); ++k) motion.q(k, tx) = g.config.gait.stride * motion.s[k];
  return motion;
}

ocp::Guess initialGuess(const GaitProblem& g, const std::string& base_dir) {
  const std::string file = resolveConfigPath(g.config.guess.file, base_dir);
  switch (g.config.guess.type) {
    case GuessType::Solution:
      return solutionGuess(g, file);
    case GuessType::Motion:
      return guessFromMotion(g, motionFileMotion(g, file));
    case GuessType::Parametric:
      break;
  }
  return guessFromMotion(g, parametricMotion(g));
}

}  // namespace crutchgait::gait
