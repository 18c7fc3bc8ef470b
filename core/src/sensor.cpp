// The ring as a knee sensor (Section V): calibration X_e(theta), its
// inversion, and the knee forces (6a-c) at the estimated theta.
#include "kneering/sensor.hpp"

#include <algorithm>
#include <cmath>

#include "kneering/errors.hpp"
#include "kneering/study.hpp"

namespace kneering {

void SensorOptions::validate() const {
  require_in_range("calibration theta_min", theta_min_deg, kThetaMinDeg, kThetaMaxDeg, "deg");
  require_in_range("calibration theta_max", theta_max_deg, theta_min_deg + 1e-6, kThetaMaxDeg, "deg");
  require_in_range("calibration step", step_deg, 1e-3, 30, "deg");
  require_in_range("xe_tolerance", xe_tolerance, 1e-15, 1e-3);
  require_in_range("theta_tolerance", theta_tolerance, 1e-15, 1e-3, "rad");
  require_in_range("max_iterations", max_iterations, 1, 1000);
}

struct Sensor::Impl {
  RingModel model;
  LegBody body;
  SensorOptions options;
  std::vector<RingSolution> calibration;
  std::vector<double> theta, xe;
  bool increasing = true;
};

namespace {

std::string mm(double m) { return format_number(m_to_mm(m)) + " mm"; }

// Strict monotonicity of X_e over the calibration (else the inversion is ambiguous).
bool check_monotonic(const std::vector<double>& theta, const std::vector<double>& xe) {
  const bool increasing = xe.back() > xe.front();
  for (size_t i = 1; i < xe.size(); ++i)
    if ((xe[i] > xe[i - 1]) != increasing || xe[i] == xe[i - 1])
      throw InvalidInput("X_e(theta) of this ring is not strictly monotonic on the calibration range: it turns at theta = " +
                         format_number(rad_to_deg(theta[i - 1])) + " deg (X_e = " + mm(xe[i - 1]) +
                         "); narrow the calibration range");
  return increasing;
}

}  // namespace

Sensor::Sensor(RingDesign design, LegBody body, ShootingOptions solver, Formulation formulation,
               SensorOptions options) {
  design.validate();
  body.validate();
  options.validate();
  StudySettings grid;
  grid.theta_min_deg = options.theta_min_deg;
  grid.theta_max_deg = options.theta_max_deg;
  grid.theta_step_deg = options.step_deg;
  std::vector<double> thetas = grid.thetas();
  if (thetas.size() < 2) throw InvalidInput("the calibration needs at least two angles");
  auto sols = solve_ring_sweep(design, thetas, solver, formulation);
  impl_ = std::make_unique<Impl>(Impl{RingModel(design, solver, formulation), body, options, std::move(sols),
                                      std::move(thetas), {}, true});
  for (const RingSolution& s : impl_->calibration) impl_->xe.push_back(s.Xe);
  impl_->increasing = check_monotonic(impl_->theta, impl_->xe);
}

Sensor::~Sensor() = default;
Sensor::Sensor(Sensor&&) noexcept = default;
Sensor& Sensor::operator=(Sensor&&) noexcept = default;
const RingDesign& Sensor::design() const { return impl_->model.design(); }
const std::vector<double>& Sensor::calibration_theta() const { return impl_->theta; }
const std::vector<double>& Sensor::calibration_xe() const { return impl_->xe; }
double Sensor::xe_min() const { return std::min(impl_->xe.front(), impl_->xe.back()); }
double Sensor::xe_max() const { return std::max(impl_->xe.front(), impl_->xe.back()); }

SensorEstimate Sensor::estimate(double xe) const {
  const Impl& p = *impl_;
  SensorEstimate e;
  e.xe = xe;
  if (!std::isfinite(xe) || xe < xe_min() || xe > xe_max()) {
    e.message = "X_e = " + mm(xe) + " is outside the calibrated range [" + mm(xe_min()) + ", " + mm(xe_max()) +
                "] (theta " + format_number(p.options.theta_min_deg) + ".." + format_number(p.options.theta_max_deg) +
                " deg)";
    e.forces.f_n = e.forces.f_theta = e.forces.tau_a = kNaN;
    return e;
  }
  e.in_range = true;
  // Bracket [a, b] of the table with f(a), f(b) of opposite signs (or zero).
  const double sign = p.increasing ? 1.0 : -1.0;
  size_t i = 0;
  while (i + 2 < p.xe.size() && sign * (p.xe[i + 1] - xe) < 0) ++i;
  double a = p.theta[i], b = p.theta[i + 1];
  double fa = p.xe[i] - xe, fb = p.xe[i + 1] - xe;
  const double tol = p.options.xe_tolerance * p.model.design().R;
  const RingSolution* warm = &p.calibration[std::abs(fa) < std::abs(fb) ? i : i + 1];
  RingSolution sol = std::abs(fa) < std::abs(fb) ? p.calibration[i] : p.calibration[i + 1];
  double f = std::abs(fa) < std::abs(fb) ? fa : fb;
  double theta = std::abs(fa) < std::abs(fb) ? a : b;
  int side = 0;  // Illinois: which end was kept last time
  // Predicted secant correction |f| / |slope|, rad, the slope from the last
  // two (unscaled) evaluations.
  double theta_prev = theta == a ? b : a, f_prev = theta == a ? fb : fa;
  auto correction = [&] { return std::abs(f) * std::abs(theta - theta_prev) / std::max(std::abs(f - f_prev), 1e-300); };
  while (std::abs(f) > tol && correction() > p.options.theta_tolerance && b - a > 1e-13) {
    if (e.solves >= p.options.max_iterations)
      throw RingSolveFailed("sensor inversion did not converge for X_e = " + mm(xe) + " after " +
                               std::to_string(e.solves) + " ring solves: |X_e(theta) - X_e| = " + mm(std::abs(f)) +
                               " > tolerance " + mm(tol));
    double t = (a * fb - b * fa) / (fb - fa);  // regula falsi inside the bracket
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    sol = p.model.solve(t, warm);
    ++e.solves;
    if (!sol.summary.IsSolutionUsable())
      throw RingSolveFailed("ring solve failed at theta = " + format_number(rad_to_deg(t)) + " deg: residual " +
                               format_number(sol.summary.residual) + " (" + sol.summary.BriefReport() + ")");
    theta_prev = theta, f_prev = f;
    f = sol.Xe - xe;
    theta = t;
    if ((f < 0) == (fa < 0)) {
      a = t, fa = f;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = t, fb = f;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  e.theta = theta;
  e.xe_residual = sol.Xe - xe;
  e.calf = sol.calf;
  e.forces = inverse_dynamics(p.model.design().knee, e.theta, p.model.design().knee_geometry, p.body, e.calf);
  return e;
}

}  // namespace kneering
