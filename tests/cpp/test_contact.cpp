// Smooth switches, foot–ground sphere contact (Falisse et al. 2019 form), foot wrench and centre of
// pressure, crutch–ground axial contact (the earlier formulation's law; docs/sources.md): literature
// magnitudes, physical sanity and first/second derivatives through CppAD against finite differences.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "crutchgait/biomech/crutch_contact.hpp"
#include "crutchgait/biomech/foot_contact.hpp"
#include "derivative_check.hpp"

using namespace crutchgait::biomech;
using crutchgait::testing::checkDerivatives;
using crutchgait::testing::DerivativeTolerance;
using V3 = Eigen::Vector3d;

namespace {

template <class S>
Vector3<S> vec(const std::vector<S>& x, std::size_t at) {
  return Vector3<S>(x[at], x[at + 1], x[at + 2]);
}

template <class S>
void append(std::vector<S>& out, const Vector3<S>& v) {
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

SphereContactForce<double> sphere(const SphereContactParameters& p, double height, double vy = 0.0,
                                  double vx = 0.0, double radius = 0.032) {
  return sphereContactForce<double>(p, V3(0.1, height, 0.0), V3(vx, vy, 0.0), radius);
}

}  // namespace

TEST_CASE("smooth switches stay within their documented errors and are C-infinity") {
  for (double eps : {1e-3, 1e-2}) {
    for (double x = -1.0; x <= 1.0; x += 1e-3) {
      CHECK(smooth::abs(x, eps) >= std::abs(x));
      CHECK(smooth::abs(x, eps) - std::abs(x) <= eps + 1e-15);
      CHECK(smooth::positivePart(x, eps) > 0.0);
      CHECK(smooth::positivePart(x, eps) - std::max(0.0, x) <= 0.5 * eps + 1e-15);
      CHECK(smooth::max(x, 0.3, eps) - std::max(x, 0.3) <= 0.5 * eps + 1e-15);
      CHECK(smooth::max(x, 0.3, eps) >= std::max(x, 0.3));
      CHECK(std::min(x, 0.3) - smooth::min(x, 0.3, eps) <= 0.5 * eps + 1e-15);
      CHECK(smooth::min(x, 0.3, eps) <= std::min(x, 0.3));
    }
    CHECK(smooth::positivePart(0.0, eps) == doctest::Approx(0.5 * eps));
    CHECK(smooth::positivePart(1.0, eps) - 1.0 == doctest::Approx(eps * eps / 4).epsilon(1e-3));
  }
  CHECK(smooth::step(0.0, 0.1) == 0.5);
  CHECK(1.0 - smooth::step(0.4, 0.1) < 3.4e-4);
  CHECK(smooth::step(-0.2, 0.1) < 1.8e-2);
  CHECK(smooth::pow1p5(0.04) == doctest::Approx(0.008));
  for (double x0 : {-0.02, 0.0, 0.003}) {
    checkDerivatives(
        [](const auto& x) {
          using S = typename std::decay_t<decltype(x)>::value_type;
          return std::vector<S>{smooth::abs(x[0], 1e-2),
                                smooth::positivePart(x[0], 1e-2),
                                smooth::positivePartSlope(x[0], 1e-2),
                                smooth::max(x[0], x[1], 1e-2),
                                smooth::min(x[0], x[1], 1e-2),
                                smooth::step(x[0] - x[1], 1e-2)};
        },
        {x0, 0.001}, DerivativeTolerance{1e-7, 1e-5, 1.0, true});
  }
}

TEST_CASE("sphere contact: Hertz magnitudes of Falisse et al. 2019's 3D parameters") {
  const SphereContactParameters p;  // E = 1e6, R = 0.032: F ≈ 8.43e4·δ^{3/2}
  CHECK(sphere(p, 0.032 - 0.013).normal_force == doctest::Approx(130.0).epsilon(0.01));
  CHECK(sphere(p, 0.032 - 0.028).normal_force == doctest::Approx(400.0).epsilon(0.01));
  // Deep in contact the ε-smoothing of δ fades and F/δ^{3/2} → (4/3)·k·sqrt(R·k), k = E^{2/3}/2 = 5000.
  const double delta = 0.05;
  CHECK(sphere(p, 0.032 - delta).normal_force / std::pow(delta, 1.5) ==
        doctest::Approx(4.0 / 3.0 * 5000 * std::sqrt(0.032 * 5000)).epsilon(0.01));
  // Application point midway into the overlap; force on the sphere points up.
  const auto s = sphere(p, 0.02);
  CHECK(s.penetration == doctest::Approx(0.012));
  CHECK(s.point.y() == doctest::Approx(-0.006));
  CHECK(s.force.y() > 0.0);
}

TEST_CASE("sphere contact: no force above ground, stiffening with penetration, damping sign") {
  const SphereContactParameters p;
  for (double clearance : {0.03, 0.05, 0.2, 1.0}) {
    CAPTURE(clearance);
    const auto s = sphere(p, 0.032 + clearance, -0.5, 1.0);
    CHECK(s.force.norm() < 1e-4);
  }
  CHECK(sphere(p, 0.032 + 0.015).force.norm() < 0.05);  // the smooth switch leaks < 0.05 N at 1.5 cm
  double previous = 0.0, previous_slope = 0.0;
  for (double delta = 0.0; delta <= 0.05; delta += 5e-4) {
    const double f = sphere(p, 0.032 - delta).normal_force;
    CHECK(f > previous);
    if (delta > 0.005) CHECK(f - previous > previous_slope * 0.999);  // convex in δ once in contact
    previous_slope = f - previous;
    previous = f;
  }
  const double h = 0.032 - 0.015;
  const double at_rest = sphere(p, h).normal_force;
  CHECK(sphere(p, h, -0.1).normal_force == doctest::Approx(at_rest * (1 + 1.5 * 2.0 * 0.1)).epsilon(1e-3));
  CHECK(sphere(p, h, 0.1).normal_force == doctest::Approx(at_rest * (1 - 1.5 * 2.0 * 0.1)).epsilon(1e-3));
  // Separating faster than 1/(1.5c) the dissipative force would pull: the switch cuts it to ≈ 0.
  CHECK(std::abs(sphere(p, h, 0.5).normal_force) < 1e-3 * at_rest);
}

TEST_CASE("sphere contact friction opposes slip, saturates at μ and vanishes for rolling") {
  SphereContactParameters p;
  const double h = 0.032 - 0.015;
  const auto still = sphere(p, h);
  CHECK(std::abs(still.force.x()) < 1e-12);
  CHECK(std::abs(still.force.z()) < 1e-12);
  for (double vx : {-1.0, -0.05, 0.01, 0.3, 2.0}) {
    CAPTURE(vx);
    const auto s = sphereContactForce<double>(p, V3(0.0, h, 0.0), V3(vx, 0.0, 0.5 * vx), 0.032);
    CHECK(s.force.x() * vx < 0.0);
    CHECK(s.force.z() * vx < 0.0);
    const double slip = std::sqrt(1.25 * vx * vx + p.slip_eps);
    const double tangential = std::hypot(s.force.x(), s.force.z());
    CHECK(tangential <= s.normal_force * (p.dynamic_friction + p.viscous_friction * slip) * 1.0001);
  }
  // Past the transition velocity: μ_d·F_n + μ_v·v_slip·F_n (Falisse: min(v_r, 1) = 1, μ_s = μ_d).
  const auto fast = sphere(p, h, 0.0, 1.0);
  const double slip = std::sqrt(1.0 + p.slip_eps);
  CHECK(-fast.force.x() == doctest::Approx(fast.normal_force * (0.8 + 0.5 * slip)).epsilon(1e-4));
  // Below it the friction grows linearly with slip (min(v_r, 1) = v_r).
  const auto slow = sphere(p, h, 0.0, 0.05);
  CHECK(-slow.force.x() ==
        doctest::Approx(slow.normal_force * (0.8 * std::sqrt(0.0025 + p.slip_eps) / 0.2 + 0.5 * 0.05))
            .epsilon(2e-3));
  // Rolling without slip: centre velocity ω × (c − point), so the contact point is still.
  const V3 omega(0.0, 0.0, -3.0);
  const V3 centre(0.0, h, 0.0);
  const auto base = sphereContactForce<double>(p, centre, V3::Zero(), 0.032);
  const V3 rolling_velocity = -omega.cross(base.point - centre);
  const auto rolling = sphereContactForce<double>(p, centre, rolling_velocity, omega, 0.032);
  CHECK(std::abs(rolling.force.x()) < 1e-9);
  CHECK(rolling.normal_force == doctest::Approx(base.normal_force));
  // The tanh saturation option obeys the same bounds and direction.
  p.saturation = FrictionSaturation::Tanh;
  const auto t = sphere(p, h, 0.0, 0.2);
  CHECK(-t.force.x() ==
        doctest::Approx(t.normal_force *
                        (0.8 * std::tanh(std::sqrt(0.04 + 1e-5) / 0.2) + 0.5 * std::sqrt(0.04 + 1e-5)) * 0.2 /
                        std::sqrt(0.04 + 1e-5))
            .epsilon(1e-9));
}

TEST_CASE("sphere contact derivatives through CppAD (first and second order)") {
  SphereContactParameters falisse;
  SphereContactParameters tanh_law;
  tanh_law.saturation = FrictionSaturation::Tanh;
  // [centre, velocity, angular velocity]: in contact and sliding, grazing (δ ≈ 0), slip ≈ 0, v_r ≈ 1,
  // separating near the velocity switch.
  const std::vector<std::vector<double>> states = {{0.1, 0.015, 0.02, 0.3, -0.1, 0.05, 0.5, -1.0, 2.0},
                                                   {0.0, 0.032, 0.0, 0.05, 0.02, 0.0, 0.0, 0.0, 1.0},
                                                   {0.2, 0.02, -0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                                                   {0.0, 0.02, 0.0, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0},
                                                   {0.0, 0.025, 0.0, 0.1, 0.33, 0.0, 0.0, 0.0, 0.0}};
  for (const SphereContactParameters* p : {&falisse, &tanh_law}) {
    for (const auto& x0 : states) {
      CAPTURE(x0[1]);
      CAPTURE(x0[3]);
      checkDerivatives(
          [&](const auto& x) {
            using S = typename std::decay_t<decltype(x)>::value_type;
            const auto c = sphereContactForce<S>(*p, vec(x, 0), vec(x, 3), vec(x, 6), 0.032);
            std::vector<S> out;
            append(out, c.force);
            append(out, c.point);
            return out;
          },
          x0, DerivativeTolerance{1e-7, 1e-4, 1.0, true});
    }
  }
}

TEST_CASE("foot wrench: resultant, moment about any point, COP inside the contact hull") {
  const SphereContactParameters p;
  // The 6 right-foot spheres of Falisse et al. 2019's 3D model placed under a flat foot, with random
  // heights/velocities.
  const std::vector<V3> layout = {{0.0019, 0.0, -0.0038}, {0.1484, 0.0, -0.0287}, {0.1330, 0.0, 0.0516},
                                  {0.0662, 0.0, 0.0264},  {0.2400, 0.0, -0.0188}, {0.2250, 0.0, 0.0619}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> depth(-0.01, 0.02), speed(-0.2, 0.2);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<SphereContactForce<double>> spheres;
    double min_x = 1e9, max_x = -1e9, min_z = 1e9, max_z = -1e9;
    for (const V3& at : layout) {
      const V3 centre = at + V3(1.0, 0.032 - depth(rng), 0.1);
      spheres.push_back(sphereContactForce<double>(p, centre, V3(speed(rng), speed(rng), speed(rng)), 0.032));
      min_x = std::min(min_x, spheres.back().point.x());
      max_x = std::max(max_x, spheres.back().point.x());
      min_z = std::min(min_z, spheres.back().point.z());
      max_z = std::max(max_z, spheres.back().point.z());
    }
    const V3 a(1.1, 0.05, 0.12), b(0.7, -0.3, 0.4);
    const FootWrench<double> wa = footWrench<double>(spheres, a), wb = footWrench<double>(spheres, b);
    V3 force = V3::Zero(), moment_a = V3::Zero();
    double fy = 0.0, fx_weighted = 0.0, fz_weighted = 0.0;
    for (const auto& s : spheres) {
      force += s.force;
      moment_a += (s.point - a).cross(s.force);
      fy += s.force.y();
      fx_weighted += s.force.y() * s.point.x();
      fz_weighted += s.force.y() * s.point.z();
    }
    CHECK((wa.wrench.head<3>() - force).norm() < 1e-9);
    CHECK((wa.wrench.tail<3>() - moment_a).norm() < 1e-9);
    // Moment transport: M_b = M_a + (a − b) × F.
    CHECK((wb.wrench.tail<3>() - (moment_a + (a - b).cross(force))).norm() < 1e-9);
    CHECK(wa.centre_of_pressure.y() == 0.0);
    if (fy > 10.0) {
      CHECK(wa.centre_of_pressure.x() >= min_x - 1e-9);
      CHECK(wa.centre_of_pressure.x() <= max_x + 1e-9);
      CHECK(wa.centre_of_pressure.z() >= min_z - 1e-9);
      CHECK(wa.centre_of_pressure.z() <= max_z + 1e-9);
      CHECK(wa.centre_of_pressure.x() == doctest::Approx(fx_weighted / fy).epsilon(1e-5));
      CHECK(wa.centre_of_pressure.z() == doctest::Approx(fz_weighted / fy).epsilon(1e-4));
    }
  }
  // Unloaded foot: the COP falls back to the middle of the spheres instead of dividing by ~0.
  std::vector<SphereContactForce<double>> lifted;
  V3 mean = V3::Zero();
  for (const V3& at : layout) {
    lifted.push_back(sphereContactForce<double>(p, at + V3(0.0, 0.2, 0.0), V3::Zero(), 0.032));
    mean += lifted.back().point / double(layout.size());
  }
  const auto w = footWrench<double>(lifted, V3::Zero());
  CHECK(std::abs(w.centre_of_pressure.x() - mean.x()) < 1e-6);
  CHECK(std::abs(w.centre_of_pressure.z() - mean.z()) < 1e-6);
}

TEST_CASE("foot wrench and COP derivatives through CppAD") {
  const SphereContactParameters p;
  const std::vector<V3> layout = {{0.0, 0.0, 0.0}, {0.15, 0.0, -0.03}, {0.13, 0.0, 0.05}};
  // Foot origin and velocity (3 + 3): all three spheres move with it.
  for (double lift : {-0.01, 0.0, 0.004}) {
    CAPTURE(lift);
    checkDerivatives(
        [&](const auto& x) {
          using S = typename std::decay_t<decltype(x)>::value_type;
          std::vector<SphereContactForce<S>> spheres;
          for (std::size_t i = 0; i < layout.size(); ++i) {
            const Vector3<S> offset(S(layout[i].x()), S(0.032 + 0.004 * double(i)), S(layout[i].z()));
            spheres.push_back(sphereContactForce<S>(p, Vector3<S>(vec(x, 0) + offset), vec(x, 3), 0.032));
          }
          const FootWrench<S> w = footWrench<S>(spheres, Vector3<S>(S(0.05), S(0.0), S(0.0)));
          std::vector<S> out(w.wrench.data(), w.wrench.data() + 6);
          out.push_back(w.centre_of_pressure.x());
          out.push_back(w.centre_of_pressure.z());
          return out;
        },
        {0.3, lift - 0.01, 0.1, 0.05, -0.02, 0.01}, DerivativeTolerance{1e-7, 1e-4, 1.0, true});
  }
}

TEST_CASE("crutch contact: reference law k·δ^{3/2} + c·δ^{3/2}·δ̇ along the crutch axis") {
  const CrutchContactParameters p;  // k = 45000, c = 50000
  const V3 tip(0.5, -0.02, 0.3), axis_point(0.6, 0.37, 0.32);
  const V3 axis = (axis_point - tip).normalized();
  const auto rest = crutchContactForce<double>(p, tip, V3::Zero(), axis_point);
  const double delta = 0.5 * (0.02 + std::sqrt(0.02 * 0.02 + 1e-6));  // smoothed penetration
  CHECK(rest.penetration == doctest::Approx(delta).epsilon(1e-12));
  CHECK(std::abs(rest.penetration - 0.02) < 2e-5);
  CHECK(rest.magnitude == doctest::Approx(45000 * std::pow(delta, 1.5)).epsilon(1e-4));
  CHECK((rest.axis - axis).norm() < 1e-12);
  CHECK(rest.force.cross(axis).norm() < 1e-9 * rest.magnitude);
  CHECK(rest.force.dot(axis) > 0.0);
  // Pressing in at 0.1 m/s adds c·δ^{3/2}·δ̇.
  const auto pressing = crutchContactForce<double>(p, tip, V3(0.0, -0.1, 0.0), axis_point);
  CHECK(pressing.penetration_rate == doctest::Approx(0.1).epsilon(1e-3));
  CHECK(pressing.magnitude ==
        doctest::Approx(std::pow(delta, 1.5) * (45000 + 50000 * pressing.penetration_rate)).epsilon(1e-4));
  // Configurable constants.
  CrutchContactParameters stiff = p;
  stiff.stiffness = 90000;
  CHECK(crutchContactForce<double>(stiff, tip, V3::Zero(), axis_point).magnitude ==
        doctest::Approx(2 * rest.magnitude).epsilon(1e-4));
}

TEST_CASE("crutch contact: never pulls, nothing above ground, stiffens with depth, no friction by default") {
  const CrutchContactParameters p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> height(-0.05, 0.05), velocity(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const V3 tip(0.0, height(rng), 0.0);
    const auto c = crutchContactForce<double>(p, tip, V3(velocity(rng), velocity(rng), velocity(rng)),
                                              V3(0.1, 0.4, 0.05));
    CHECK(c.magnitude >= 0.0);
    CHECK(c.force.dot(c.axis) >= 0.0);
    CHECK(c.friction_force.norm() == 0.0);
  }
  // Withdrawing fast from deep penetration: the damping term would pull; the clamp holds it at ≈ 0.
  const auto pulling = crutchContactForce<double>(p, V3(0, -0.02, 0), V3(0, 2.0, 0), V3(0, 0.4, 0));
  CHECK(pulling.magnitude >= 0.0);
  CHECK(pulling.magnitude < 1e-3 * 45000 * std::pow(0.02, 1.5));
  for (double clearance : {0.015, 0.05, 0.3}) {
    CAPTURE(clearance);
    const auto above = crutchContactForce<double>(p, V3(0, clearance, 0), V3(0, -1.0, 0), V3(0, 0.4, 0));
    CHECK(above.magnitude < 3.2e-3);  // 45000·(ε²/(4·clearance))^{3/2}
  }
  double previous = -1.0;
  for (double depth = -0.01; depth <= 0.06; depth += 1e-3) {
    const double m = crutchContactForce<double>(p, V3(0, -depth, 0), V3::Zero(), V3(0, 0.4, 0)).magnitude;
    CHECK(m > previous);
    previous = m;
  }
}

TEST_CASE("crutch contact: optional tanh friction opposes horizontal slip, bounded by μ·F_y") {
  CrutchContactParameters p;
  p.friction = 0.8;
  const V3 tip(0.0, -0.01, 0.0), axis_point(0.05, 0.4, 0.0);
  for (double vx : {-0.5, -0.004, 0.02, 1.0}) {
    CAPTURE(vx);
    const auto c = crutchContactForce<double>(p, tip, V3(vx, 0.0, -vx), axis_point);
    CHECK(c.friction_force.x() * vx < 0.0);
    CHECK(c.friction_force.z() * vx > 0.0);
    CHECK(c.friction_force.y() == 0.0);
    CHECK(c.friction_force.norm() <= 0.8 * c.axial_force.y() * (1 + 1e-12));
    CHECK((c.force - c.axial_force - c.friction_force).norm() < 1e-12);
  }
  const auto sliding = crutchContactForce<double>(p, tip, V3(1.0, 0.0, 0.0), axis_point);
  CHECK(-sliding.friction_force.x() == doctest::Approx(0.8 * sliding.axial_force.y()).epsilon(1e-6));
}

TEST_CASE("crutch contact derivatives through CppAD (first and second order)") {
  CrutchContactParameters with_friction;
  with_friction.friction = 0.8;
  CrutchContactParameters plain;
  // [tip, tip velocity, axis point]: loaded, at the surface, above ground, withdrawing near the clamp.
  const std::vector<std::vector<double>> states = {{0.3, -0.02, 0.1, 0.05, -0.1, 0.02, 0.35, 0.38, 0.12},
                                                   {0.0, 0.0, 0.0, 0.01, -0.05, 0.0, 0.0, 0.4, 0.0},
                                                   {0.0, 0.01, 0.0, 0.2, -0.3, 0.0, 0.1, 0.4, 0.0},
                                                   {0.0, -0.02, 0.0, 0.0, 0.9, 0.0, 0.0, 0.4, 0.0}};
  for (const CrutchContactParameters* p : {&plain, &with_friction}) {
    for (const auto& x0 : states) {
      CAPTURE(x0[1]);
      CAPTURE(x0[4]);
      checkDerivatives(
          [&](const auto& x) {
            using S = typename std::decay_t<decltype(x)>::value_type;
            const auto c = crutchContactForce<S>(*p, vec(x, 0), vec(x, 3), vec(x, 6));
            std::vector<S> out;
            append(out, c.force);
            out.push_back(c.magnitude);
            return out;
          },
          x0, DerivativeTolerance{1e-7, 1e-4, 1.0, true});
    }
  }
}
