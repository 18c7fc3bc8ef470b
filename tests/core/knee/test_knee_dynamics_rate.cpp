// (6a'-c') for a varying flexion rate (MODEL.md §4): the constant-rate limit,
// and agreement with the balance laws evaluated by finite differences of the
// mass centre's path and the angular momentum (independent of the formulas).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/knee/knee_kinematics.hpp"

namespace kneering {
namespace {

TEST(KneeDynamicsRate, ReducesToConstantRateAtZeroAlpha) {
  const KneeGeometry g;
  const CalfLoads ring{0.3, -0.2, 0.05};
  for (KneeJoint j : {KneeJoint::Pin, KneeJoint::Bio})
    for (double deg : {0.0, 17.0, 45.0, 90.0, 133.0})
      for (double w : {-7.0, 0.0, 1.57, 14.0}) {
        LegBody body;
        body.omega = w;
        const KneeForces a = inverse_dynamics(j, deg_to_rad(deg), g, body, ring);
        const KneeForces b = inverse_dynamics(j, FlexionState{deg_to_rad(deg), w, 0.0}, g, LegBody{}, ring, 0.4);
        EXPECT_DOUBLE_EQ(a.f_n, b.f_n);
        EXPECT_DOUBLE_EQ(a.f_theta, b.f_theta);
        EXPECT_DOUBLE_EQ(a.tau_a, b.tau_a);  // I_G does not enter at alpha = 0
      }
}

// A synthetic flexion theta(t) = 1 + 0.8 sin(5 t) rad (omega up to 4 rad/s,
// alpha up to 20 rad/s^2) with the calf's mass centre at p = r(theta) e_r.
struct Trajectory {
  KneeJoint joint;
  KneeGeometry g;
  double theta(double t) const { return 1.0 + 0.8 * std::sin(5 * t); }
  double omega(double t) const { return 4.0 * std::cos(5 * t); }
  double alpha(double t) const { return -20.0 * std::sin(5 * t); }
  Eigen::Vector2d p(double t, double r0) const {
    const double th = theta(t), r = r0 + (joint == KneeJoint::Bio ? model3_h(th, g.a) : 0.0);
    return r * Eigen::Vector2d(std::cos(th), std::sin(th));
  }
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(KneeDynamicsRate, MatchesFiniteDifferencesOfMomentumAndAngularMomentum) {
  const LegBody body;
  const double m = body.m, I_G = 0.06, d = 1e-4, d2 = 1e-5;
  const CalfLoads ring{0.3, -0.2, 0.05};
  const Eigen::Vector2d gravity(0, m * body.g);  // along +e2
  for (KneeJoint j : {KneeJoint::Pin, KneeJoint::Bio}) {
    const Trajectory tr{j, KneeGeometry{}};
    auto p = [&](double t) { return tr.p(t, body.r0); };
    auto v = [&](double t) -> Eigen::Vector2d { return (p(t + d2) - p(t - d2)) / (2 * d2); };
    // Angular momentum about C_i: the point mass plus the spin of I_G at omega.
    auto H = [&](double t) { return m * cross(p(t), v(t)) + I_G * tr.omega(t); };
    for (double t : {0.05, 0.3, 0.71, 1.2}) {
      const double th = tr.theta(t);
      const KneeForces k = inverse_dynamics(j, FlexionState{th, tr.omega(t), tr.alpha(t)}, tr.g, body, ring, I_G);
      const Eigen::Vector2d acc = (p(t + d) - 2 * p(t) + p(t - d)) / (d * d);
      const Eigen::Vector2d er(std::cos(th), std::sin(th)), et(-std::sin(th), std::cos(th));
      // m a = gravity + f_n e_r + f_theta e_theta + ring.
      const Eigen::Vector2d tissue = m * acc - gravity;
      EXPECT_NEAR(k.f_n, tissue.dot(er) - ring.f_rr, 1e-5) << t;
      EXPECT_NEAR(k.f_theta, tissue.dot(et) - ring.f_rtheta, 1e-5) << t;
      // dH/dt = tau_g + tau_a + tau_r with tau_g = (p x m g e2) . k.
      const double dH = (H(t + d) - H(t - d)) / (2 * d), tau_g = cross(p(t), gravity);
      EXPECT_NEAR(k.tau_a, dH - tau_g - ring.tau_r, 1e-5) << t;
      EXPECT_GT(std::abs(tr.alpha(t)) * (m * body.r0 * body.r0 + I_G), 0.1);  // alpha matters here
    }
  }
}

TEST(KneeDynamicsRate, RefusesBadRates) {
  const KneeGeometry g;
  const LegBody b;
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, FlexionState{0.5, 101.0, 0.0}, g, b), InvalidInput);
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, FlexionState{0.5, 1.0, NAN}, g, b), InvalidInput);
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, FlexionState{0.5, 1.0, 0.0}, g, b, {}, -0.1), InvalidInput);
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, FlexionState{deg_to_rad(151), 1.0, 0.0}, g, b), InvalidInput);
}

}  // namespace
}  // namespace kneering
