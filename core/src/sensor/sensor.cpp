// The ring as a knee sensor (Section V): calibration X_e(theta), its
// inversion, and the knee forces (6a-c) at the estimated theta.
#include "kneering/sensor/sensor.hpp"

#include <algorithm>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/studies/study.hpp"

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
      throw InvalidInput(
          "X_e(theta) of this ring is not strictly monotonic on the calibration range: it turns at theta = " +
          format_number(rad_to_deg(theta[i - 1])) + " deg (X_e = " + mm(xe[i - 1]) + "); narrow the calibration range");
  return increasing;
}

}  // namespace

// NOLINTNEXTLINE(performance-unnecessary-value-param): the public constructor takes its inputs by value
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
  impl_ = std::make_unique<Impl>(
      Impl{RingModel(design, solver, formulation), body, options, std::move(sols), std::move(thetas), {}, true});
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

namespace {

// The root of f(theta) = X_e(theta) - xe in a bracket [a, b] of the table.
struct Bracket {
  double a, b, fa, fb;
};

// Regula falsi with the Illinois modification (halve the kept end's value
// when the same end is kept twice), on the real solver.
class Inversion {
 public:
  Inversion(const RingModel& model, const SensorOptions& o, const RingSolution& start, Bracket br, double xe)
      : model_(model), o_(o), warm_(start), sol_(start), br_(br), xe_(xe) {
    f_ = start.Xe - xe;
    theta_ = std::abs(br.fa) < std::abs(br.fb) ? br.a : br.b;
    theta_prev_ = theta_ == br.a ? br.b : br.a;
    f_prev_ = theta_ == br.a ? br.fb : br.fa;
  }

  // Iterates until a stop criterion of SensorOptions holds; returns the solves spent.
  int run() {
    const double tol = o_.xe_tolerance * model_.design().R;
    int solves = 0;
    while (std::abs(f_) > tol && correction() > o_.theta_tolerance && br_.b - br_.a > 1e-13) {
      if (solves >= o_.max_iterations)
        throw RingSolveFailed("sensor inversion did not converge for X_e = " + mm(xe_) + " after " +
                              std::to_string(solves) + " ring solves: |X_e(theta) - X_e| = " + mm(std::abs(f_)) +
                              " > tolerance " + mm(tol));
      step();
      ++solves;
    }
    return solves;
  }
  double theta() const { return theta_; }
  const RingSolution& solution() const { return sol_; }

 private:
  // Predicted secant correction |f| / |slope|, rad, from the last two evaluations.
  double correction() const {
    return std::abs(f_) * std::abs(theta_ - theta_prev_) / std::max(std::abs(f_ - f_prev_), 1e-300);
  }

  void step() {
    Bracket& k = br_;
    double t = (k.a * k.fb - k.b * k.fa) / (k.fb - k.fa);
    if (!(t > k.a && t < k.b)) t = 0.5 * (k.a + k.b);
    sol_ = model_.solve(t, &warm_);
    if (!sol_.summary.IsSolutionUsable())
      throw RingSolveFailed("ring solve failed at theta = " + format_number(rad_to_deg(t)) + " deg: residual " +
                            format_number(sol_.summary.residual) + " (" + sol_.summary.BriefReport() + ")");
    theta_prev_ = theta_, f_prev_ = f_;
    theta_ = t, f_ = sol_.Xe - xe_;
    if ((f_ < 0) == (k.fa < 0)) {
      k.a = t, k.fa = f_;
      if (side_ == -1) k.fb *= 0.5;
      side_ = -1;
    } else {
      k.b = t, k.fb = f_;
      if (side_ == 1) k.fa *= 0.5;
      side_ = 1;
    }
  }

  const RingModel& model_;
  const SensorOptions& o_;
  const RingSolution& warm_;  // the nearest calibration solution
  RingSolution sol_;
  Bracket br_;
  double xe_, f_ = 0, theta_ = 0, theta_prev_ = 0, f_prev_ = 0;
  int side_ = 0;
};

}  // namespace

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
  // The table interval [i, i+1] whose X_e values enclose xe.
  const double sign = p.increasing ? 1.0 : -1.0;
  size_t i = 0;
  while (i + 2 < p.xe.size() && sign * (p.xe[i + 1] - xe) < 0) ++i;
  const Bracket br{p.theta[i], p.theta[i + 1], p.xe[i] - xe, p.xe[i + 1] - xe};
  const size_t nearest = std::abs(br.fa) < std::abs(br.fb) ? i : i + 1;
  Inversion inv(p.model, p.options, p.calibration[nearest], br, xe);
  e.solves = inv.run();
  e.theta = inv.theta();
  e.xe_residual = inv.solution().Xe - xe;
  e.calf = inv.solution().calf;
  e.forces = inverse_dynamics(p.model.design().knee, e.theta, p.model.design().knee_geometry, p.body, e.calf);
  return e;
}

}  // namespace kneering
