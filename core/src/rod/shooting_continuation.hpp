#pragma once
// Continuation in the load factor (docs/SOLVER.md "Load steps"): a warm start
// tried first, then lambda = 0 -> 1 in equal steps, each halved on failure.
#include <memory>
#include <string>

#include "shooting_newton.hpp"

namespace kneering::rod {

// Load stepping 0 -> 1 with halving; or a single step from a warm start.
template <class F>
Eigen::VectorXd solve_steps(const Shooter<F>& sh, int load_steps, const RodSolveRequest& req, ShootingSummary& sum,
                            std::shared_ptr<ShootingJacobian>& jac, Probe<F>* probe) {
  const ShootingOptions& o = sh.options();
  std::string why;
  if (req.warm && req.warm->size() == kStateSize * sh.nodes() && req.warm->allFinite()) {
    Eigen::VectorXd x = *req.warm;
    const bool chord = req.warm_jacobian && req.warm_jacobian->nodes == sh.nodes() &&
                       req.warm_jacobian->formulation == sh.formulation() &&
                       req.warm_jacobian->options_tag == sh.options_tag();
    if (chord) jac = std::make_shared<ShootingJacobian>(*req.warm_jacobian);
    const StepResult r = ShootingNewton<F>(sh, sum).solve(x, 1.0, jac, chord, probe, why);
    if (r == StepResult::Converged) {
      sum.termination = Termination::Converged;
      sum.message = "converged (warm start)";
      return x;
    }
    jac.reset();
    if (probe) probe->valid = false;
  }
  // Continuation in the load factor: secant predictor from the last two
  // converged steps, the previous step's Jacobian as the chord Jacobian.
  Eigen::VectorXd x = sh.undeformed_guess(), x_prev;
  double lambda = 0, lambda_prev = 0, step = 1.0 / load_steps;
  int halvings = 0;
  while (lambda < 1.0) {
    const double next = std::min(1.0, lambda + step);
    Eigen::VectorXd trial = x;
    if (x_prev.size() == x.size()) trial += (next - lambda) / (lambda - lambda_prev) * (x - x_prev);
    std::shared_ptr<ShootingJacobian> j = jac;
    const StepResult r = ShootingNewton<F>(sh, sum).solve(trial, next, j, static_cast<bool>(j), nullptr, why);
    if (r == StepResult::Converged) {
      x_prev = x;
      lambda_prev = lambda;
      x = trial;
      lambda = next;
      jac = j;
      ++sum.load_steps;
      continue;
    }
    jac.reset();
    x_prev.resize(0);
    if (r == StepResult::Singular) {
      sum.termination = Termination::Singular;
      sum.message = why;
      return x;
    }
    if (++halvings > o.max_halvings) {
      sum.termination = r == StepResult::SingularFrame ? Termination::Singular : Termination::NoConvergence;
      sum.message = why + "; load step halved " + std::to_string(o.max_halvings) +
                    " times (max_halvings), last converged load factor " + format_number(lambda);
      return x;
    }
    step /= 2;
  }
  sum.termination = Termination::Converged;
  sum.message = "converged";
  return x;
}

}  // namespace kneering::rod
