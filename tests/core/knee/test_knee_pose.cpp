// The femur on the plateau (knee_pose.hpp) against the kinematics it is built
// from, by independent routes: the contour's normal by finite differences,
// the height of C_i against the closed forms of h (MODEL.md §3), the trace
// length against s_roll, the ICR against the velocity field.
#include <gtest/gtest.h>

#include <cmath>

#include "kneering/common/units.hpp"
#include "kneering/knee/knee_pose.hpp"

namespace kneering {
namespace {

constexpr KneeModel kRolling[] = {KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding};

double polyline_length(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

TEST(KneePose, ContourNormalIsTheNormalAngle) {
  // The tangent dP/dphi (central difference) is perpendicular to n(phi).
  const KneeGeometry g;
  for (KneeModel m : kRolling)
    for (double deg = 5; deg <= 145; deg += 10) {
      const double phi = deg_to_rad(deg), d = 1e-6;
      const Eigen::Vector2d t = condyle_point(m, phi + d, g) - condyle_point(m, phi - d, g);
      const Eigen::Vector2d n(-std::sin(phi), -std::cos(phi));
      EXPECT_NEAR(t.normalized().dot(n), 0.0, 1e-7) << to_string(m) << " " << deg;
    }
}

TEST(KneePose, ContactOnThePlateauAtTheModelsPosition) {
  const KneeGeometry g;
  for (KneeModel m : {KneeModel::Pin, KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding})
    for (double deg = 0; deg <= 150; deg += 15) {
      const double th = deg_to_rad(deg);
      const KneePose p = knee_pose(m, th, g, 1.57);
      const Eigen::Vector2d c =
          m == KneeModel::Pin ? p.to_plateau(condyle_point(m, 0, g)) : p.to_plateau(condyle_point(m, th, g));
      if (m != KneeModel::Pin) {
        EXPECT_NEAR(c.x(), knee_kinematics(m, th, g, 1.57).contact, 1e-12);
        EXPECT_NEAR(c.y(), 0.0, 1e-12);
      }
      // No point of the drawn contour (normal angles -90..180 deg: Model 1's two
      // arcs do not close) is below the plateau: it touches, never cuts.
      for (double phi = -kPi / 2; phi <= kPi; phi += 0.01)
        EXPECT_GE(p.to_plateau(condyle_point(m, phi, g)).y(), -1e-12) << to_string(m) << " " << deg;
    }
}

TEST(KneePose, HeightOfInitialContactIsTheClosedFormH) {
  // h = the support-function closed forms of condyle_geometry.cpp; the pose
  // gets it by rotating and placing the contour instead.
  const KneeGeometry g;
  for (double deg = 0; deg <= 150; deg += 5) {
    const double th = deg_to_rad(deg);
    EXPECT_NEAR(knee_pose(KneeModel::Rolling, th, g, 1).initial_contact.y(), ellipse_h(th, g), 1e-12);
    EXPECT_NEAR(knee_pose(KneeModel::TwoCircles, th, g, 1).initial_contact.y(), two_circle_h(th, g), 1e-12);
  }
}

TEST(KneePose, TraceLengthIsSRoll) {
  // Chord error of n segments ~ s_roll * (theta/n)^2 / 24.
  const KneeGeometry g;
  for (KneeModel m : kRolling)
    for (double deg : {10.0, 20.0, 45.0, 90.0, 120.0, 150.0}) {
      const double th = deg_to_rad(deg);
      EXPECT_NEAR(polyline_length(condyle_trace(m, th, g, 2000)), knee_kinematics(m, th, g, 1).s_roll, 1e-8)
          << to_string(m) << " " << deg;
    }
  EXPECT_EQ(condyle_trace(KneeModel::Pin, 1.0, g).size(), 1u);
}

TEST(KneePose, IcrHasTheFemursVelocityField) {
  // A femur point moves at dX/dt = omega k x (X - ICR): compare with the
  // finite-difference velocity of the pose of a point of the femur.
  const KneeGeometry g;
  const double omega = 1.0, d = 1e-6;
  for (KneeModel m : {KneeModel::Pin, KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding})
    for (double deg : {10.0, 35.0, 80.0, 130.0}) {
      const double th = deg_to_rad(deg);
      const KneePose p = knee_pose(m, th, g, omega);
      for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.01, 0.03), Eigen::Vector2d(-0.02, 0.0)}) {
        const Eigen::Vector2d v =
            (knee_pose(m, th + d, g, omega).to_plateau(q) - knee_pose(m, th - d, g, omega).to_plateau(q)) / (2 * d);
        const Eigen::Vector2d r = p.to_plateau(q) - p.icr;
        EXPECT_NEAR(v.x(), -omega * r.y(), 1e-6) << to_string(m) << " " << deg;
        EXPECT_NEAR(v.y(), omega * r.x(), 1e-6) << to_string(m) << " " << deg;
      }
    }
}

}  // namespace
}  // namespace kneering
