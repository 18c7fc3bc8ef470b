// Inverse dynamics (6a-c) as corrected in MODEL.md §4.
//
// Signs. f_n, f_theta are the tissue forces on the calf along e_r (away from
// the knee along the calf) and e_theta (direction of flexion); tau_a is the net
// joint torque about k (positive in the sense of flexion). The subject is
// seated, gravity along +e2, so at theta = 0 (leg straight out along e1) gravity
// acts along +e_theta and at theta = 90 deg (leg hanging) along +e_r.
//   theta = 0:  f_n = -m r w^2 < 0 (the tissues pull the swinging calf toward
//               the knee: centripetal); f_theta = -m g (+ 2 m r' w, bio) < 0
//               (they hold the leg up); tau_a = -m g r (+ 2 m r r' w) < 0
//               (the torque holds the leg against gravity, i.e. extends).
//   theta = 90: f_n = -m r w^2 - m g (+ m r'') < 0 (they carry the weight of
//               the hanging leg too); f_theta = 2 m r' w: 0 for the pin, > 0 for
//               the bio-joint (Coriolis); tau_a = 2 m r r' w: 0 for the pin,
//               > 0 for the bio-joint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/knee/knee_kinematics.hpp"

namespace kneering {
namespace {

const KneeGeometry kGeom;
const LegBody kBody;  // m = 3.62 kg, r0 = 0.2453 m, g = 9.81, omega = 1.57

TEST(InverseDynamics, SlowFlexionIsTheStaticBalance) {
  LegBody slow = kBody;
  for (double w : {1e-3, 1e-5, 0.0}) {
    slow.omega = w;
    for (KneeJoint j : {KneeJoint::Pin, KneeJoint::Bio})
      for (double deg = 0; deg <= 150; deg += 10) {
        const double t = deg_to_rad(deg);
        const KneeForces f = inverse_dynamics(j, t, kGeom, slow);
        const double mg = slow.m * slow.g;
        // Static: tissues cancel gravity, the torque cancels its moment m g r cos t.
        // The dynamic terms are O(w^2): m (r + |h''|) w^2 < 1.1 w^2 N in (6a),
        // 2 m |h'| w^2 < 0.2 w^2 in (6b), 2 m r |h'| w^2 < 0.06 w^2 in (6c).
        const double tol = 2 * w * w + 1e-12;
        EXPECT_NEAR(f.f_n, -mg * std::sin(t), tol) << deg;
        EXPECT_NEAR(f.f_theta, -mg * std::cos(t), tol) << deg;
        EXPECT_NEAR(f.tau_a, -mg * f.r * std::cos(t), tol) << deg;
      }
  }
}

TEST(InverseDynamics, PinHasNoCoriolisTerms) {
  for (double deg = 0; deg <= 150; deg += 5) {
    const double t = deg_to_rad(deg);
    const KneeForces f = inverse_dynamics(KneeJoint::Pin, t, kGeom, kBody);
    EXPECT_EQ(f.r, kBody.r0);
    EXPECT_EQ(f.rdot, 0.0);
    EXPECT_EQ(f.rddot, 0.0);
    const double mg = kBody.m * kBody.g, w = kBody.omega;
    // Only the centripetal term survives in (6a); (6b), (6c) are static.
    EXPECT_NEAR(f.f_n, -kBody.m * kBody.r0 * w * w - mg * std::sin(t), 1e-12) << deg;
    EXPECT_NEAR(f.f_theta, -mg * std::cos(t), 1e-12) << deg;
    EXPECT_NEAR(f.tau_a, -mg * kBody.r0 * std::cos(t), 1e-12) << deg;
  }
}

TEST(InverseDynamics, BioJointFollowsThreeAandB) {
  for (double deg = 0; deg <= 150; deg += 15) {
    const double t = deg_to_rad(deg), w = kBody.omega, a = kGeom.a;
    const KneeForces f = inverse_dynamics(KneeJoint::Bio, t, kGeom, kBody);
    EXPECT_NEAR(f.r, kBody.r0 + model3_h(t, a), 1e-15);
    EXPECT_NEAR(f.rdot, model3_h_d1(t, a) * w, 1e-15);       // (3a)
    EXPECT_NEAR(f.rddot, model3_h_d2(t, a) * w * w, 1e-15);  // (3b)
    // r(t) along the motion theta = w t: rdot and rddot are its time derivatives.
    const double dt = 1e-5;
    const auto r_at = [&](double time) { return inverse_dynamics(KneeJoint::Bio, t + w * time, kGeom, kBody).r; };
    if (deg > 0 && deg < 150) {
      EXPECT_NEAR(f.rdot, (r_at(dt) - r_at(-dt)) / (2 * dt), 1e-9) << deg;
      EXPECT_NEAR(f.rddot, (r_at(dt) - 2 * f.r + r_at(-dt)) / (dt * dt), 1e-4) << deg;
    }
  }
}

TEST(InverseDynamics, CorrectedSixBandSixCHoldAsBalances) {
  // Residuals of the printed-corrected balances with the solved unknowns.
  const CalfLoads ring{0.3, -0.7, 0.05};
  for (double deg = 0; deg <= 150; deg += 10) {
    const double t = deg_to_rad(deg), w = kBody.omega, m = kBody.m, g = kBody.g;
    const KneeForces f = inverse_dynamics(KneeJoint::Bio, t, kGeom, kBody, ring);
    const double r6a = m * (f.rddot - f.r * w * w) - (m * g * std::sin(t) + f.f_n + ring.f_rr);
    const double r6b = 2 * m * f.rdot * w - (m * g * std::cos(t) + f.f_theta + ring.f_rtheta);
    const double r6c = 2 * m * f.r * f.rdot * w - (m * g * f.r * std::cos(t) + f.tau_a + ring.tau_r);
    EXPECT_NEAR(r6a, 0, 1e-12) << deg;
    EXPECT_NEAR(r6b, 0, 1e-12) << deg;
    EXPECT_NEAR(r6c, 0, 1e-12) << deg;
  }
}

TEST(InverseDynamics, SignsAtZeroAndNinetyDegrees) {
  for (KneeJoint j : {KneeJoint::Pin, KneeJoint::Bio}) {
    const KneeForces z = inverse_dynamics(j, 0.0, kGeom, kBody);
    EXPECT_LT(z.f_n, 0);
    EXPECT_LT(z.f_theta, 0);
    EXPECT_LT(z.tau_a, 0);
    const KneeForces n = inverse_dynamics(j, kPi / 2, kGeom, kBody);
    EXPECT_LT(n.f_n, 0);
    if (j == KneeJoint::Pin) {
      EXPECT_NEAR(n.f_theta, 0, 1e-12);
      EXPECT_NEAR(n.tau_a, 0, 1e-12);
    } else {
      EXPECT_GT(n.f_theta, 0);
      EXPECT_GT(n.tau_a, 0);
    }
  }
  // Pin at 0: f_n = -m r0 w^2 = -2.1888 N, f_theta = -m g = -35.512 N, tau_a = -m g r0 = -8.711 N m.
  const KneeForces z = inverse_dynamics(KneeJoint::Pin, 0.0, kGeom, kBody);
  EXPECT_NEAR(z.f_n, -3.62 * 0.2453 * 1.57 * 1.57, 1e-12);
  EXPECT_NEAR(z.f_theta, -3.62 * 9.81, 1e-12);
  EXPECT_NEAR(z.tau_a, -3.62 * 9.81 * 0.2453, 1e-12);
}

TEST(InverseDynamics, RingLoadsShiftTheUnknownsByMinusThemselves) {
  const CalfLoads ring{1.25, -0.5, 0.075};
  for (KneeJoint j : {KneeJoint::Pin, KneeJoint::Bio})
    for (double deg = 0; deg <= 150; deg += 10) {
      const double t = deg_to_rad(deg);
      const KneeForces without = inverse_dynamics(j, t, kGeom, kBody);
      const KneeForces with = inverse_dynamics(j, t, kGeom, kBody, ring);
      EXPECT_NEAR(with.f_n - without.f_n, -ring.f_rr, 1e-13);
      EXPECT_NEAR(with.f_theta - without.f_theta, -ring.f_rtheta, 1e-13);
      EXPECT_NEAR(with.tau_a - without.tau_a, -ring.tau_r, 1e-14);
      // Linear: twice the loads, twice the shift.
      const KneeForces twice = inverse_dynamics(j, t, kGeom, kBody, {2 * ring.f_rr, 2 * ring.f_rtheta, 2 * ring.tau_r});
      EXPECT_NEAR(twice.f_n - without.f_n, 2 * (with.f_n - without.f_n), 1e-13);
      EXPECT_NEAR(twice.f_theta - without.f_theta, 2 * (with.f_theta - without.f_theta), 1e-13);
      EXPECT_NEAR(twice.tau_a - without.tau_a, 2 * (with.tau_a - without.tau_a), 1e-14);
    }
}

TEST(InverseDynamics, ScalesWithMassAndReversesCoriolisWithOmega) {
  LegBody heavy = kBody, back = kBody;
  heavy.m *= 2;
  back.omega = -kBody.omega;
  const double t = deg_to_rad(60);
  const KneeForces f = inverse_dynamics(KneeJoint::Bio, t, kGeom, kBody);
  const KneeForces h = inverse_dynamics(KneeJoint::Bio, t, kGeom, heavy);
  EXPECT_NEAR(h.f_n, 2 * f.f_n, 1e-12);
  EXPECT_NEAR(h.f_theta, 2 * f.f_theta, 1e-12);
  EXPECT_NEAR(h.tau_a, 2 * f.tau_a, 1e-12);
  // 2 m r' w = 2 m h' w^2 is even in w: extension at the same rate gives the same loads.
  const KneeForces b = inverse_dynamics(KneeJoint::Bio, t, kGeom, back);
  EXPECT_NEAR(b.f_theta, f.f_theta, 1e-12);
  EXPECT_NEAR(b.tau_a, f.tau_a, 1e-12);
  EXPECT_NEAR(b.rdot, -f.rdot, 1e-15);
}

TEST(InverseDynamicsInput, RefusesBadValues) {
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, deg_to_rad(151), kGeom, kBody), InvalidInput);
  EXPECT_THROW(inverse_dynamics(KneeJoint::Bio, std::nan(""), kGeom, kBody), InvalidInput);
  LegBody bad = kBody;
  bad.m = 0;
  EXPECT_THROW(inverse_dynamics(KneeJoint::Pin, 0.1, kGeom, bad), InvalidInput);
  try {
    inverse_dynamics(KneeJoint::Pin, 0.1, kGeom, kBody, {std::nan(""), 0, 0});
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("f_rr"), std::string::npos) << e.what();
  }
  EXPECT_THROW(inverse_dynamics(KneeJoint::Pin, 0.1, kGeom, kBody, {0, std::numeric_limits<double>::infinity(), 0}),
               InvalidInput);
  EXPECT_THROW(inverse_dynamics(KneeJoint::Pin, 0.1, kGeom, kBody, {0, 0, std::nan("")}), InvalidInput);
  EXPECT_EQ(knee_joint_from_string("bio"), KneeJoint::Bio);
  EXPECT_EQ(knee_joint_from_string("pin"), KneeJoint::Pin);
  EXPECT_THROW(knee_joint_from_string("ball"), InvalidInput);
}

}  // namespace
}  // namespace kneering
