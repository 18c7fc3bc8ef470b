#include "kneering/units.hpp"

#include "kneering/errors.hpp"

namespace kneering {

void validate_theta(double theta_rad) {
  require_in_range("theta", rad_to_deg(theta_rad), kThetaMinDeg, kThetaMaxDeg, "deg");
}

}  // namespace kneering
