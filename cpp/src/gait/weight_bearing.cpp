#include "crutchgait/gait/weight_bearing.hpp"

#include <algorithm>

namespace crutchgait::gait {

namespace {

/// Trapezoid integral of v over time.
double integral(const Eigen::VectorXd& time, const Eigen::VectorXd& v) {
  double sum = 0.0;
  for (Eigen::Index k = 1; k < time.size(); ++k) sum += 0.5 * (v(k) + v(k - 1)) * (time(k) - time(k - 1));
  return sum;
}

ContactBearing bearingOf(const GaitResult& r, const ContactTrajectory& c, double stance_load_bw) {
  const Eigen::VectorXd load = c.force.col(1) / r.body_weight_n;
  const Eigen::VectorXd in_stance = (load.array() > stance_load_bw).cast<double>();
  const double duration = r.time.size() > 1 ? r.time(r.time.size() - 1) - r.time(0) : 0.0;
  const double stance_time = integral(r.time, in_stance);
  ContactBearing b;
  b.contact = c.name;
  b.role = c.role;
  b.peak_bw = load.size() ? load.maxCoeff() : 0.0;
  b.stance_percent = duration > 0.0 ? 100.0 * stance_time / duration : 0.0;
  b.mean_stance_bw =
      stance_time > 0.0 ? integral(r.time, load.cwiseProduct(in_stance).eval()) / stance_time : 0.0;
  b.impulse_bw_s = integral(r.time, load);
  return b;
}

}  // namespace

std::vector<ContactBearing> weightBearing(const GaitResult& result, double stance_load_bw) {
  std::vector<ContactBearing> out;
  if (result.time.size() < 2 || !(result.body_weight_n > 0.0)) return out;
  double total = 0.0;
  for (const ContactTrajectory& c : result.contacts) {
    out.push_back(bearingOf(result, c, stance_load_bw));
    total += std::max(out.back().impulse_bw_s, 0.0);
  }
  for (ContactBearing& b : out) b.impulse_share = total > 0.0 ? std::max(b.impulse_bw_s, 0.0) / total : 0.0;
  return out;
}

}  // namespace crutchgait::gait
