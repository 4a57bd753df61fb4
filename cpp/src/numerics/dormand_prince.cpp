#include "crutchgait/numerics/dormand_prince.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace crutchgait::numerics {

namespace {

// Butcher tableau of the Dormand–Prince 5(4) pair; b5 is the propagated (5th order) solution, e the
// difference b5 - b4 that estimates the local error.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

class Stepper {
 public:
  Stepper(const OdeFunction& f, const OdeOptions& options, OdeStatistics& statistics, int n)
      : f_(f), options_(options), stats_(statistics) {
    for (Eigen::VectorXd* k : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &stage_}) k->resize(n);
  }

  /// Advances (t, y) to `target`; false (with statistics.failure) when it cannot.
  bool advance(double& t, Eigen::VectorXd& y, double target) {
    if (!evaluatedAt(t, y)) return false;
    while (t < target) {
      if (stats_.steps + stats_.rejected >= options_.max_steps)
        return fail("step limit of " + std::to_string(options_.max_steps) + " reached at t = " + time(t));
      const bool last = t + h_ >= target;
      const double h = last ? target - t : h_;
      if (h <= 16 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t)))
        return fail("step size underflow at t = " + time(t));
      const double error = trialStep(t, y, h);
      if (!std::isfinite(error)) {
        ++stats_.rejected;
        h_ = 0.25 * h;
        continue;
      }
      if (error <= 1.0) {
        t = last ? target : t + h;
        y = y5_;
        k1_ = k7_;  // first same as last
        ++stats_.steps;
        h_ = h * std::clamp(0.9 * std::pow(error, -0.7 / 5) * std::pow(previous_error_, 0.4 / 5), 0.2, 5.0);
        previous_error_ = std::max(error, 1e-4);
      } else {
        ++stats_.rejected;
        h_ = h * std::max(0.2, 0.9 * std::pow(error, -1.0 / 5));
      }
    }
    return true;
  }

  void setInitialStep(double h) { h_ = h; }

 private:
  const OdeFunction& f_;
  const OdeOptions& options_;
  OdeStatistics& stats_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_, stage_, y5_;
  double h_ = 0.0, previous_error_ = 1e-4;
  bool have_k1_ = false;

  static std::string time(double t) { return std::to_string(t) + " s"; }

  bool fail(const std::string& why) {
    stats_.failure = why;
    return false;
  }

  void call(double t, const Eigen::VectorXd& y, Eigen::VectorXd& k) {
    f_(t, y, k);
    ++stats_.evaluations;
  }

  bool evaluatedAt(double t, const Eigen::VectorXd& y) {
    if (have_k1_) return true;
    call(t, y, k1_);
    if (!k1_.allFinite()) return fail("non-finite derivative at t = " + time(t));
    have_k1_ = true;
    return true;
  }

  /// One step of size h from (t, y): the 5th-order solution in y5_, k7_ = f(t + h, y5_); returns the
  /// scaled error norm (RMS of error / (atol + rtol max(|y|, |y5|))).
  double trialStep(double t, const Eigen::VectorXd& y, double h) {
    stage_ = y + h * a21 * k1_;
    call(t + c2 * h, stage_, k2_);
    stage_ = y + h * (a31 * k1_ + a32 * k2_);
    call(t + c3 * h, stage_, k3_);
    stage_ = y + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    call(t + c4 * h, stage_, k4_);
    stage_ = y + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    call(t + c5 * h, stage_, k5_);
    stage_ = y + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    call(t + h, stage_, k6_);
    y5_ = y + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
    call(t + h, y5_, k7_);
    const Eigen::VectorXd error = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const Eigen::ArrayXd scale =
        options_.absolute_tolerance + options_.relative_tolerance * y.array().abs().max(y5_.array().abs());
    return std::sqrt((error.array() / scale).square().mean());
  }
};

/// A first step from the derivative's size (Hairer, Nørsett & Wanner, Sec. II.4): small where y changes fast.
double initialStep(const OdeFunction& f, double t0, const Eigen::VectorXd& y0, double span,
                   const OdeOptions& options) {
  Eigen::VectorXd d(y0.size());
  f(t0, y0, d);
  const Eigen::ArrayXd scale = options.absolute_tolerance + options.relative_tolerance * y0.array().abs();
  const double d0 = std::sqrt((y0.array() / scale).square().mean());
  const double d1 = std::sqrt((d.array() / scale).square().mean());
  double h = (d0 < 1e-5 || d1 < 1e-5 || !std::isfinite(d1)) ? 1e-6 : 0.01 * d0 / d1;
  return std::min(h, span > 0 ? span : h);
}

}  // namespace

Eigen::MatrixXd integrate(const OdeFunction& f, double t0, const Eigen::VectorXd& y0,
                          const std::vector<double>& outputs, const OdeOptions& options,
                          OdeStatistics& statistics) {
  const int n = static_cast<int>(y0.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Constant(n, static_cast<int>(outputs.size()),
                                                  std::numeric_limits<double>::quiet_NaN());
  statistics = {};
  if (outputs.empty()) return out;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i] < (i == 0 ? t0 : outputs[i - 1]))
      throw std::invalid_argument("integrate: output times must be non-decreasing and >= t0");
  Stepper stepper(f, options, statistics, n);
  stepper.setInitialStep(initialStep(f, t0, y0, outputs.back() - t0, options));
  double t = t0;
  Eigen::VectorXd y = y0;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (!stepper.advance(t, y, outputs[i])) break;
    out.col(static_cast<int>(i)) = y;
  }
  return out;
}

}  // namespace crutchgait::numerics
