#pragma once
// The colour of a safety factor n on the design maps (GUI and CLI): reds below
// 1 (fail), oranges from 1 to the target (marginal), greens above it (pass),
// each band shaded on a log scale (darker further from the band edges).

namespace kneering {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

// The log scale's ends: n = kSafetyScaleLo .. kSafetyScaleHiFactor x target.
inline constexpr double kSafetyScaleLo = 0.2, kSafetyScaleHiFactor = 8.0;
// n <= 0 or NaN: the darkest red.
Rgb safety_rgb(double n, double target);

}  // namespace kneering
