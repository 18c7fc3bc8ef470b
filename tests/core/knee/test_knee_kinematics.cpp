// Kinematics of Models 1, 2, 3 (Section II.B, MODEL.md §3) against closed
// forms and independent quadrature written here (composite Gauss-Legendre,
// not the library's Gauss-Kronrod).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/knee/knee_kinematics.hpp"

namespace kneering {
namespace {

// Composite 5-point Gauss-Legendre with n panels: exact for degree 9 per panel.
double gauss_legendre(const std::function<double(double)>& f, double a, double b, int n = 400) {
  const double x[5] = {0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640, -0.9061798459386640};
  const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                       0.2369268850561891};
  const double hp = (b - a) / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double c = a + (i + 0.5) * hp;
    for (int k = 0; k < 5; ++k) sum += w[k] * f(c + 0.5 * hp * x[k]);
  }
  return 0.5 * hp * sum;
}

KneeGeometry circle(double r) {
  KneeGeometry g;
  g.a = g.b_e = r;
  return g;
}

TEST(EllipseGeometry, EqualAxesReduceToACircle) {
  const KneeGeometry g = circle(0.025);
  for (double deg = 0; deg <= 150; deg += 7.5) {
    const double t = deg_to_rad(deg);
    EXPECT_NEAR(ellipse_rho(t, g), 0.025, 1e-15) << deg;
    EXPECT_NEAR(ellipse_s_roll(t, g), 0.025 * t, 1e-15) << deg;
    EXPECT_NEAR(ellipse_h(t, g), 0.025 * (1 - std::cos(t)), 1e-15) << deg;  // cycloid height
  }
}

TEST(EllipseGeometry, CurvatureAtTheAxesEnds) {
  const KneeGeometry g;  // a = 25.3 mm, b_e = 21.1 mm
  // theta = 0: end of the minor axis, rho = a^2/b; theta = 90 deg: end of the major axis, b^2/a.
  EXPECT_NEAR(ellipse_rho(0, g), g.a * g.a / g.b_e, 1e-15);
  EXPECT_NEAR(ellipse_rho(kPi / 2, g), g.b_e * g.b_e / g.a, 1e-15);
  EXPECT_NEAR(m_to_mm(ellipse_rho(0, g)), 30.336, 1e-3);  // MODEL.md §3: about 30.3 mm
}

TEST(EllipseGeometry, QuarterTurnRollsAQuarterPerimeter) {
  const KneeGeometry g;
  const double e = std::sqrt(1 - g.b_e * g.b_e / (g.a * g.a));
  const double quarter = g.a * std::comp_ellint_2(e);
  EXPECT_NEAR(ellipse_s_roll(kPi / 2, g), quarter, 1e-9 * quarter);
  // Half a turn rolls half the perimeter (std::ellint_2 past pi/2).
  EXPECT_NEAR(ellipse_s_roll(kPi, g), 2 * quarter, 1e-9 * quarter);
}

TEST(EllipseGeometry, RollIsTheIntegralOfRho) {
  const KneeGeometry g;
  for (double deg : {1.0, 20.0, 45.0, 89.0, 91.0, 120.0, 150.0}) {
    const double t = deg_to_rad(deg);
    const double ref = gauss_legendre([&](double p) { return ellipse_rho(p, g); }, 0, t);
    EXPECT_NEAR(ellipse_s_roll(t, g), ref, 1e-12 * ref) << deg;
  }
}

// h(theta) = int_0^theta rho(phi) sin(theta - phi) dphi for any convex profile
// (docs/MODEL.md §3), checked for both closed forms.
TEST(CondyleGeometry, HeightIsTheSupportIntegral) {
  const KneeGeometry g;
  for (double deg : {5.0, 19.0, 21.0, 45.0, 90.0, 120.0, 150.0}) {
    const double t = deg_to_rad(deg);
    const double he = gauss_legendre([&](double p) { return ellipse_rho(p, g) * std::sin(t - p); }, 0, t);
    EXPECT_NEAR(ellipse_h(t, g), he, 1e-13) << deg;
    // Model 1: split at theta_t so that each panel is smooth.
    const auto f = [&](double p) { return two_circle_rho(p, g) * std::sin(t - p); };
    const double tt = std::min(t, g.theta_t);
    const double hc = gauss_legendre(f, 0, tt) + (t > tt ? gauss_legendre(f, tt, t) : 0.0);
    EXPECT_NEAR(two_circle_h(t, g), hc, 1e-13) << deg;
  }
  EXPECT_NEAR(ellipse_h(kPi / 2, g), g.a, 1e-15);  // C_i on the minor axis, now at height a
}

