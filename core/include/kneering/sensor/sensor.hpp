#pragma once
// The paper's application (Section V): the ring as a knee sensor. From a
// measured calf-foot slide X_e, estimate the flexion angle theta by inverting
// the calibration curve X_e(theta) of a ring design, then the knee forces
// f_n, f_theta, tau_a (6a-c) with the ring's own calf loads at that theta.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kneering/common/params.hpp"
#include "kneering/knee/knee_dynamics.hpp"
#include "kneering/ring/ring.hpp"

namespace kneering {

struct SensorOptions {
  double theta_min_deg = 0.0;    // calibration sweep, [0, 150] deg
  double theta_max_deg = 120.0;  // (theta_min, 150] deg
  double step_deg = 1.0;         // (0, 30] deg
  // Inversion stop, on the real solver: |X_e(theta) - X_e measured| <=
  // xe_tolerance * R, or the secant's predicted correction |f / f'| <=
  // theta_tolerance, or the bracket narrower than 1e-13 rad.
  double xe_tolerance = 1e-12;
  double theta_tolerance = 1e-10;  // rad
  int max_iterations = 60;         // safeguarded secant steps (each one ring solve)

  // Throws InvalidInput naming the option, its value and the allowed range.
  void validate() const;
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct SensorEstimate {
  double xe = 0;              // the measured X_e, m
  bool in_range = false;      // X_e within the calibrated range
  std::string message;        // empty when in range; else the value and the range
  double theta = kNaN;        // estimated flexion angle, rad
  CalfLoads calf;             // ring loads on the calf at theta
  KneeForces forces;          // (6a-c) with those loads; NaN when out of range
  double xe_residual = kNaN;  // X_e(theta) - xe of the final ring solve, m
  int solves = 0;             // ring solves spent on the inversion
};

class Sensor {
 public:
  // Builds the calibration X_e(theta) by a continuation sweep of the design
  // and checks that it is strictly monotonic. Throws InvalidInput for bad
  // inputs or a non-monotonic curve (naming where it turns), and
  // RingSolveFailed (study.hpp) naming theta and the residual if a calibration solve fails.
  Sensor(RingDesign design, LegBody body = {}, ShootingOptions solver = {},
         Formulation formulation = Formulation::Quaternion, SensorOptions options = {});
  ~Sensor();
  Sensor(Sensor&&) noexcept;
  Sensor& operator=(Sensor&&) noexcept;

  const RingDesign& design() const;
  const std::vector<double>& calibration_theta() const;  // rad
  const std::vector<double>& calibration_xe() const;     // m
  double xe_min() const;                                 // calibrated range of X_e, m
  double xe_max() const;

  // theta from X_e by bracketing in the calibration table, then safeguarded
  // secant (Illinois) steps on the real solver, warm-started from the nearest
  // calibration solution. Out of range: in_range = false with a message, no
  // throw. Throws RingSolveFailed (study.hpp) if a ring solve fails or the inversion
  // does not reach xe_tolerance (with the residual).
  SensorEstimate estimate(double xe) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering
