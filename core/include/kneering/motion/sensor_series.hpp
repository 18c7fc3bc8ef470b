#pragma once
// The sensor on a recorded X_e(t) (issue 10): theta(t) by the calibration's
// inversion (sensor.hpp), omega and alpha by the filter and differences of
// docs/MODEL.md §4, the knee forces (6a'-c') with the ring's loads, and an
// angle uncertainty per sample from the displacement sensor's resolution.
#include <vector>

#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/motion/rates.hpp"
#include "kneering/sensor/sensor.hpp"

namespace kneering {

struct SensorSeriesOptions {
  double resolution = 1e-5;  // delta of the displacement sensor, m, (0, 1e-3]
  // A reading beyond X_e(theta_min) by at most this many resolutions (noise
  // at full extension) is theta = theta_min, flagged at_extension.
  double extension_band = 3;              // [0, 100]
  double lowpass_hz = kDefaultLowpassHz;  // 0 = off
  double shank_inertia = 0;               // I_G of (6c'), kg m^2
  bool flag_out_of_range = false;         // readings farther out: false = refuse (InvalidInput), true = flag
  LegBody body;                           // m, r0, g (omega unused)

  void validate() const;  // throws InvalidInput naming the option and its range
};

struct SensorSeriesSample {
  double t = 0, xe = 0;       // s, m
  bool in_range = false;      // theta estimated (in the calibrated range or the extension band)
  bool at_extension = false;  // read as theta_min from within the extension band
  double theta = kNaN;        // rad
  // The largest |theta(X_e +- delta) - theta|: the calibration inverted at the
  // reading +- the resolution, i.e. delta / |dX_e/dtheta| where the curve is
  // straight, and finite (~ sqrt(2 delta / |X_e''|)) where dX_e/dtheta -> 0 at
  // full extension. A true angle whose reading is off by at most delta lies
  // within it. rad.
  double theta_uncertainty = kNaN;
  double omega = kNaN, alpha = kNaN;  // rad/s, rad/s^2 (NaN where not in range)
  CalfLoads calf;
  KneeForces forces;          // (6a'-c') with calf; NaN where not in range
  double xe_residual = kNaN;  // m
  int solves = 0;
};

// t: uniformly spaced (check_uniform_time), xe: m, same length >= 4. Samples
// not in range (only with flag_out_of_range) are bridged linearly for the
// filter and get NaN rates and forces. Throws InvalidInput (index, value and
// range) for a reading outside the calibrated range and the band unless
// flagged, RingSolveFailed as Sensor::estimate.
std::vector<SensorSeriesSample> estimate_series(const Sensor& sensor, const std::vector<double>& t,
                                                const std::vector<double>& xe, const SensorSeriesOptions& options = {});

}  // namespace kneering