TEST(Model1, PiecewiseLinearWithKinkAtThetaT) {
  KneeGeometry g;
  g.theta_t = deg_to_rad(30);
  const double w = 1.57, dt = 1e-6;
  const auto contact = [&](double deg) {
    return knee_kinematics(KneeModel::TwoCircles, deg_to_rad(deg), g, w).contact;
  };
  const double k = 1 - 1 / 1.7;  // the contact moves at (1 - 1/1.7) r per radian
  const double slope_below = (contact(20 + dt) - contact(20)) / deg_to_rad(dt);
  const double slope_above = (contact(60 + dt) - contact(60)) / deg_to_rad(dt);
  EXPECT_NEAR(slope_below, -k * g.r2, 1e-8);
  EXPECT_NEAR(slope_above, -k * g.r1, 1e-8);
  // Linear on each side: the chord slopes equal the local ones.
  EXPECT_NEAR((contact(30) - contact(0)) / deg_to_rad(30), -k * g.r2, 1e-14);
  EXPECT_NEAR((contact(150) - contact(30)) / deg_to_rad(120), -k * g.r1, 1e-14);
  // Continuous at the kink, and MODEL.md's closed form everywhere.
  EXPECT_NEAR(contact(30 - 1e-9), contact(30 + 1e-9), 1e-12);
  for (double deg = 0; deg <= 150; deg += 5) {
    const double t = deg_to_rad(deg);
    const double ref = g.x0 - k * (g.r2 * std::min(t, g.theta_t) + g.r1 * std::max(0.0, t - g.theta_t));
    const KneeKinematics m = knee_kinematics(KneeModel::TwoCircles, t, g, w);
    EXPECT_NEAR(m.contact, ref, 1e-15) << deg;
    EXPECT_NEAR(m.s_slide, m.s_roll / 1.7, 1e-15) << deg;
    EXPECT_NEAR(m.ratio, 1.7, 1e-14) << deg;
    EXPECT_NEAR(m.v_roll / m.v_slide, 1.7, 1e-14) << deg;
  }
}

TEST(Model3, MinusModel2IsExactlySSlide) {
  const KneeGeometry g;
  for (double deg = 0; deg <= 150; deg += 2.5) {
    const double t = deg_to_rad(deg);
    const KneeKinematics m2 = knee_kinematics(KneeModel::Rolling, t, g, 1.57);
    const KneeKinematics m3 = knee_kinematics(KneeModel::RollingSliding, t, g, 1.57);
    EXPECT_NEAR(m3.contact - m2.contact, m3.s_slide, 1e-16) << deg;
    EXPECT_EQ(m2.s_slide, 0.0);
    EXPECT_EQ(m2.v_slide, 0.0);
    EXPECT_EQ(m2.ratio, std::numeric_limits<double>::infinity());
    EXPECT_EQ(m2.s_roll, m3.s_roll);
    EXPECT_EQ(m2.rho, m3.rho);
    EXPECT_EQ(m3.h, model3_h(t, g.a));
  }
}

TEST(Model3, PaperPolynomialsAtOneRadian) {
  // (7) and (8) summed by hand at theta = 1 rad: 0.113-0.358+0.098+0.876 and -0.107+0.493+0.146.
  EXPECT_NEAR(model3_s_slide(1.0, 1.0), 0.729, 1e-15);
  EXPECT_NEAR(model3_h(1.0, 1.0), 0.532, 1e-15);
  EXPECT_NEAR(model3_s_slide(1.0, 0.0253), 0.729 * 0.0253, 1e-15);
  EXPECT_EQ(model3_s_slide(0.0, 0.0253), 0.0);
  EXPECT_EQ(model3_h(0.0, 0.0253), 0.0);
}

