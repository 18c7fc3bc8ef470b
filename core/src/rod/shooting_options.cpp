#include "kneering/rod/shooting_options.hpp"

#include <cmath>

#include "kneering/common/errors.hpp"

namespace kneering {

namespace {
bool check(bool ok, const std::string& name, double value, const std::string& range, std::string* error) {
  if (!ok && error) *error = "solver option " + name + " = " + format_number(value) + " is out of range " + range;
  return ok;
}
}  // namespace

bool ShootingOptions::IsValid(std::string* error) const {
  if (integrator != Integrator::RK4 && integrator != Integrator::Extrapolation8) {
    if (error) *error = "solver option integrator: only rk4 and extrapolation8 are offered (adaptive rk45 is not)";
    return false;
  }
  return check(nodes >= 2 && nodes <= 200, "nodes", nodes, "[2, 200]", error) &&
         check(steps_per_segment >= 1 && steps_per_segment <= 10000, "steps_per_segment", steps_per_segment,
               "[1, 10000]", error) &&
         check(tolerance > 0 && tolerance <= 1e-2, "tolerance", tolerance, "(0, 1e-2]", error) &&
         check(max_iterations >= 1 && max_iterations <= 1000, "max_iterations", max_iterations, "[1, 1000]", error) &&
         check(alpha > 0 && alpha <= 1, "alpha", alpha, "(0, 1]", error) &&
         check(fd_step > 0 && fd_step <= 1e-2, "fd_step", fd_step, "(0, 1e-2]", error) &&
         check(max_halvings >= 0 && max_halvings <= 30, "max_halvings", max_halvings, "[0, 30]", error);
}

std::string ShootingSummary::BriefReport() const {
  const std::string numbers = std::to_string(iterations) + " iterations, residual " + format_number(residual) + ", " +
                              format_number(wall_time_s * 1e3) + " ms";
  switch (termination) {
    case Termination::Converged:
      return "converged in " + numbers;
    case Termination::NotSolved:
      return message;
    default:
      return message + " (" + numbers + ")";
  }
}

}  // namespace kneering
