#include "crutchgait/gait/actuation/mtg.hpp"

#include <algorithm>
#include <filesystem>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/actuation/weakness_groups.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/result.hpp"
#include "crutchgait/io/paths.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

namespace {

const char* const kDirections[2] = {"_pos", "_neg"};

}  // namespace

void MtgActuation::declareStates(VariableDeclarer& d) const {
  if (!s_.activation_dynamics) return;
  for (const char* direction : kDirections)
    for (int k = 0; k < s_.na(); ++k) d.state(s_.actuatedName(k) + "_activation" + direction, {0.0, 1.0});
}

void MtgActuation::declareControls(VariableDeclarer& d) const {
  declareAccelerationControls(s_, d);
  const std::string drive = s_.activation_dynamics ? "_excitation" : "_activation";
  for (const char* direction : kDirections)
    for (int k = 0; k < s_.na(); ++k) d.control(s_.actuatedName(k) + drive + direction, {0.0, 1.0});
}

void MtgActuation::guessColumns(const GuessTrajectories& t, ocp::PhaseGuess& guess) const {
  // Activations that produce the guess's inverse-dynamics torques (each direction on its own generator),
  // and, with activation dynamics, excitations equal to them.
  const int n = static_cast<int>(t.q.rows());
  for (int k = 0; k < s_.na(); ++k) {
    const int i = s_.actuated[k];
    std::vector<double> pos(n), neg(n);
    for (int j = 0; j < n; ++j) {
      const double theta = t.q(j, i), omega = t.qd(j, i);
      const double up = biomech::mtgTorque<double>(s_.mtg[k], 1.0, 0.0, theta, omega).active_positive;
      const double down = -biomech::mtgTorque<double>(s_.mtg[k], 0.0, 1.0, theta, omega).active_negative;
      pos[j] = std::clamp(std::max(t.tau(j, k), 0.0) / std::max(up, 1e-6), 0.02, 1.0);
      neg[j] = std::clamp(std::max(-t.tau(j, k), 0.0) / std::max(down, 1e-6), 0.02, 1.0);
    }
    const std::string& name = s_.actuatedName(k);
    guess.columns[name + "_activation_pos"] = pos;
    guess.columns[name + "_activation_neg"] = neg;
    if (s_.activation_dynamics) {
      guess.columns[name + "_excitation_pos"] = pos;
      guess.columns[name + "_excitation_neg"] = neg;
    }
  }
}

void MtgActuation::prepareResult(GaitResult& r, int samples) const {
  // Activations by generator name ("knee_angle_r:extension"), as the plots expect.
  std::vector<std::string> activations, parts;
  for (const biomech::MtgPair& pair : s_.mtg) {
    activations.push_back(pair.positive.name);
    activations.push_back(pair.negative.name);
  }
  for (int k = 0; k < s_.na(); ++k)
    for (const char* part : {":active_positive", ":active_negative", ":passive"})
      parts.push_back(s_.actuatedName(k) + part);
  r.activations = {activations, Eigen::MatrixXd::Zero(samples, static_cast<int>(activations.size()))};
  r.mtg_components = {parts, Eigen::MatrixXd::Zero(samples, static_cast<int>(parts.size()))};
}

void MtgActuation::recordSample(int j, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd, GaitResult& r) const {
  for (int k = 0; k < s_.na(); ++k) {
    const int i = s_.actuated[k];
    const double ap = activation(x, u, k), an = activation(x, u, s_.na() + k);
    const auto t = biomech::mtgTorque<double>(s_.mtg[k], ap, an, q[i], qd[i]);
    r.activations.values(j, 2 * k) = ap;
    r.activations.values(j, 2 * k + 1) = an;
    r.mtg_components.values(j, 3 * k) = t.active_positive;
    r.mtg_components.values(j, 3 * k + 1) = t.active_negative;
    r.mtg_components.values(j, 3 * k + 2) = t.passive;
  }
}

std::string mtgFilePath(const std::string& name) {
  return io::modelsDirectory() + "/mtg/" + name + ".toml";
}

namespace {

/// Body height and sex of the configured subject (the MTG sets are scaled by weight x height).
std::pair<double, Sex> strengthSubject(const GaitConfig& config) {
  if (!config.model.file.empty())
    throw UserError::problem(
        "", "actuation.mtg_set",
        "with a model file, the MTG sets cannot be scaled: they are scaled by body height, "
        "which a model file does not state (use model.subject)");
  if (config.model.subject == "custom") return {config.model.height, config.model.sex};
  const biomech::Subject s = biomech::referenceSubject(config.model.subject);
  return {s.height_m, s.sex};
}

}  // namespace

std::vector<biomech::MtgPair> mtgPairsFor(const GaitConfig& config, const multibody::Model& model,
                                          const std::vector<int>& actuated, double body_mass) {
  const auto [height, sex] = strengthSubject(config);
  const biomech::SubjectScaling scaling{body_mass, height};
  const std::string first =
      config.actuation.mtg_set == "default" ? "anderson2007_young_" + nameOf(sex) : config.actuation.mtg_set;
  std::vector<biomech::MtgSet> sets;
  for (const std::string& name : {first, std::string("gymnast_whole_body"), std::string("generic")}) {
    if (!sets.empty() && name == first) continue;
    if (!std::filesystem::exists(mtgFilePath(name)))
      throw UserError(
          "", "actuation.mtg_set", "'" + name + "'",
          "an MTG parameter set in " + io::modelsDirectory() + "/mtg (no file " + mtgFilePath(name) + ")");
    sets.push_back(biomech::loadMtgSet(mtgFilePath(name), scaling));
  }
  std::vector<const biomech::MtgSet*> priority;
  for (const auto& s : sets) priority.push_back(&s);
  const biomech::PassiveLimitSet limits = biomech::loadPassiveLimitSet(mtgFilePath("passive_limits_predsim"));
  std::vector<std::string> names;
  for (int i : actuated) names.push_back(model.coordinates()[i].name);
  std::vector<biomech::MtgPair> pairs = biomech::assembleMtgPairs(names, priority, &limits);
  if (!config.actuation.passive_torques)
    for (biomech::MtgPair& pair : pairs) {
      pair.limits.reset();
      pair.damping = 0.0;
      pair.generator_passive = false;
    }
  biomech::applyWeakness(pairs, generatorWeakness(weaknessGroups(model, pairs), config.actuation.weakness));
  return pairs;
}

}  // namespace crutchgait::gait
