// The ring as a knee sensor: X_e -> theta -> forces, checked by round trips
// through independent ring solves.
#include <gtest/gtest.h>

#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/sensor/sensor.hpp"
#include "kneering/studies/study.hpp"

using namespace kneering;

namespace {

SensorOptions coarse_calibration() {
  SensorOptions o;
  o.step_deg = 5;  // the inversion refines on the real solver, the table only brackets
  return o;
}

// X_e and the calf loads from a cold solve at theta, independent of the sensor.
RingSolution direct(const RingDesign& d, double theta) {
  const RingSolution s = RingModel(d).solve(theta);
  EXPECT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
  return s;
}

}  // namespace

// theta -> X_e (independent solve) -> theta_hat. The tolerance: the two
// solves stop at ||C|| < 1e-10 (normalized by R), so X_e agrees to about
// 1e-10 R ~ 1e-11 m; divided by dX_e/dtheta (mm per rad) that is < 1e-7 rad.
TEST(Sensor, RoundTripThetaToXeToThetaOnTheBioKnee) {
  const RingDesign d = example2_ring();
  const Sensor sensor(d, LegBody{}, {}, Formulation::Quaternion, coarse_calibration());
  for (double deg : {3.3, 27.1, 58.6, 91.0, 117.4}) {
    const double theta = deg_to_rad(deg);
    const RingSolution ref = direct(d, theta);
    const SensorEstimate e = sensor.estimate(ref.Xe);
    ASSERT_TRUE(e.in_range) << e.message;
    EXPECT_NEAR(e.theta, theta, 1e-7) << deg;
    EXPECT_LE(std::abs(e.xe_residual), 1e-10 * d.R) << deg;
    // The forces are (6a-c) with the ring's loads at theta.
    const KneeForces f = inverse_dynamics(KneeJoint::Bio, theta, d.knee_geometry, LegBody{}, ref.calf);
    EXPECT_NEAR(e.forces.f_n, f.f_n, 1e-6 * (1 + std::abs(f.f_n))) << deg;
    EXPECT_NEAR(e.forces.f_theta, f.f_theta, 1e-6 * (1 + std::abs(f.f_theta))) << deg;
    EXPECT_NEAR(e.forces.tau_a, f.tau_a, 1e-6 * (1 + std::abs(f.tau_a))) << deg;
  }
}

// Example 1 (pin knee): X_e is even in theta, so dX_e/dtheta = 0 at theta = 0
// and the inversion near 0 is a square root; still it recovers theta.
TEST(Sensor, RoundTripOnThePinKneeIncludingNearZero) {
  const RingDesign d = example1_ring(material_by_name("titanium"), 6);
  const Sensor sensor(d, LegBody{}, {}, Formulation::Quaternion, coarse_calibration());
  for (double deg : {0.7, 12.0, 66.6, 119.0}) {
    const double theta = deg_to_rad(deg);
    const SensorEstimate e = sensor.estimate(direct(d, theta).Xe);
    ASSERT_TRUE(e.in_range) << e.message;
    // Near 0 the slope is ~ c theta: the theta error grows like 1e-11 m / (c theta).
    EXPECT_NEAR(e.theta, theta, deg < 1 ? 1e-5 : 1e-7) << deg;
  }
}

TEST(Sensor, CalibrationIsMonotonicAndItsEndsInvertToTheEnds) {
  const Sensor sensor(example2_ring(), LegBody{}, {}, Formulation::Quaternion, coarse_calibration());
  const auto& t = sensor.calibration_theta();
  const auto& x = sensor.calibration_xe();
  ASSERT_EQ(t.size(), 25u);
  const bool up = x.back() > x.front();
  for (size_t i = 1; i < x.size(); ++i) EXPECT_EQ(x[i] > x[i - 1], up) << i;
  const SensorEstimate first = sensor.estimate(x.front()), last = sensor.estimate(x.back());
  EXPECT_NEAR(first.theta, t.front(), 1e-12);
  EXPECT_NEAR(last.theta, t.back(), 1e-12);
  EXPECT_EQ(first.solves, 0) << "a table point needs no extra solve";
}

TEST(Sensor, OutsideTheCalibratedRangeIsFlaggedWithTheRange) {
  const Sensor sensor(example2_ring(), LegBody{}, {}, Formulation::Quaternion, coarse_calibration());
  const double span = sensor.xe_max() - sensor.xe_min();
  for (double xe : {sensor.xe_max() + 0.01 * span, sensor.xe_min() - 0.01 * span, std::nan("")}) {
    const SensorEstimate e = sensor.estimate(xe);
    EXPECT_FALSE(e.in_range);
    EXPECT_TRUE(std::isnan(e.theta));
    EXPECT_TRUE(std::isnan(e.forces.f_n));
    EXPECT_NE(e.message.find("outside the calibrated range ["), std::string::npos) << e.message;
    EXPECT_NE(e.message.find(format_number(m_to_mm(sensor.xe_max()))), std::string::npos) << e.message;
  }
}

TEST(Sensor, BadOptionsAreRefusedWithTheValue) {
  SensorOptions o;
  o.step_deg = 0;
  EXPECT_THROW(Sensor(example2_ring(), LegBody{}, {}, Formulation::Quaternion, o), InvalidInput);
  o = {};
  o.theta_max_deg = 200;
  try {
    Sensor(example2_ring(), LegBody{}, {}, Formulation::Quaternion, o);
    FAIL() << "theta_max 200 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("200"), std::string::npos) << e.what();
  }
}
