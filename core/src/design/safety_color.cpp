// The map colours of a safety factor (safety_color.hpp).
#include "kneering/design/safety_color.hpp"

#include <algorithm>
#include <cmath>

namespace kneering {

namespace {
Rgb mix(const unsigned char (&a)[3], const unsigned char (&b)[3], double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto c = [t](unsigned char x, unsigned char y) { return (x + t * (y - x)) / 255.0; };
  return {c(a[0], b[0]), c(a[1], b[1]), c(a[2], b[2])};
}
constexpr unsigned char kFailDark[3] = {165, 0, 38}, kFailLight[3] = {244, 109, 67};
constexpr unsigned char kMarginalLow[3] = {253, 174, 97}, kMarginalHigh[3] = {254, 224, 139};
constexpr unsigned char kPassLight[3] = {166, 217, 106}, kPassDark[3] = {26, 120, 65};
}  // namespace

Rgb safety_rgb(double n, double target) {
  if (!(n > 0)) return mix(kFailDark, kFailDark, 0);
  const double l = std::log(n);
  if (n < 1) return mix(kFailDark, kFailLight, (l - std::log(kSafetyScaleLo)) / -std::log(kSafetyScaleLo));
  if (n < target) return mix(kMarginalLow, kMarginalHigh, l / std::log(target));
  return mix(kPassLight, kPassDark, (l - std::log(target)) / std::log(kSafetyScaleHiFactor));
}

}  // namespace kneering
