// A reproducible random kinematic tree (like Pinocchio's humanoidRandom) for testing algorithms and
// exporters independently of the human models: multi-step joints (rotations and translations about random
// axes, some locked), welds, frame offsets. A test fixture (crutchgait_test_support), not part of the
// library.
#pragma once

#include <Eigen/Core>
#include <random>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::testing {

using multibody::BodySpec;
using multibody::JointSpec;
using multibody::JointStepSpec;
using multibody::Mat3;
using multibody::ModelSpec;
using multibody::MotionType;
using multibody::rotationXYZ;
using multibody::Vec3;

/// n values uniform in [-scale, scale].
inline Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

inline ModelSpec randomModelSpec(unsigned seed, int bodies) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  ModelSpec spec;
  spec.name = "random" + std::to_string(seed);
  int coordinate = 0;
  for (int b = 0; b < bodies; ++b) {
    BodySpec body;
    body.name = "b" + std::to_string(b);
    body.mass = 0.5 + 2.0 * std::abs(u(rng));
    body.com = 0.3 * vec();
    const Mat3 r = rotationXYZ(vec());
    const Vec3 principal(0.05 + 0.05 * std::abs(u(rng)), 0.05 + 0.05 * std::abs(u(rng)),
                         0.05 + 0.05 * std::abs(u(rng)));
    body.inertia = r * principal.asDiagonal() * r.transpose();
    spec.bodies.push_back(body);
    JointSpec joint;
    joint.name = "j" + std::to_string(b);
    joint.child = body.name;
    joint.parent =
        b == 0 ? "ground" : "b" + std::to_string(std::uniform_int_distribution<int>(0, b - 1)(rng));
    joint.location_in_parent = 0.4 * vec();
    joint.orientation_in_parent = vec();
    joint.location_in_child = 0.1 * vec();
    joint.orientation_in_child = vec();
    const int steps = b == 0 ? 6 : (b % 5 == 4 ? 0 : 1 + static_cast<int>(std::abs(u(rng)) * 3));
    for (int s = 0; s < steps; ++s) {
      JointStepSpec step;
      step.type =
          (b == 0 && s < 3) || (s == 1 && b % 3 == 0) ? MotionType::Translation : MotionType::Rotation;
      step.axis = vec().normalized();
      if (s == 2 && b % 4 == 1) {
        step.value = u(rng);  // locked step
      } else {
        step.coordinate = "q" + std::to_string(coordinate++);
      }
      joint.steps.push_back(step);
    }
    spec.joints.push_back(joint);
  }
  return spec;
}

}  // namespace crutchgait::testing
