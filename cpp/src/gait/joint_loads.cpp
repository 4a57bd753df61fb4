#include "crutchgait/gait/joint_loads.hpp"

#include <cmath>

#include "crutchgait/multibody/joint_reactions.hpp"

namespace crutchgait::gait {

const char* const kJointLoadComponents[9] = {"fx", "fy", "fz", "mx", "my", "mz", "px", "py", "pz"};

std::string jointLoadPrefix(const multibody::JointSpec& joint, const std::string& frame) {
  return joint.name + "_on_" + joint.child + "_in_" + frame + "_";
}

TimeSeries jointLoadSeries(const multibody::Model& model, int samples) {
  TimeSeries t;
  for (const multibody::JointSpec& j : model.joints())
    for (const std::string& frame : {j.child, std::string("ground")})
      for (const char* c : kJointLoadComponents) t.names.push_back(jointLoadPrefix(j, frame) + c);
  t.values = Eigen::MatrixXd::Zero(samples, static_cast<Eigen::Index>(t.names.size()));
  return t;
}

void recordJointLoads(const multibody::Model& model, const multibody::Data<double>& data,
                      const std::vector<multibody::ExternalForce<double>>& external, TimeSeries& loads,
                      int k) {
  const std::vector<multibody::JointReaction<double>> reactions =
      multibody::jointReactions<double>(model, data, external);
  Eigen::Index column = 0;
  const auto put = [&](const Eigen::Vector3d& v) {
    loads.values.row(k).segment<3>(column) = v.transpose();
    column += 3;
  };
  for (size_t j = 0; j < reactions.size(); ++j) {
    const multibody::JointReaction<double>& r = reactions[j];
    const Eigen::Matrix3d to_child = r.child_rotation.transpose();
    put(to_child * r.force);
    put(to_child * r.moment);
    put(model.joints()[j].location_in_child);  // the joint centre is fixed in the child
    put(r.force);
    put(r.moment);
    put(r.centre);
  }
}

namespace {

/// The largest norm over the rows of three columns starting at `first`, and its row.
double largestNorm(const Eigen::MatrixXd& values, Eigen::Index first, Eigen::Index& row) {
  row = 0;
  if (values.rows() == 0) return 0.0;
  return values.middleCols<3>(first).rowwise().norm().maxCoeff(&row);
}

double ratio(double value, double reference) {
  return reference > 0.0 ? value / reference : NAN;
}

}  // namespace

std::vector<JointLoadPeak> jointLoadPeaks(const GaitResult& r) {
  std::vector<JointLoadPeak> out;
  if (r.joint_loads.empty()) return out;
  const Eigen::Index n = r.time.size();
  const double duration = n ? r.time(n - 1) - r.time(0) : 0.0;
  const auto percent = [&](Eigen::Index row) {
    return duration > 0.0 ? 100.0 * (r.time(row) - r.time(0)) / duration : 0.0;
  };
  for (const multibody::JointSpec& j : r.model.joints) {
    const int fx = r.joint_loads.column(jointLoadPrefix(j, "ground") + "fx");
    if (fx < 0) continue;
    JointLoadPeak p;
    p.joint = j.name;
    Eigen::Index at = 0;
    p.force_n = largestNorm(r.joint_loads.values, fx, at);
    p.force_percent = percent(at);
    p.moment_nm = largestNorm(r.joint_loads.values, fx + 3, at);
    p.moment_percent = percent(at);
    p.force_bw = ratio(p.force_n, r.body_weight_n);
    p.moment_bw_height = ratio(p.moment_nm, r.body_weight_n * r.body_height_m);
    out.push_back(p);
  }
  return out;
}

}  // namespace crutchgait::gait
