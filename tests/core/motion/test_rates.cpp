// The Butterworth filter and the rates (docs/MODEL.md §4) against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/motion/butterworth.hpp"
#include "kneering/motion/rates.hpp"

namespace kneering {
namespace {

// Least-squares amplitude and phase of y against sin(w t) over [i0, i1).
struct Fit {
  double amplitude, phase;
};
Fit fit_sine(const std::vector<double>& y, double w, double dt, size_t i0, size_t i1) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (size_t i = i0; i < i1; ++i) {
    const double s = std::sin(w * double(i) * dt), c = std::cos(w * double(i) * dt);
    ss += s * s, cc += c * c, sc += s * c, ys += y[i] * s, yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc, a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return {std::hypot(a, b), std::atan2(b, a)};  // y ~ A sin(w t + phase)
}

std::vector<double> sine(double f, double fs, size_t n, double amp = 1) {
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) y[i] = amp * std::sin(2 * kPi * f * double(i) / fs);
  return y;
}

TEST(Butterworth, OnePassMagnitudeIsTheBilinearButterworth) {
  const double fs = 100, fc = 6;
  const auto s = butterworth4_lowpass(fc, fs);
  EXPECT_NEAR(gain(s, 0, fs), 1, 1e-14);
  EXPECT_NEAR(gain(s, fc, fs), 1 / std::sqrt(2.0), 1e-13);  // -3.01 dB at the cutoff
  for (double f : {0.5, 2.0, 4.0, 8.0, 12.0, 25.0, 45.0}) {
    const double ratio = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
    EXPECT_NEAR(gain(s, f, fs), 1 / std::sqrt(1 + std::pow(ratio, 8)), 1e-13) << f;
  }
  EXPECT_NEAR(gain(s, 50, fs), 0, 1e-12);  // the bilinear zero at Nyquist
}

TEST(Butterworth, RefusesCutoffAtOrAboveNyquist) {
  EXPECT_THROW(butterworth4_lowpass(50, 100), InvalidInput);
  EXPECT_THROW(butterworth4_lowpass(0, 100), InvalidInput);
  EXPECT_THROW(flexion_rates(std::vector<double>(10, 0.1), 0.1, 6), InvalidInput);  // fs = 10 Hz
}

// filtfilt applies |H|^2: at fc the amplitude is 1/2 (-6.02 dB), with zero phase.
TEST(Butterworth, ForwardBackwardHalvesAmplitudeAtCutoffWithZeroPhase) {
  const double fs = 100, fc = 6;
  const auto s = butterworth4_lowpass(fc, fs);
  for (double f : {2.0, 6.0, 9.0}) {
    const auto x = sine(f, fs, 2000);
    const auto y = filtfilt(s, x);
    const Fit fit = fit_sine(y, 2 * kPi * f, 1 / fs, 300, 1700);
    const double expected = gain(s, f, fs) * gain(s, f, fs);
    EXPECT_NEAR(fit.amplitude, expected, 1e-6) << f;
    EXPECT_NEAR(fit.phase, 0, 1e-6) << f;
  }
  EXPECT_NEAR(20 * std::log10(gain(s, fc, fs) * gain(s, fc, fs)), -6.0206, 1e-4);
}

TEST(Butterworth, ConstantPassesExactlyAndShortSignalsWork) {
  const auto s = butterworth4_lowpass(6, 100);
  for (double v : filtfilt(s, std::vector<double>(50, 0.7))) EXPECT_NEAR(v, 0.7, 1e-12);
  for (double v : filtfilt(s, std::vector<double>(3, 0.2))) EXPECT_NEAR(v, 0.2, 1e-12);
}

TEST(Rates, CentralDifferencesAreSecondOrderOnACubicExact) {
  // Second-order formulas differentiate a quadratic exactly, everywhere.
  std::vector<double> th;
  const double dt = 0.01;
  for (int i = 0; i < 20; ++i) th.push_back(0.3 + 1.2 * i * dt - 4.0 * (i * dt) * (i * dt));
  const Rates r = flexion_rates(th, dt, 0);
  for (int i = 0; i < 20; ++i) {
    EXPECT_NEAR(r.omega[i], 1.2 - 8.0 * i * dt, 1e-10) << i;
    EXPECT_NEAR(r.alpha[i], -8.0, 1e-8) << i;
  }
}

TEST(Rates, SineDerivativesAgainstAnalyticAndTheirOrder) {
  // theta = A sin(2 pi f t): omega = A w cos, alpha = -A w^2 sin. Central
  // differences err by (w dt)^2 / 6 (omega) and / 12 (alpha) relative;
  // the filter's |H|^2 at 1 Hz for fc 6 Hz is 1 - 6e-7.
  const double f = 1, w = 2 * kPi * f, A = 0.8;
  double err_prev = 0;
  for (double fs : {100.0, 200.0}) {
    const double dt = 1 / fs;
    const auto th = sine(f, fs, size_t(3 * fs), A);
    const Rates r = flexion_rates(th, dt, 6);
    double err_w = 0, err_a = 0;
    const size_t edge = size_t(0.5 * fs);  // the filter's edge transient (~3 / fc) is excluded
    for (size_t i = edge; i + edge < th.size(); ++i) {
      const double t = double(i) * dt;
      err_w = std::max(err_w, std::abs(r.omega[i] - A * w * std::cos(w * t)));
      err_a = std::max(err_a, std::abs(r.alpha[i] + A * w * w * std::sin(w * t)));
    }
    const double wdt2 = (w * dt) * (w * dt);
    EXPECT_LT(err_w, A * w * (wdt2 / 6 * 1.05 + 2e-6)) << fs;
    EXPECT_LT(err_a, A * w * w * (wdt2 / 12 * 1.05 + 2e-6)) << fs;
    const Rates raw = flexion_rates(th, dt, 0);  // no filter: error ratio 4 per halving
    double e = 0;
    for (size_t i = 1; i + 1 < th.size(); ++i)
      e = std::max(e, std::abs(raw.omega[i] - A * w * std::cos(w * double(i) * dt)));
    if (err_prev > 0) {
      EXPECT_NEAR(err_prev / e, 4.0, 0.05);
    }
    err_prev = e;
  }
}

TEST(Rates, FilterRemovesNoiseAboveCutoff) {
  // A 1 Hz motion plus a 20 Hz ripple: the filtered omega follows the 1 Hz part.
  const double fs = 100, dt = 1 / fs, w = 2 * kPi;
  std::vector<double> th = sine(1, fs, 400, 0.8);
  for (size_t i = 0; i < th.size(); ++i) th[i] += 0.01 * std::sin(2 * kPi * 20 * double(i) * dt);
  const Rates r = flexion_rates(th, dt, 6);
  // The ripple would add 0.01 * 2 pi 20 = 1.26 rad/s to omega; the filter
  // leaves |H(20)|^2 = 2e-4 of it.
  for (size_t i = 30; i + 30 < th.size(); ++i)
    EXPECT_NEAR(r.omega[i], 0.8 * w * std::cos(w * double(i) * dt), 0.02) << i;
}

}  // namespace
}  // namespace kneering
