// Joint loads of a gait result: every joint's reaction (multibody/joint_reactions.hpp) as the columns of
// joint_loads.sto, named as OpenSim's JointReaction analysis names them, and their peaks over the cycle.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/result.hpp"
#include "crutchgait/multibody/data.hpp"
#include "crutchgait/multibody/inverse_dynamics.hpp"

namespace crutchgait::gait {

/// The nine columns of one joint in one frame: `<joint>_on_<child>_in_<frame>_` then fx, fy, fz (force on
/// the child), mx, my, mz (moment about the joint centre), px, py, pz (the joint centre in that frame).
std::string jointLoadPrefix(const multibody::JointSpec& joint, const std::string& frame);
extern const char* const kJointLoadComponents[9];

/// Per joint (model order), its nine columns in the child body's frame, then the nine in ground; zeros.
TimeSeries jointLoadSeries(const multibody::Model& model, int samples);

/// Row `k` of `loads` from the joint reactions of the state `data` holds after inverseDynamics(...,
/// external).
void recordJointLoads(const multibody::Model& model, const multibody::Data<double>& data,
                      const std::vector<multibody::ExternalForce<double>>& external, TimeSeries& loads,
                      int k);

/// The largest resultant force and moment of a joint over the cycle, and where in it they occur.
struct JointLoadPeak {
  std::string joint;
  double force_n = 0.0, force_bw = 0.0, force_percent = 0.0;
  double moment_nm = 0.0, moment_bw_height = 0.0, moment_percent = 0.0;
};

/// Every joint's peaks from `r.joint_loads` (empty without them); in body weights (`r.body_weight_n`) and
/// body weight x height (`r.body_height_m`; NaN when unknown, a model file's run).
std::vector<JointLoadPeak> jointLoadPeaks(const GaitResult& r);

}  // namespace crutchgait::gait
