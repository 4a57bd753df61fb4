// Names of patient weakness: every MTG generator ("knee_angle_r:extension") also answers to its muscle group,
// `<joint>_<direction>_<side>` after the model's joint and the generator's direction (knee_extension_r,
// hip_abduction_l, ankle_plantarflexion_r, shoulder_flexion_r, back_flexion). Generators whose direction is
// only a sign ("positive", "negative": lumbar bending and rotation, arm rotation, pronation-supination) are
// named after their coordinate instead (lumbar_bending_positive, arm_rot_negative_r), as are two generators
// of one joint that would share a name.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/multibody/model.hpp"

namespace crutchgait::gait {

struct WeaknessGroup {
  std::string name;       ///< knee_extension_r
  std::string generator;  ///< knee_angle_r:extension
};

/// The group of every generator of `pairs` on `model`, in generator order.
std::vector<WeaknessGroup> weaknessGroups(const multibody::Model& model,
                                          const std::vector<biomech::MtgPair>& pairs);

/// The groups of the model a configuration builds, for its actuated coordinates (whatever its actuation
/// type: the MTG generators it would have).
std::vector<WeaknessGroup> weaknessGroupsFor(const GaitConfig& config, const std::string& base_dir = ".");

/// A weakness table keyed by group or generator names, keyed by generator names. Throws
/// crutchgait::UserError naming the key `actuation.weakness.<name>` for a name that is neither (with the
/// closest known name), and for a generator given twice (by both of its names).
std::map<std::string, double> generatorWeakness(const std::vector<WeaknessGroup>& groups,
                                                const std::map<std::string, double>& weakness);

}  // namespace crutchgait::gait
