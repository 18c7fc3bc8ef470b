// The sensor on a time series (motion/sensor_series.hpp): the round trip
// theta(t) -> X_e(t) + noise -> theta-hat(t) stays within the stated
// uncertainty; readings just above X_e(0) read as theta = 0, flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/motion/sensor_series.hpp"

namespace kneering {
namespace {

RingDesign bio_ring() {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  return d;
}

const Sensor& sensor() {
  static const Sensor s(bio_ring());
  return s;
}

TEST(SensorSeries, RoundTripWithinStatedUncertainty) {
  // 0 -> 60 -> 0 deg in 2 s at 50 Hz; noise uniform in [-delta, delta].
  const double delta = 1e-5, dt = 0.02;
  const RingModel model(bio_ring());
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> noise(-delta, delta);
  std::vector<double> t, theta, xe;
  RingSolution prev;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(i * dt);
    theta.push_back(deg_to_rad(30 - 30 * std::cos(kPi * i * dt)));
    prev = model.solve(theta.back(), i ? &prev : nullptr);
    ASSERT_TRUE(prev.summary.IsSolutionUsable());
    xe.push_back(prev.Xe + noise(rng));
  }
  SensorSeriesOptions o;
  o.resolution = delta;
  const auto est = estimate_series(sensor(), t, xe, o);
  int at_extension = 0;
  double worst_ratio = 0, largest = 0;
  for (size_t i = 0; i < est.size(); ++i) {
    ASSERT_TRUE(est[i].in_range) << i;
    const double err = std::abs(est[i].theta - theta[i]);
    EXPECT_LE(err, est[i].theta_uncertainty + 1e-9) << "t = " << t[i] << ", theta " << rad_to_deg(theta[i]);
    worst_ratio = std::max(worst_ratio, err / est[i].theta_uncertainty);
    largest = std::max(largest, est[i].theta_uncertainty);
    at_extension += est[i].at_extension;
  }
  // Readings above X_e(0) = xe_max (theta near 0 plus noise) are in the band.
  int above = 0;
  for (double v : xe) above += v > sensor().xe_max();
  EXPECT_EQ(at_extension, above);
  EXPECT_GT(above, 0);
  // The uncertainty is largest at full extension and finite there.
  EXPECT_TRUE(std::isfinite(largest));
  EXPECT_NEAR(est[0].theta_uncertainty, largest, 1e-12);
  // Mid-range, where X_e is nearly straight, it is delta / |dX_e/dtheta|.
  const size_t mid = 50;  // theta = 60 deg
  const RingSolution a = model.solve(theta[mid] - 1e-3), b = model.solve(theta[mid] + 1e-3);
  const double slope = std::abs(b.Xe - a.Xe) / 2e-3;
  EXPECT_NEAR(est[mid].theta_uncertainty, delta / slope, 0.02 * delta / slope);
  // Rates of the estimate follow the analytic omega = 30 deg pi/s sin(pi t) mid-cycle.
  for (size_t i = 25; i <= 75; i += 25)
    EXPECT_NEAR(est[i].omega, deg_to_rad(30) * kPi * std::sin(kPi * t[i]), 0.02) << i;
  EXPECT_TRUE(std::isfinite(est[mid].forces.tau_a));
}

TEST(SensorSeries, FarOutReadingRefusedOrFlagged) {
  std::vector<double> t{0, 0.01, 0.02, 0.03, 0.04}, xe{-1e-3, -2e-3, 5e-3, -2e-3, -1e-3};
  EXPECT_THROW(estimate_series(sensor(), t, xe), InvalidInput);
  SensorSeriesOptions o;
  o.flag_out_of_range = true;
  const auto est = estimate_series(sensor(), t, xe, o);
  EXPECT_FALSE(est[2].in_range);
  EXPECT_TRUE(std::isnan(est[2].theta) && std::isnan(est[2].forces.tau_a) && std::isnan(est[2].omega));
  EXPECT_TRUE(est[1].in_range && std::isfinite(est[1].omega));
  // Within the band (2 resolutions above X_e(0) = xe_max): theta = 0, flagged.
  xe[2] = sensor().xe_max() + 2e-5;
  const auto band = estimate_series(sensor(), t, xe);
  EXPECT_TRUE(band[2].at_extension && band[2].in_range);
  EXPECT_EQ(band[2].theta, 0.0);
}

}  // namespace
}  // namespace kneering
