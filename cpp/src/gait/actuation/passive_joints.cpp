#include "crutchgait/gait/actuation/passive_joints.hpp"

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/config.hpp"

namespace crutchgait::gait {

std::vector<PassiveJoint> passiveJointsFor(const GaitConfig& config, const std::vector<std::string>& names) {
  if (!config.actuation.passive_torques) return {};
  const biomech::PassiveLimitSet set = biomech::loadPassiveLimitSet(mtgFilePath("passive_limits_predsim"));
  std::vector<PassiveJoint> joints;
  for (const std::string& name : names) {
    PassiveJoint joint;
    joint.damping = set.damping;
    if (const biomech::PassiveLimitParameters* row = set.find(name)) joint.limits = *row;
    joints.push_back(joint);
  }
  return joints;
}

}  // namespace crutchgait::gait
