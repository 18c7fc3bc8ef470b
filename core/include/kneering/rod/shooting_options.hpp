#pragma once
// Options and summary of the multiple-shooting Newton solver (Appendix, A.1-A.4).
#include <string>
#include <vector>

namespace kneering {

enum class JacobianKind { FiniteDifference, Variational };
// Fixed-step integrators of the shooting segments (docs/SOLVER.md):
// RK4 = classical Runge-Kutta (order 4, 4 evaluations per step);
// RK45 = adaptive Dormand-Prince: NOT offered (adaptive steps make C(x)
// non-smooth for Newton; IsValid rejects it);
// Extrapolation8 = Gragg-Bulirsch-Stoer with the fixed sequence 2, 4, 6, 8
// (order 8, 21 evaluations per step).
enum class Integrator { RK4, RK45, Extrapolation8 };

struct ShootingOptions {
  int nodes = 8;  // m shooting nodes (m-1 segments), >= 2
  Integrator integrator = Integrator::Extrapolation8;
  int steps_per_segment = 4;  // fixed integrator steps on each segment, >= 1
  double tolerance = 1e-10;   // stop when ||C||_inf < tolerance (normalized units, MODEL.md §5)
  int max_iterations = 50;    // Newton iterations per solve (per load step)
  double alpha = 1.0;         // Newton step coefficient of (A.4), 0 < alpha <= 1
  // After an exact Newton step, halve alpha (up to 6 times) while ||C||_inf
  // does not fall; false = the paper's fixed alpha.
  bool line_search = false;
  // DC: forward differences (the paper's way, and 2.5x faster here than the
  // forward-mode variational equations) or Variational (exact derivative of
  // the discrete flow). Both converge to the same solution (docs/SOLVER.md).
  JacobianKind jacobian = JacobianKind::FiniteDifference;
  double fd_step = 1e-7;  // relative finite-difference step for DC
  int max_halvings = 8;   // continuation: halve a failed step at most this often

  // True if every option is in range; otherwise *error names the option, its
  // value and the allowed range.
  bool IsValid(std::string* error) const;
};

// Invalid options or problems are not a termination: solve_rod throws
// InvalidInput for them (docs/ARCHITECTURE.md "Outcomes: exceptions for bad input, a status for numerical failure").
enum class Termination {
  NotSolved,      // Solve was not called
  Converged,      // ||C|| < tolerance
  NoConvergence,  // max_iterations reached, or continuation step too small
  Singular,       // singular DC or the paper formulation's T11 -> -1
};

struct ShootingSummary {
  Termination termination = Termination::NotSolved;
  std::string message = "Solve was not called";
  int iterations = 0;            // Newton iterations, summed over load steps
  int jacobian_evaluations = 0;  // times DC was built (chord iterations reuse it)
  int load_steps = 0;            // load steps that converged (0 for a warm start)
  double residual = 0;           // final ||C||_inf (normalized)
  double wall_time_s = 0;
  std::vector<double> history;  // ||C||_inf at every residual evaluation (the first is the start)

  bool IsSolutionUsable() const { return termination == Termination::Converged; }
  // "converged in 4 iterations, residual 3.1e-13, 0.21 ms" or the failure with numbers.
  std::string BriefReport() const;
};

}  // namespace kneering
