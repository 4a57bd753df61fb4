// Crutch–ground contact of the earlier MATLAB/GPOPS-II formulation (docs/sources.md): a force along the
// crutch axis whose magnitude k·δ^{3/2} + c·δ^{3/2}·δ̇ follows the tip's vertical penetration δ and its
// rate, never pulling; optionally a tanh friction on the tip's horizontal slip. Ground plane y = 0;
// templated on the scalar.
#pragma once

#include <cmath>

#include "crutchgait/biomech/smooth.hpp"
#include "crutchgait/multibody/spatial.hpp"

namespace crutchgait::biomech {

using multibody::Vector3;

struct CrutchContactParameters {
  double stiffness = 45000.0;  ///< k [N/m^{3/2}] (reference value)
  double damping = 50000.0;    ///< c [N·s/m^{5/2}] (reference value)
  /// Width of the smooth positive part giving δ from the tip height: δ = 0.5 mm with the tip at y = 0,
  /// 1.7e-5 m with it 1.5 cm above (force 3.1e-3 N there with the defaults).
  double penetration_smoothing = 1e-3;  ///< m
  /// Width of the no-pull clamp on (k + c·δ̇), relative to k: relative force error ≤ (w/k)²/4 = 2.5e-5
  /// at rest; the force is exactly ≥ 0 because δ^{3/2} ≥ 0 multiplies a strictly positive factor.
  double no_pull_smoothing = 1e-2;
  double friction = 0.0;            ///< μ of the optional tangential term (0 = off)
  double friction_velocity = 0.01;  ///< v0 [m/s] of tanh(|v_t|/v0)
  double slip_smoothing = 1e-4;     ///< m/s, in |v_t| ≈ sqrt(|v_t|² + ε²)
};

template <class S>
struct CrutchContactForce {
  Vector3<S> force;           ///< on the crutch at the tip, world [N]: axial + tangential
  Vector3<S> axial_force;     ///< along the axis (tip → axis point)
  Vector3<S> friction_force;  ///< horizontal, zero when friction = 0
  Vector3<S> axis;            ///< unit vector from the tip toward the axis point
  S penetration;              ///< δ ≥ 0 [m]
  S penetration_rate;         ///< δ̇, compression positive [m/s]
  S magnitude;                ///< axial force magnitude ≥ 0 [N]
};

/// tip, axis_point: world positions of the crutch tip and of the point up the shaft (0.4 m in the models);
/// tip_velocity: world velocity of the tip.
template <class S>
CrutchContactForce<S> crutchContactForce(const CrutchContactParameters& p, const Vector3<S>& tip,
                                         const Vector3<S>& tip_velocity, const Vector3<S>& axis_point) {
  using std::sqrt;
  using std::tanh;
  CrutchContactForce<S> out;
  const Vector3<S> along = axis_point - tip;
  out.axis = along / sqrt(along.squaredNorm());

  // δ = smooth max(0, −y_tip); δ̇ is its exact time derivative, so it vanishes with δ above ground.
  const S depth = -tip.y();
  out.penetration = smooth::positivePart(depth, p.penetration_smoothing);
  out.penetration_rate = smooth::positivePartSlope(depth, p.penetration_smoothing) * (-tip_velocity.y());
  const S factor =
      smooth::positivePart(p.stiffness + p.damping * out.penetration_rate, p.no_pull_smoothing * p.stiffness);
  out.magnitude = smooth::pow1p5(out.penetration) * factor;
  out.axial_force = out.magnitude * out.axis;

  out.friction_force = Vector3<S>::Zero();
  if (p.friction > 0.0) {
    const S vx = tip_velocity.x(), vz = tip_velocity.z();
    const S slip = sqrt(vx * vx + vz * vz + p.slip_smoothing * p.slip_smoothing);
    const S normal = out.axial_force.y();
    const S scale = -p.friction * normal * tanh(slip / p.friction_velocity) / slip;
    out.friction_force.x() = scale * vx;
    out.friction_force.z() = scale * vz;
  }
  out.force = out.axial_force + out.friction_force;
  return out;
}

}  // namespace crutchgait::biomech
