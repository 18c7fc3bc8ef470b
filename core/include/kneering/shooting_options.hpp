#pragma once
// Options and summary of the multiple-shooting Newton solver (Appendix, A.1-A.4).
#include <string>
#include <vector>

namespace kneering {

enum class JacobianKind { FiniteDifference, Variational };
enum class Integrator { RK4, RK45 };  // fixed-step classical RK4 | adaptive Dormand-Prince (if offered)

struct ShootingOptions {
  int nodes = 8;                 // m shooting nodes (m-1 segments), >= 2
  Integrator integrator = Integrator::RK4;
  int steps_per_segment = 16;    // fixed RK4 steps on each segment, >= 1
  double tolerance = 1e-10;      // stop when ||C||_inf < tolerance (normalized units, MODEL.md §5)
  int max_iterations = 50;       // Newton iterations per solve (per load step)
  double alpha = 1.0;            // Newton step coefficient of (A.4), 0 < alpha <= 1
  JacobianKind jacobian = JacobianKind::Variational;
  double fd_step = 1e-7;         // relative finite-difference step for DC
  int max_halvings = 8;          // continuation: halve a failed step at most this often

  // True if every option is in range; otherwise *error names the option, its
  // value and the allowed range.
  bool IsValid(std::string* error) const;
};

enum class Termination {
  NotSolved,     // Solve was not called
  Converged,     // ||C|| < tolerance
  NoConvergence, // max_iterations reached, or continuation step too small
  Singular,      // singular DC or the paper formulation's T11 -> -1
  InvalidInput,  // options or problem rejected before solving
};

struct ShootingSummary {
  Termination termination = Termination::NotSolved;
  std::string message = "Solve was not called";
  int iterations = 0;               // Newton iterations, summed over load steps
  double residual = 0;              // final ||C||_inf (normalized)
  double wall_time_s = 0;
  std::vector<double> history;      // ||C||_inf after each iteration

  bool IsSolutionUsable() const { return termination == Termination::Converged; }
  // "converged in 4 iterations, residual 3.1e-13, 0.21 ms" or the failure with numbers.
  std::string BriefReport() const;
};

}  // namespace kneering
