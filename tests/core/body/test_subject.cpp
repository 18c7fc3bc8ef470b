// Subjects (MODEL.md §9): the reference subject maps to the paper's numbers
// bit for bit, and a scaled subject follows the scaling laws (lengths with k,
// loads with M, r0 with H, I_G with M H^2), each against a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "kneering/body/subject.hpp"
#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/design/assessment.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/knee/knee_kinematics.hpp"

namespace kneering {
namespace {

TEST(Subject, ReferenceMapsToTheDefaultsBitForBit) {
  const Subject s;
  const KneeGeometry g0, g = subject_knee(g0, s);
  EXPECT_EQ(g.r1, g0.r1);
  EXPECT_EQ(g.r2, g0.r2);
  EXPECT_EQ(g.a, g0.a);
  EXPECT_EQ(g.b_e, g0.b_e);
  EXPECT_EQ(g.x0, g0.x0);
  EXPECT_EQ(g.theta_t, g0.theta_t);
  const LegBody b0, b = subject_body(b0, s);
  EXPECT_EQ(b.m, 3.62);
  EXPECT_EQ(b.r0, 0.2453);
  EXPECT_EQ(b.g, b0.g);
  EXPECT_EQ(b.omega, b0.omega);
  EXPECT_EQ(subject_inertia(0.0512, s), 0.0512);
}

// The whole review of the Table 4 ring on the bio knee with the reference
// subject equals the review without a subject, every number bitwise.
TEST(Subject, ReferenceSubjectReproducesTheAssessmentExactly) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  AssessOptions o;
  for (int deg = 0; deg <= 120; deg += 20) o.thetas.push_back(deg_to_rad(deg));
  const DesignAssessment plain = assess_design(d, o);
  const Subject s;
  RingDesign ds = d;
  ds.knee_geometry = subject_knee(d.knee_geometry, s);
  AssessOptions os = o;
  os.body = subject_body(o.body, s);
  const DesignAssessment scaled = assess_design(ds, os);
  ASSERT_TRUE(plain.solved() && scaled.solved());
  ASSERT_EQ(plain.rows.size(), scaled.rows.size());
  for (size_t i = 0; i < plain.rows.size(); ++i) {
    EXPECT_EQ(plain.rows[i].Xe, scaled.rows[i].Xe);
    EXPECT_EQ(plain.rows[i].von_mises_max, scaled.rows[i].von_mises_max);
    EXPECT_EQ(plain.rows[i].with_ring.tau_a, scaled.rows[i].with_ring.tau_a);
    EXPECT_EQ(plain.rows[i].d_f_theta, scaled.rows[i].d_f_theta);
  }
  EXPECT_EQ(plain.yield_safety_factor, scaled.yield_safety_factor);
  EXPECT_EQ(plain.fatigue_safety_factor, scaled.fatigue_safety_factor);
  EXPECT_EQ(plain.verdict, scaled.verdict);
}

TEST(Subject, KneeLengthsScaleWithK) {
  Subject s;
  s.knee_scale = 1.2;
  const KneeGeometry g0, g = subject_knee(g0, s);
  EXPECT_DOUBLE_EQ(g.a, 1.2 * 0.0253);
  EXPECT_DOUBLE_EQ(g.x0, 1.2 * 0.027);
  EXPECT_EQ(g.theta_t, g0.theta_t);  // an angle, not a length
  // h(theta), s_slide(theta), rho and the contact position are lengths of the
  // condyle: similar ellipses give them times k at every angle.
  for (double deg : {10.0, 45.0, 90.0, 120.0}) {
    const KneeKinematics k0 = knee_kinematics(KneeModel::RollingSliding, deg_to_rad(deg), g0, 1.57);
    const KneeKinematics k1 = knee_kinematics(KneeModel::RollingSliding, deg_to_rad(deg), g, 1.57);
    EXPECT_NEAR(k1.h, 1.2 * k0.h, 1e-12 * std::abs(k0.h) + 1e-15) << deg;
    EXPECT_NEAR(k1.s_slide, 1.2 * k0.s_slide, 1e-12 * std::abs(k0.s_slide) + 1e-15) << deg;
    EXPECT_NEAR(k1.contact, 1.2 * k0.contact, 1e-12 * std::abs(k0.contact) + 1e-15) << deg;
  }
  // The offsets (9) of the calf foot scale with k too.
  RingDesign d;
  d.knee = KneeJoint::Bio;
  RingDesign dk = d;
  dk.knee_geometry = g;
  const RingModel m0(d), m1(dk);
  for (double deg : {30.0, 90.0}) {
    const Eigen::Vector2d e0 = m0.end_offsets(deg_to_rad(deg)), e1 = m1.end_offsets(deg_to_rad(deg));
    EXPECT_NEAR((e1 - 1.2 * e0).norm(), 0, 1e-12 * e0.norm()) << deg;
  }
}

// Default k = H / 1.645 m; r0 = 245.3 mm H / 1.645 m; m = 3.62 kg M / 59.3 kg.
TEST(Subject, HeightAndMassScaleTheLeg) {
  Subject s;
  s.height = 1.8;
  s.body_mass = 90;
  EXPECT_DOUBLE_EQ(s.k(), 1.8 / 1.645);
  const LegBody b = subject_body(LegBody{}, s);
  EXPECT_DOUBLE_EQ(b.m, 3.62 * 90 / 59.3);
  EXPECT_DOUBLE_EQ(b.r0, 0.2453 * 1.8 / 1.645);
  EXPECT_DOUBLE_EQ(subject_inertia(0.05, s), 0.05 * (90 / 59.3) * (1.8 / 1.645) * (1.8 / 1.645));
  // Pin knee at theta = 0 (6a): f_n = -m r0 omega^2, the centripetal term alone.
  const KneeForces f = inverse_dynamics(KneeJoint::Pin, 0.0, subject_knee(KneeGeometry{}, s), b);
  EXPECT_NEAR(f.f_n, -b.m * b.r0 * 1.57 * 1.57, 1e-12);
}

// With the same height (same r0 and knee), every inertial and gravity term of
// (6a-c) is proportional to m: the knee's loads without the ring scale with M.
TEST(Subject, KneeLoadsScaleWithBodyMass) {
  Subject heavy;
  heavy.body_mass = 2 * 59.3;
  const LegBody b0, b2 = subject_body(b0, heavy);
  EXPECT_DOUBLE_EQ(b2.m, 2 * 3.62);
  for (double deg : {0.0, 30.0, 75.0, 120.0}) {
    const KneeForces f0 = inverse_dynamics(KneeJoint::Bio, deg_to_rad(deg), KneeGeometry{}, b0);
    const KneeForces f2 = inverse_dynamics(KneeJoint::Bio, deg_to_rad(deg), KneeGeometry{}, b2);
    EXPECT_NEAR(f2.f_n, 2 * f0.f_n, 1e-12 * std::abs(f0.f_n) + 1e-12) << deg;
    EXPECT_NEAR(f2.f_theta, 2 * f0.f_theta, 1e-12 * std::abs(f0.f_theta) + 1e-12) << deg;
    EXPECT_NEAR(f2.tau_a, 2 * f0.tau_a, 1e-12 * std::abs(f0.tau_a) + 1e-12) << deg;
  }
}

TEST(Subject, OverridesWinOverHeightAndMass) {
  Subject s;
  s.height = 2.0;
  s.body_mass = 120;
  s.shank_mass = 4.5;
  s.r0 = 0.3;
  const LegBody b = subject_body(LegBody{}, s);
  EXPECT_EQ(b.m, 4.5);
  EXPECT_EQ(b.r0, 0.3);
  EXPECT_DOUBLE_EQ(s.k(), 2.0 / 1.645);  // the knee still scales with H
}

TEST(Subject, RefusesOutOfRange) {
  Subject s;
  s.height = 3;
  EXPECT_THROW(s.validate(), InvalidInput);
  s.height = 1.7;
  s.body_mass = std::nan("");
  EXPECT_THROW(s.validate(), InvalidInput);
  s.body_mass = 70;
  s.knee_scale = 0.1;
  try {
    s.validate();
    ADD_FAILURE() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("knee scale = 0.1 is out of range [0.5, 2]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kneering
