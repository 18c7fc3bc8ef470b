// omega, alpha from sampled theta (docs/MODEL.md §4): filter, then differences.
#include "kneering/motion/rates.hpp"

#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/motion/butterworth.hpp"

namespace kneering {

void central_differences(const std::vector<double>& th, double dt, std::vector<double>& omega,
                         std::vector<double>& alpha) {
  const size_t n = th.size();
  if (n < 4) throw InvalidInput("rates need at least 4 samples, got " + std::to_string(n));
  omega.assign(n, 0);
  alpha.assign(n, 0);
  const double h2 = dt * dt;
  for (size_t i = 1; i + 1 < n; ++i) {
    omega[i] = (th[i + 1] - th[i - 1]) / (2 * dt);
    alpha[i] = (th[i + 1] - 2 * th[i] + th[i - 1]) / h2;
  }
  // Second-order one-sided formulas at the ends.
  omega[0] = (-3 * th[0] + 4 * th[1] - th[2]) / (2 * dt);
  alpha[0] = (2 * th[0] - 5 * th[1] + 4 * th[2] - th[3]) / h2;
  const size_t l = n - 1;
  omega[l] = (3 * th[l] - 4 * th[l - 1] + th[l - 2]) / (2 * dt);
  alpha[l] = (2 * th[l] - 5 * th[l - 1] + 4 * th[l - 2] - th[l - 3]) / h2;
}

Rates flexion_rates(const std::vector<double>& theta, double dt, double lowpass_hz) {
  if (!std::isfinite(dt) || dt <= 0) throw InvalidInput("time step = " + format_number(dt) + " s must be > 0");
  for (double v : theta)
    if (!std::isfinite(v)) throw InvalidInput("rates: a flexion angle is not finite");
  if (!std::isfinite(lowpass_hz) || lowpass_hz < 0)
    throw InvalidInput("low-pass cutoff = " + format_number(lowpass_hz) + " Hz must be >= 0 (0 = off)");
  Rates r;
  r.dt = dt;
  r.lowpass_hz = lowpass_hz;
  if (theta.size() < 4) throw InvalidInput("rates need at least 4 samples, got " + std::to_string(theta.size()));
  r.theta = lowpass_hz > 0 ? filtfilt(butterworth4_lowpass(lowpass_hz, 1 / dt), theta, settling_pad(lowpass_hz, 1 / dt))
                           : theta;
  central_differences(r.theta, dt, r.omega, r.alpha);
  return r;
}

}  // namespace kneering
