// The default static weight split of a pattern's guess (GaitPattern::staticWeightSplit).
#include <algorithm>
#include <cmath>

#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"

namespace crutchgait::gait {

namespace {

/// Share of its load that a contact carries at s: 0 in swing, 1 in mid-stance, and a smooth (C1) ramp
/// over kLoadTransfer after landing and before lift-off, so that the load passes from one contact to the
/// other during double support instead of jumping (a jump makes the guessed penetration, hence the
/// contact velocities and forces, jump too).
constexpr double kLoadTransfer = 0.05;  // fraction of the cycle

double loadWeight(const ContactSchedule& schedule, Limb limb, double s) {
  if (schedule.inSwing(limb, s)) return 0.0;
  double nearest = 1.0;
  for (const Window& w : schedule.swing(limb)) {
    const double since_landing = std::fmod(s - w.end + 2.0, 1.0);
    const double until_lift = std::fmod(w.start - s + 2.0, 1.0);
    nearest = std::min({nearest, since_landing, until_lift});
  }
  const double u = std::clamp(nearest / kLoadTransfer, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

Eigen::VectorXd GaitPattern::staticWeightSplit(const GaitProblem& g, double s) const {
  const int nc = static_cast<int>(g.contacts.contacts.size());
  const Limb injured = footOf(g.injuredSide());
  const bool injured_loaded = g.schedule.bearsWeight(injured) && !g.schedule.inSwing(injured, s);
  const double w = g.system_weight;
  double injured_share = 0.0;
  if (injured_loaded) {
    const WeightBearingConfig& wb = g.config.weight_bearing;
    injured_share =
        wb.mode == WeightBearingMode::Bounded ? 0.5 * (wb.injured_foot_min + wb.injured_foot_max) : 0.3;
    injured_share *= g.body_weight / w;
    // Crutches that move on their own (four-, two-point): the injured foot's share ramps in and out like the
    // other contacts' loads.
    if (!g.schedule.crutchesPaired()) injured_share *= loadWeight(g.schedule, injured, s);
  }
  // The other contacts by their load weights, each crutch half as much as a foot.
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nc);
  double feet = 0.0, crutches = 0.0;
  for (int c = 0; c < nc; ++c) {
    const Contact& contact = g.contacts.contacts[c];
    if (contact.limb == injured) continue;
    const bool crutch = contact.kind == ContactKind::Crutch;
    weight[c] = (crutch ? 0.5 : 1.0) * loadWeight(g.schedule, contact.limb, s);
    (crutch ? crutches : feet) += weight[c];
  }
  const double others = feet + crutches;
  if (others < 1e-12) injured_share = 1.0;
  const double rest = others > 1e-12 ? (1.0 - injured_share) / others : 0.0;
  Eigen::VectorXd split(nc);
  for (int c = 0; c < nc; ++c)
    split[c] = g.contacts.contacts[c].limb == injured ? injured_share * w : weight[c] * rest * w;
  return split;
}

}  // namespace crutchgait::gait
