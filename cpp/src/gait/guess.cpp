#include "crutchgait/gait/guess.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/inverse_kinematics.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/io/storage_file.hpp"
#include "crutchgait/multibody.hpp"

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

struct Limb {
  std::vector<int> free;
  std::vector<std::pair<int, Eigen::Vector3d>>
      points;  ///< point, offset of its target from the limb's anchor
};

int coordinate(const multibody::Model& m, const std::string& name) {
  return m.hasCoordinate(name) ? m.coordinateIndex(name) : -1;
}

void addIfPresent(std::vector<int>& list, int index) {
  if (index >= 0) list.push_back(index);
}

/// Penetration at which a contact at rest carries `load` [N] vertically: a flat foot with all its spheres
/// equally deep (bisection on the sphere law), or a vertical crutch (k delta^1.5 = load). A guess whose
/// contact-model forces carry the weight needs no vertical residual force to stand; fixed penetrations gave
/// 0.4 BW under the foot and 0.6 BW on the crutches for 1 BW to carry. At least kMinStancePenetration in
/// stance.
double penetrationForLoad(const ContactSet& set, const Contact& contact, double load) {
  if (load <= 0.0) return kMinStancePenetration;
  if (contact.kind == "crutch")
    return std::max(kMinStancePenetration, std::pow(load / set.crutch.stiffness, 2.0 / 3.0));
  auto force = [&](double depth) {
    double total = 0.0;
    for (const ContactSphere& sphere : contact.spheres) {
      const Eigen::Vector3d centre(0.0, sphere.radius - depth, 0.0);
      total += biomech::sphereContactForce<double>(set.foot, centre, Eigen::Vector3d::Zero(), sphere.radius)
                   .normal_force;
    }
    return total;
  };
  double low = 0.0, high = 0.05;
  if (force(kMinStancePenetration) >= load) return kMinStancePenetration;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (low + high);
    (force(mid) < load ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace

namespace {

/// Share of its group's load that a contact group carries at s: 0 in swing, 1 in mid-stance, and a smooth
/// (C1) ramp over kLoadTransfer after landing and before lift-off, so that the load passes from one group to
/// the other during double support instead of jumping (a jump makes the guessed penetration, hence the
/// contact velocities and forces, jump too).
constexpr double kLoadTransfer = 0.05;  // fraction of the cycle

double groupLoadWeight(const ContactSchedule& schedule, ContactGroup group, double s) {
  if (schedule.inSwing(group, s)) return 0.0;
  const auto& windows = schedule.swing(group);
  double nearest = 1.0;
  for (const Window& w : windows) {
    const double since_landing = std::fmod(s - w.end + 2.0, 1.0);
    const double until_lift = std::fmod(w.start - s + 2.0, 1.0);
    nearest = std::min({nearest, since_landing, until_lift});
  }
  const double u = std::clamp(nearest / kLoadTransfer, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

Eigen::VectorXd staticWeightSplit(const GaitProblem& g, double s) {
  const int nc = static_cast<int>(g.contacts.contacts.size());
  Eigen::VectorXd split = Eigen::VectorXd::Zero(nc);
  const double healthy = groupLoadWeight(g.schedule, ContactGroup::HealthyFoot, s);
  const double crutches = groupLoadWeight(g.schedule, ContactGroup::Crutches, s);
  const bool injured =
      g.schedule.injured_foot_bears_weight && !g.schedule.inSwing(ContactGroup::InjuredFoot, s);
  const double w = g.system_weight;
  double injured_share = 0.0;
  if (injured) {
    const auto& wb = g.config.weight_bearing;
    injured_share = wb.mode == "bounded" ? 0.5 * (wb.injured_foot_min + wb.injured_foot_max) : 0.3;
    injured_share *= g.body_weight / w;
  }
  const double groups = healthy + crutches;
  if (groups < 1e-12) injured_share = 1.0;
  const double rest = groups > 1e-12 ? (1.0 - injured_share) / groups : 0.0;
  for (int c = 0; c < nc; ++c) {
    const Contact& contact = g.contacts.contacts[c];
    if (contact.kind == "crutch")
      split[c] = 0.5 * crutches * rest * w;
    else if (contact.role == "healthy")
      split[c] = healthy * rest * w;
    else
      split[c] = injured_share * w;
  }
  return split;
}

namespace {

/// The non-weight-bearing foot held clear: its spheres lifted to kInjuredFootClearance by its hip, knee and
/// ankle (within the problem's swing-through ranges of design section 9).
void liftInjuredFoot(const GaitProblem& g, const PointInverseKinematics& ik, Eigen::VectorXd& q,
                     const Eigen::VectorXd& reference) {
  const multibody::Model& m = *g.model;
  const Contact& foot =
      g.contacts.contacts[g.contacts.index(g.config.gait.injured_side == "right" ? "foot_r" : "foot_l")];
  const std::string s = g.config.gait.injured_side == "right" ? "_r" : "_l";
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
  const std::string inj = g.config.gait.injured_side == "right" ? "_r" : "_l";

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
  const bool injured_in_air = !g.schedule.injured_foot_bears_weight;
  if (injured_in_air) {  // held forward and flexed, inside its swing-through ranges
    set("hip_flexion" + inj, 0.35);
    set("knee_angle" + inj, -1.0);
    set("ankle_angle" + inj, 0.0);
  }

  CycleMotion motion;
  motion.s = Eigen::VectorXd::LinSpaced(kSamples + 1, 0.0, 1.0);
  motion.q.resize(kSamples + 1, m.nq());
  motion.grf.resize(kSamples + 1, static_cast<int>(g.contacts.contacts.size()));
  Eigen::VectorXd q = reference;
  const int tx = m.coordinateIndex("pelvis_tx");
  for (int k = 0; k <= kSamples; ++k) {
    const double s = motion.s[k];
    q[tx] = stride * s;
    std::vector<int> free;
    std::vector<PointTarget> targets;
    const Eigen::VectorXd split = staticWeightSplit(g, s);
    for (int ci = 0; ci < static_cast<int>(g.contacts.contacts.size()); ++ci) {
      const Contact& c = g.contacts.contacts[ci];
      if (c.role == "injured" && injured_in_air) continue;
      const Window& swing = g.schedule.swing(c.group).front();
      const bool crutch = c.kind == "crutch";
      const std::string s_ = c.side == "right" ? "_r" : "_l";
      const auto [x, lift] = groupTravel(swing, s, stride, 0.0);
      const double height_offset =
          lift * (crutch ? kCrutchLift : kFootLift) - penetrationForLoad(g.contacts, c, split[ci]);
      const int anchor = crutch ? -1 : m.pointIndex("ankle_centre" + s_);
      for (const ContactSphere& sphere : c.spheres) {
        // Feet: every sphere at its place under a flat foot whose ankle is at x; crutches: the tip at x.
        const double dx =
            crutch ? 0.0 : m.points()[sphere.point].location.x() - m.points()[anchor].location.x();
        PointTarget t{sphere.point, Eigen::Vector3d(x + dx, sphere.radius + height_offset, 0.0), {1, 1, 0}};
        if (!planar && crutch) t.target.z() = c.side == "right" ? 0.3 : -0.3, t.weight.z() = 1.0;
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
  const Eigen::MatrixXd qd = cyclicDerivative(motion.q, g.duration, advance);
  const Eigen::MatrixXd qdd = cyclicDerivative(qd, g.duration, Eigen::RowVectorXd::Zero(m.nq()));
  const Eigen::MatrixXd jerk = cyclicDerivative(qdd, g.duration, Eigen::RowVectorXd::Zero(m.nq()));

  // Contact forces from the contact laws at the guessed kinematics (so the GRF states match them), and
  // torques by inverse dynamics under those forces (so the dynamics constraints hold at the samples); only
  // the residuals are left to the solver.
  const int na = static_cast<int>(g.actuated.size());
  const int nc = static_cast<int>(g.contacts.contacts.size());
  const int nr = static_cast<int>(g.root.size());
  Eigen::MatrixXd tau(n, na), grf(n, nc), grf_x(n, nc), grf_z(n, nc), residual(n, nr);
  multibody::Data<double> data(m);
  ContactState<double> contact;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = motion.q.row(k).transpose(), v = qd.row(k).transpose();
    multibody::forwardKinematics<double>(m, data, q, v, Eigen::VectorXd::Zero(m.nq()));
    evaluateContacts(m, data, g.contacts, contact);
    for (int c = 0; c < nc; ++c) {
      grf(k, c) = contact.resultant[c].y();
      grf_x(k, c) = contact.resultant[c].x();
      grf_z(k, c) = contact.resultant[c].z();
    }
    const Eigen::VectorXd t =
        multibody::inverseDynamics<double>(m, data, q, v, qdd.row(k).transpose(), contact.external);
    for (int a = 0; a < na; ++a)
      tau(k, a) = std::clamp(t[g.actuated[a]], -g.config.actuation.max_torque, g.config.actuation.max_torque);
    for (int r = 0; r < nr; ++r) residual(k, r) = t[g.root[r]];
  }
  const Eigen::MatrixXd grf_rate = cyclicDerivative(grf, g.duration, Eigen::RowVectorXd::Zero(nc));
  const Eigen::MatrixXd tau_rate = cyclicDerivative(tau, g.duration, Eigen::RowVectorXd::Zero(na));

  ocp::PhaseGuess p;
  for (int k = 0; k < n; ++k) p.time.push_back(motion.s[k] * g.duration);
  auto column = [&](const std::string& name, const Eigen::MatrixXd& values, int j) {
    p.columns[name] = std::vector<double>(n);
    for (int k = 0; k < n; ++k) p.columns[name][k] = values(k, j);
  };
  const auto& coords = m.coordinates();
  for (int i = 0; i < m.nq(); ++i) {
    column(coords[i].name, motion.q, i);
    column(coords[i].name + "_speed", qd, i);
    column(coords[i].name + "_accel", qdd, i);
    if (l.jerk >= 0) column(coords[i].name + "_jerk", jerk, i);
  }
  for (int a = 0; a < na; ++a) {
    const std::string& name = coords[g.actuated[a]].name;
    if (l.tau_state >= 0 || l.tau_control >= 0) column(name + "_torque", tau, a);
    if (l.tau_rate >= 0) column(name + "_torque_rate", tau_rate, a);
    if (l.activation_positive >= 0) {
      std::vector<double> pos(n), neg(n);
      for (int k = 0; k < n; ++k) {
        const double theta = motion.q(k, g.actuated[a]), omega = qd(k, g.actuated[a]);
        const double up = biomech::mtgTorque<double>(g.mtg[a], 1.0, 0.0, theta, omega).active_positive;
        const double down = -biomech::mtgTorque<double>(g.mtg[a], 0.0, 1.0, theta, omega).active_negative;
        pos[k] = std::clamp(std::max(tau(k, a), 0.0) / std::max(up, 1e-6), 0.02, 1.0);
        neg[k] = std::clamp(std::max(-tau(k, a), 0.0) / std::max(down, 1e-6), 0.02, 1.0);
      }
      p.columns[name + "_activation_pos"] = pos;
      p.columns[name + "_activation_neg"] = neg;
    }
  }
  // The residual controls at the guess's own inverse dynamics (Ipopt moves them inside their bounds).
  for (int r = 0; r < nr; ++r) column(coords[g.root[r]].name + "_residual", residual, r);
  for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
    column(g.contacts.contacts[c].name + "_fy", grf, static_cast<int>(c));
    column(g.contacts.contacts[c].name + "_fy_rate", grf_rate, static_cast<int>(c));
    if (l.grf_x >= 0) column(g.contacts.contacts[c].name + "_fx", grf_x, static_cast<int>(c));
    if (l.grf_z >= 0) column(g.contacts.contacts[c].name + "_fz", grf_z, static_cast<int>(c));
  }
  ocp::Guess guess;
  guess.phases.push_back(p);
  return guess;
}

namespace {

std::string resolvePath(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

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

ocp::Guess solutionGuess(const GaitProblem& g, const std::string& file) {
  std::filesystem::path folder(file);
  if (folder.filename() == "result.json") folder = folder.parent_path();
  if (!std::filesystem::is_directory(folder))
    throw std::invalid_argument("guess.file: '" + file + "' is not a result folder (or its result.json)");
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

CycleMotion motionFileMotion(const GaitProblem& g, const std::string& path) {
  // A recorded motion (e.g. normal gait) preprocessed toward crutch gait as in the reference framework: its
  // legs, pelvis and trunk over one cycle, the arms placed on the crutches by inverse kinematics (parametric
  // guess), and the load shared with the crutches by the static split.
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
    const double scale =
        table.in_degrees && coord.type == multibody::MotionType::Rotation ? M_PI / 180.0 : 1.0;
    for (int k = 0; k < motion.s.size(); ++k)
      motion.q(k, i) = scale * interpolate(table, c, t0 + motion.s[k] * (t1 - t0));
  }
  if (used.empty())
    throw std::invalid_argument("guess.file: '" + path +
                                "' has no column named after a coordinate of the model");
  // The motion's own forward travel is replaced by this configuration's stride.
  const int tx = m.coordinateIndex("pelvis_tx");
  for (int k = 0; k < motion.s.size(); ++k) motion.q(k, tx) = g.config.gait.stride * motion.s[k];
  return motion;
}

ocp::Guess initialGuess(const GaitProblem& g, const std::string& base_dir) {
  if (g.config.guess.type == "solution") return solutionGuess(g, resolvePath(g.config.guess.file, base_dir));
  if (g.config.guess.type == "motion")
    return guessFromMotion(g, motionFileMotion(g, resolvePath(g.config.guess.file, base_dir)));
  return guessFromMotion(g, parametricMotion(g));
}

}  // namespace crutchgait::gait
