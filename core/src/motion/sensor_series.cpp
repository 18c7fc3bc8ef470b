// The sensor on a time series: inversion per sample, the uncertainty from
// the calibration inverted at the reading +- delta, rates (§4), (6a'-c').
#include "kneering/motion/sensor_series.hpp"

#include <algorithm>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"

namespace kneering {

void SensorSeriesOptions::validate() const {
  require_in_range("sensor resolution", resolution, 1e-12, 1e-3, "m");
  require_in_range("extension band", extension_band, 0, 100, "resolutions");
  require_in_range("low-pass cutoff", lowpass_hz, 0, 1e6, "Hz");
  require_in_range("shank inertia I_G", shank_inertia, 0, 10, "kg m^2");
  body.validate();
}

namespace {

// The end of the calibration at theta_min and on which side of the range it lies.
struct ExtensionEnd {
  double xe, theta;
  bool above;  // the band lies above xe_max (X_e decreasing in theta)
};

ExtensionEnd extension_end(const Sensor& s) {
  const auto& th = s.calibration_theta();
  const auto& xe = s.calibration_xe();
  return {xe.front(), th.front(), xe.front() >= xe.back()};
}

// theta at a reading clamped into the calibrated range.
double theta_at(const Sensor& s, double xe) { return s.estimate(std::clamp(xe, s.xe_min(), s.xe_max())).theta; }

}  // namespace

std::vector<SensorSeriesSample> estimate_series(const Sensor& sensor, const std::vector<double>& t,
                                                const std::vector<double>& xe, const SensorSeriesOptions& o) {
  o.validate();
  if (t.size() != xe.size() || t.size() < 4)
    throw InvalidInput("sensor time series: " + std::to_string(t.size()) + " times and " + std::to_string(xe.size()) +
                       " readings; at least 4 of each, as many times as readings");
  const ExtensionEnd end = extension_end(sensor);
  const double band = o.extension_band * o.resolution;
  std::vector<SensorSeriesSample> out(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    SensorSeriesSample& x = out[i];
    x.t = t[i], x.xe = xe[i];
    const double beyond = end.above ? xe[i] - end.xe : end.xe - xe[i];
    SensorEstimate e;
    if (std::isfinite(beyond) && beyond > 0 && beyond <= band) {
      e = sensor.estimate(end.xe);
      x.at_extension = true;
      x.theta = end.theta;
    } else {
      e = sensor.estimate(xe[i]);
      if (!e.in_range) {
        if (!o.flag_out_of_range)
          throw InvalidInput("sample " + std::to_string(i + 1) + " (t = " + format_number(t[i]) + " s): " + e.message +
                             ", and more than " + format_number(o.extension_band) +
                             " sensor resolutions beyond the full-extension end");
        continue;
      }
      x.theta = e.theta;
    }
    x.in_range = true;
    x.calf = e.calf;
    x.xe_residual = e.xe_residual;
    x.solves = e.solves;
    const double reading = x.at_extension ? end.xe : xe[i];  // the band reads as the end itself
    const double lo = theta_at(sensor, reading - o.resolution), hi = theta_at(sensor, reading + o.resolution);
    x.theta_uncertainty = std::max(std::abs(lo - x.theta), std::abs(hi - x.theta));
  }
  // Rates on theta with the gaps (flagged samples) bridged linearly.
  std::vector<double> theta(t.size(), kNaN);
  std::vector<size_t> known;
  for (size_t i = 0; i < t.size(); ++i)
    if (out[i].in_range) known.push_back(i), theta[i] = out[i].theta;
  if (known.empty()) return out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (out[i].in_range) continue;
    const auto next = std::lower_bound(known.begin(), known.end(), i);
    if (next == known.begin())
      theta[i] = theta[*next];
    else if (next == known.end())
      theta[i] = theta[known.back()];
    else {
      const size_t a = *(next - 1), b = *next;
      theta[i] = theta[a] + (theta[b] - theta[a]) * double(i - a) / double(b - a);
    }
  }
  const double dt = (t.back() - t.front()) / double(t.size() - 1);
  const Rates r = flexion_rates(theta, dt, o.lowpass_hz);
  const RingDesign& d = sensor.design();
  for (size_t i = 0; i < t.size(); ++i) {
    SensorSeriesSample& x = out[i];
    if (!x.in_range) {
      x.forces.f_n = x.forces.f_theta = x.forces.tau_a = kNaN;
      continue;
    }
    x.omega = r.omega[i], x.alpha = r.alpha[i];
    x.forces = inverse_dynamics(d.knee, FlexionState{x.theta, x.omega, x.alpha}, d.knee_geometry, o.body, x.calf,
                                o.shank_inertia);
  }
  return out;
}

}  // namespace kneering
