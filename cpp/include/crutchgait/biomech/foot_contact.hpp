// Smooth Hunt–Crossley sphere–plane contact (Falisse et al. 2019, after Sherman et al. 2011 / Simbody's
// SmoothSphereHalfSpaceForce) against the ground plane y = 0, and the reduction of one foot's spheres to a
// wrench and a centre of pressure. C-infinity in the sphere state; templated on the scalar.
#pragma once

#include <cmath>
#include <vector>

#include "crutchgait/biomech/smooth.hpp"
#include "crutchgait/multibody/spatial.hpp"

namespace crutchgait::biomech {

using multibody::Vector3;

/// How the friction magnitude saturates with slip ratio v_r = v_slip / v_transition.
enum class FrictionSaturation {
  SmoothMin,  ///< Falisse 2019: min(v_r, 1), with the min smoothed (width kFrictionMinSmoothing)
  Tanh,       ///< tanh(v_r)
};

/// Smoothing of min(v_r, 1) in the Falisse friction law: error ≤ 0.005 (at v_r = 1).
inline constexpr double kFrictionMinSmoothing = 0.01;

/// Parameters of the smooth sphere contact; defaults: Falisse et al. 2019's 3D model (docs/sources.md).
struct SphereContactParameters {
  double stiffness = 1.0e6;          ///< E, plane-strain modulus [N/m²]
  double dissipation = 2.0;          ///< c [s/m]
  double static_friction = 0.8;      ///< μ_s
  double dynamic_friction = 0.8;     ///< μ_d
  double viscous_friction = 0.5;     ///< μ_v [s/m]
  double transition_velocity = 0.2;  ///< v_trans [m/s]
  FrictionSaturation saturation = FrictionSaturation::SmoothMin;
  // Smoothing constants of Falisse's implementation (HCContactModel.m):
  double penetration_eps = 1e-5;      ///< ε in sqrt(δ² + ε) [m²]
  double velocity_switch = 50.0;      ///< b_v [s/m]
  double penetration_switch = 300.0;  ///< b_d [1/m]
  double switch_floor = 1e-16;        ///< ε₂
  double slip_eps = 1e-5;             ///< ε in sqrt(|v_t|² + ε) [m²/s²]
};

template <class S>
struct SphereContactForce {
  Vector3<S> force = Vector3<S>::Zero();  ///< on the sphere, world frame [N]
  Vector3<S> point =
      Vector3<S>::Zero();  ///< application point, world: c − R·n + δ/2·n (midway into the overlap)
  S penetration = S(0);    ///< δ = R − y_c [m] (negative above ground)
  S normal_force = S(0);   ///< force.y()
};

/// Contact of a sphere (centre position and velocity in world, body angular velocity in world, radius) with
/// y = 0. The indentation velocity is that of the body point at the application point,
/// v_c + ω × (point − c), as in Falisse's model.
template <class S>
SphereContactForce<S> sphereContactForce(const SphereContactParameters& p, const Vector3<S>& centre,
                                         const Vector3<S>& centre_velocity,
                                         const Vector3<S>& angular_velocity, double radius) {
  using std::sqrt;
  using std::tanh;
  SphereContactForce<S> out;
  const S delta = radius - centre.y();
  out.penetration = delta;
  out.point = centre;
  out.point.y() = centre.y() - radius + 0.5 * delta;
  const Vector3<S> arm = out.point - centre;
  const Vector3<S> v = centre_velocity + angular_velocity.cross(arm);
  const S indentation_rate = -v.y();

  // Hertz force with k = E^{2/3}/2, then Hunt–Crossley dissipation and the two smooth switches.
  const double k = 0.5 * std::pow(p.stiffness, 2.0 / 3.0);
  const S smooth_depth = sqrt(delta * delta + p.penetration_eps);
  const S hertz = (4.0 / 3.0) * k * std::sqrt(radius * k) * smooth_depth * sqrt(smooth_depth);
  const S dissipative = hertz * (1.0 + 1.5 * p.dissipation * indentation_rate);
  const S velocity_gate =
      0.5 * tanh(p.velocity_switch * (indentation_rate + 1.0 / (1.5 * p.dissipation))) + 0.5 + p.switch_floor;
  const S depth_gate = 0.5 * tanh(p.penetration_switch * delta) + 0.5 + p.switch_floor;
  const S normal = velocity_gate * depth_gate * dissipative;

  // Friction opposing the tangential slip of the contact point.
  const S vx = v.x(), vz = v.z();
  const S slip = sqrt(vx * vx + vz * vz + p.slip_eps);
  const S ratio = slip / p.transition_velocity;
  const S saturation = p.saturation == FrictionSaturation::SmoothMin
                           ? smooth::min(ratio, S(1.0), kFrictionMinSmoothing)
                           : S(tanh(ratio));
  const S stribeck =
      p.dynamic_friction + 2.0 * (p.static_friction - p.dynamic_friction) / (1.0 + ratio * ratio);
  const S friction = normal * (saturation * stribeck + p.viscous_friction * slip);

  out.force = Vector3<S>(-friction * vx / slip, normal, -friction * vz / slip);
  out.normal_force = normal;
  return out;
}

/// Sphere without body rotation (ω = 0): the centre velocity is the contact-point velocity.
template <class S>
SphereContactForce<S> sphereContactForce(const SphereContactParameters& p, const Vector3<S>& centre,
                                         const Vector3<S>& centre_velocity, double radius) {
  return sphereContactForce(p, centre, centre_velocity, Vector3<S>(Vector3<S>::Zero()), radius);
}

/// COP guard: the vertical force is replaced by max(F_y, floor) smoothed over `width` before dividing.
struct CopGuard {
  double floor = 1.0;  ///< N
  double width = 0.1;  ///< N; relative COP error ≈ width²/(4·F_y²) above the floor (2.5e-5 at 10 N)
};

template <class S>
struct FootWrench {
  Eigen::Matrix<S, 6, 1> wrench;  ///< [Fx, Fy, Fz, Mx, My, Mz], world axes, moments about `reference`
  Vector3<S> centre_of_pressure;  ///< on y = 0
};

/// Resultant of one foot's sphere forces about `reference`, and the centre of pressure: the vertical-force
/// weighted mean of the application points (x, z), taken relative to their plain mean so that an unloaded
/// foot's COP falls back to the middle of its spheres. With non-negative vertical forces the COP is a
/// convex combination, i.e. inside the hull of the contact points.
template <class S>
FootWrench<S> footWrench(const std::vector<SphereContactForce<S>>& spheres, const Vector3<S>& reference,
                         const CopGuard& guard = CopGuard()) {
  FootWrench<S> out;
  out.wrench.setZero();
  Vector3<S> force = Vector3<S>::Zero(), moment = Vector3<S>::Zero(), mean_point = Vector3<S>::Zero();
  for (const auto& s : spheres) mean_point += s.point;
  if (!spheres.empty()) mean_point /= double(spheres.size());
  S weighted_x(0.0), weighted_z(0.0);
  for (const auto& s : spheres) {
    force += s.force;
    moment += (s.point - reference).cross(s.force);
    weighted_x += s.force.y() * (s.point.x() - mean_point.x());
    weighted_z += s.force.y() * (s.point.z() - mean_point.z());
  }
  out.wrench.template head<3>() = force;
  out.wrench.template tail<3>() = moment;
  const S divisor = smooth::max(force.y(), S(guard.floor), guard.width);
  out.centre_of_pressure =
      Vector3<S>(mean_point.x() + weighted_x / divisor, S(0.0), mean_point.z() + weighted_z / divisor);
  return out;
}

}  // namespace crutchgait::biomech