TEST(Model3, DerivativesMatchFiniteDifferences) {
  const double a = 0.0253, d = 1e-4;
  for (double t = 0.05; t < 2.6; t += 0.1) {
    // Central differences: error d^2/6 f''' (exact for cubics up to rounding).
    EXPECT_NEAR(model3_h_d1(t, a), (model3_h(t + d, a) - model3_h(t - d, a)) / (2 * d), 1e-10) << t;
    EXPECT_NEAR(model3_h_d2(t, a), (model3_h_d1(t + d, a) - model3_h_d1(t - d, a)) / (2 * d), 1e-10) << t;
    EXPECT_NEAR(model3_h_d2(t, a), (model3_h(t + d, a) - 2 * model3_h(t, a) + model3_h(t - d, a)) / (d * d), 1e-6) << t;
    EXPECT_NEAR(model3_s_slide_d1(t, a), (model3_s_slide(t + d, a) - model3_s_slide(t - d, a)) / (2 * d), 1e-9) << t;
  }
}

TEST(Model3, VelocitiesFollowOneAndTwo) {
  const KneeGeometry g;
  for (double w : {1.57, -0.5, 3.0}) {
    const double t = deg_to_rad(40);
    const KneeKinematics m = knee_kinematics(KneeModel::RollingSliding, t, g, w);
    EXPECT_NEAR(m.v_roll, w * ellipse_rho(t, g), 1e-15);           // (1)
    EXPECT_NEAR(m.v_slide, w * model3_s_slide_d1(t, g.a), 1e-15);  // (2)
    EXPECT_NEAR(m.ratio, m.v_roll / m.v_slide, 1e-13);
  }
}

TEST(MeanRatio, AgreesWithIndependentQuadrature) {
  const KneeGeometry g;
  for (double deg : {90.0, 120.0, 130.0}) {
    const double t1 = deg_to_rad(deg);
    const auto ratio = [&](double t) { return ellipse_rho(t, g) / model3_s_slide_d1(t, g.a); };
    const double ref = gauss_legendre(ratio, 0, t1) / t1;
    EXPECT_NEAR(mean_velocity_ratio(KneeModel::RollingSliding, 0, t1, g, 1.57), ref, 1e-11 * ref) << deg;
  }
  EXPECT_EQ(mean_velocity_ratio(KneeModel::TwoCircles, 0, 2, g, 1.57), 1.7);
  EXPECT_EQ(mean_velocity_ratio(KneeModel::Rolling, 0, 2, g, 1.57), std::numeric_limits<double>::infinity());
  const double t = deg_to_rad(33);
  EXPECT_DOUBLE_EQ(mean_velocity_ratio(KneeModel::RollingSliding, t, t, g, 1.57),
                   knee_kinematics(KneeModel::RollingSliding, t, g, 1.57).ratio);
}

TEST(MeanRatio, NearThePapersValue) {
  // Section II.B c: "its average value of 1.68". The paper does not state the
  // range; over Fig. 4's 0..120 deg the mean must at least be close.
  const double m = mean_velocity_ratio(KneeModel::RollingSliding, 0, deg_to_rad(120), KneeGeometry{}, 1.57);
  EXPECT_NEAR(m, 1.68, 0.1);
}

TEST(Pin, NeitherRollsNorSlides) {
  const KneeGeometry g;
  const KneeKinematics p = knee_kinematics(KneeModel::Pin, 1.0, g, 1.57);
  EXPECT_EQ(p.contact, g.x0);
  EXPECT_EQ(p.h, 0.0);
  EXPECT_EQ(p.s_slide, 0.0);
  EXPECT_EQ(p.s_roll, 0.0);
  EXPECT_TRUE(std::isnan(p.ratio));
}

TEST(KneeKinematicsInput, RefusesAnglesOutsideTheRange) {
  const KneeGeometry g;
  for (double deg : {-0.1, 150.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      knee_kinematics(KneeModel::RollingSliding, deg_to_rad(deg), g, 1.57);
      ADD_FAILURE() << deg;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("theta"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 150] deg"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(knee_kinematics(KneeModel::RollingSliding, 0.1, g, 101), InvalidInput);
  EXPECT_THROW(mean_velocity_ratio(KneeModel::RollingSliding, 1.0, 0.5, g, 1.57), InvalidInput);
  KneeGeometry bad = g;
  bad.b_e = 0.03;  // r_min > r_maj
  EXPECT_THROW(knee_kinematics(KneeModel::Rolling, 0.1, bad, 1.57), InvalidInput);
}

TEST(KneeModelNames, RoundTripAndRefuseUnknown) {
  for (KneeModel m : {KneeModel::Pin, KneeModel::TwoCircles, KneeModel::Rolling, KneeModel::RollingSliding})
    EXPECT_EQ(knee_model_from_string(to_string(m)), m);
  try {
    knee_model_from_string("4");
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'4'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kneering
