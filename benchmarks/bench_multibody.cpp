// Speed of the per-node multibody functions: inverse dynamics (RNEA, double) and its exact Jacobian
// d tau / d(q, qd, qdd) (CppAD tape, sparse, taped once), for the 2D, 2.5D and 3D models of the reference
// subject, plus a random tree for comparison. Prints a table; not a test.
//
//   bench_multibody [subject]   (default female_160cm_60kg)
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/multibody/inverse_dynamics_jacobian.hpp"
#include "crutchgait/testing/random_model.hpp"

using namespace crutchgait;
using multibody::Model;

namespace {

using Clock = std::chrono::steady_clock;

/// Random states inside the coordinate ranges (clipped to +-3), velocities and accelerations.
std::vector<Eigen::VectorXd> randomStates(const Model& model, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> states;
  const int n = model.nq();
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd x(3 * n);
    for (int i = 0; i < n; ++i) {
      const double lo = std::max(model.coordinates()[i].lower, -3.0);
      const double hi = std::min(model.coordinates()[i].upper, 3.0);
      x[i] = lo + (hi - lo) * u(rng);
      x[n + i] = 4.0 * u(rng) - 2.0;
      x[2 * n + i] = 10.0 * u(rng) - 5.0;
    }
    states.push_back(x);
  }
  return states;
}

/// Median over `rounds` of the mean time per call of `call(state)` cycling through the states [us].
template <class Call>
double microsecondsPerCall(const std::vector<Eigen::VectorXd>& states, int calls_per_round, Call&& call) {
  const int rounds = 7;
  std::vector<double> per_call;
  for (int r = 0; r < rounds; ++r) {
    const auto start = Clock::now();
    for (int k = 0; k < calls_per_round; ++k) call(states[k % states.size()]);
    per_call.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count() /
                       calls_per_round);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[rounds / 2];
}

/// Calls per round so that one round takes about `target_us`.
template <class Call>
int calibrate(const std::vector<Eigen::VectorXd>& states, Call&& call, double target_us) {
  int calls = 16;
  for (;;) {
    const auto start = Clock::now();
    for (int k = 0; k < calls; ++k) call(states[k % states.size()]);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    if (us > 0.2 * target_us || calls > (1 << 24))
      return std::max(16, static_cast<int>(calls * target_us / std::max(us, 1.0)));
    calls *= 4;
  }
}

volatile double sink = 0.0;  // keeps the optimiser from dropping the evaluations

void benchmark(const std::string& label, const Model& model) {
  const int n = model.nq();
  const auto states = randomStates(model, 256, 7);
  multibody::Data<double> data(model);
  auto rnea = [&](const Eigen::VectorXd& x) {
    sink = sink + multibody::inverseDynamics<double>(model, data, x.head(n), x.segment(n, n), x.tail(n))[0];
  };
  const double rnea_us = microsecondsPerCall(states, calibrate(states, rnea, 2e5), rnea);

  const auto tape_start = Clock::now();
  multibody::InverseDynamicsJacobian forward(model, multibody::JacobianMode::Forward);
  const double tape_ms = std::chrono::duration<double, std::milli>(Clock::now() - tape_start).count();
  multibody::InverseDynamicsJacobian reverse(model, multibody::JacobianMode::Reverse);
  auto timeJacobian = [&](multibody::InverseDynamicsJacobian& jacobian) {
    auto call = [&](const Eigen::VectorXd& x) {
      sink = sink + jacobian.evaluate(x.head(n), x.segment(n, n), x.tail(n))[0];
    };
    return microsecondsPerCall(states, calibrate(states, call, 2e5), call);
  };
  const double forward_us = timeJacobian(forward);
  const double reverse_us = timeJacobian(reverse);
  std::printf("%-24s %4d %5d %8.2f %8.0f %9.1f %9.1f %6d %4d/%-4d %7.1f %8.1f\n", label.c_str(), n,
              model.numLinks(), rnea_us, 1e3 * rnea_us / model.numLinks(), forward_us, reverse_us,
              forward.nonZeros(), forward.colours(), reverse.colours(), forward_us / rnea_us, tape_ms);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string subject = argc > 1 ? argv[1] : "female_160cm_60kg";
  std::printf("Inverse dynamics (RNEA, double) and its CppAD Jacobian d tau/d(q,qd,qdd); subject %s.\n",
              subject.c_str());
  std::printf("Median of 7 rounds of ~0.2 s each over 256 random states; one thread.\n\n");
  std::printf(
      "Jacobian: forward = one multi-direction pass (the default), reverse = one sweep per row colour;\n"
      "colours = forward directions / reverse sweeps; Jac/ID = forward Jacobian over one RNEA.\n\n");
  std::printf("%-24s %4s %5s %8s %8s %9s %9s %6s %9s %7s %8s\n", "model", "nq", "links", "ID [us]", "ns/link",
              "Jfwd [us]", "Jrev [us]", "nnz", "colours", "Jac/ID", "tape[ms]");
  for (const auto dimension : {biomech::Dimension::D2, biomech::Dimension::D2_5, biomech::Dimension::D3}) {
    const Model model(biomech::buildHumanModelSpec(biomech::referenceSubject(subject), dimension));
    benchmark("human " + biomech::dimensionName(dimension), model);
  }
  benchmark("random tree (14 bodies)", Model(testing::randomModelSpec(1, 14)));
  return 0;
}
