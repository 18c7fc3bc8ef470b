// Multiple shooting with Newton (Appendix, A.1-A.4) for both rod
// formulations: the public entry points. The concepts live beside it:
// shooting_normalization (units, end rows), shooter (the system C, DC and the
// condensed step), shooting_newton (Newton, chord + Broyden, stopping rules),
// shooting_continuation (load steps), shooting_tangent (dx/dp), rod_stations
// (the shape in SI).
#include <chrono>
#include <memory>

#include "kneering/common/errors.hpp"
#include "kneering/rod/rod_problem.hpp"
#include "rod_stations.hpp"
#include "shooting_continuation.hpp"
#include "shooting_tangent.hpp"

namespace kneering {
namespace rod {
namespace {

template <class F>
RodSolution solve_with(const RodProblem& p, const ShootingOptions& o, const RodSolveRequest& req) {
  const auto t0 = std::chrono::steady_clock::now();
  const Normalized n = normalize(p);
  const Shooter<F> sh(n, o);
  RodSolution sol;
  ShootingSummary& sum = sol.summary;
  sum.message.clear();
  std::shared_ptr<ShootingJacobian> jac;
  Probe<F> probe;
  const bool probing = req.tangent.active() && req.tangent.guess;
  if (req.tangent.active()) check_tangent_request(p, req.tangent);
  if (probing) probe.direction = req.tangent.guess;
  try {
    sol.unknowns = solve_steps(sh, p.load_steps, req, sum, jac, probing ? &probe : nullptr);
  } catch (const PaperSingularity& e) {
    sum.termination = Termination::Singular;
    sum.message = singular_frame_message(e, n.len);
  }
  if (sum.IsSolutionUsable() && req.tangent.active()) {
    try {
      sol.tangent = tangent_of(sh, req.tangent, sol.unknowns, jac, probe);
    } catch (const PaperSingularity& e) {
      sol.tangent.message = singular_frame_message(e, n.len) + " (tangent)";
    }
  }
  if (sum.IsSolutionUsable()) {
    jac->formulation = sh.formulation();
    jac->options_tag = sh.options_tag();
    sol.jacobian = jac;
    try {
      sample_solution(sh, sol.unknowns, req.min_stations, sol);
    } catch (const PaperSingularity& e) {
      sum.termination = Termination::Singular;
      sum.message = "paper formulation singular: T11 = " + format_number(e.T11) + " while sampling the shape";
      sol.shape.clear();
    }
  }
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

template <class F>
ShootingSystem system_with(const RodProblem& p, const ShootingOptions& o, const Eigen::VectorXd& x) {
  const Normalized n = normalize(p);
  const Shooter<F> sh(n, o);
  const int m = sh.nodes(), N = kStateSize;
  if (x.size() != N * m)
    throw InvalidInput("shooting unknowns have size " + std::to_string(x.size()) + ", expected " +
                       std::to_string(N * m));
  ShootingJacobian jac;
  const auto res = sh.evaluate(x, 1.0, &jac);
  ShootingSystem out;
  out.C.resize(N * m);
  out.DC = Eigen::MatrixXd::Zero(N * m, N * m);
  for (int i = 0; i + 1 < m; ++i) {
    out.C.segment(N * i, N) = res.C[i];
    out.DC.block(N * i, N * i, N, N) = jac.Phi[i];
    out.DC.block(N * i, N * (i + 1), N, N) = -Mat13::Identity();
  }
  out.C.segment(N * (m - 1), N) = res.g;
  out.DC.block(N * (m - 1), 0, N, N) = jac.B0;
  out.DC.block(N * (m - 1), N * (m - 1), N, N) += jac.BL;
  return out;
}

}  // namespace
}  // namespace rod

ShootingSystem shooting_system(const RodProblem& problem, const ShootingOptions& options, Formulation formulation,
                               const Eigen::VectorXd& x) {
  problem.validate();
  std::string error;
  if (!options.IsValid(&error)) throw InvalidInput(error);
  if (formulation == Formulation::Paper) return rod::system_with<rod::PaperRod>(problem, options, x);
  return rod::system_with<rod::QuaternionRod>(problem, options, x);
}

RodSolution solve_rod(const RodProblem& problem, const ShootingOptions& options, const RodSolveRequest& request) {
  problem.validate();
  std::string error;
  if (!options.IsValid(&error)) throw InvalidInput(error);
  if (request.formulation == Formulation::Paper) return rod::solve_with<rod::PaperRod>(problem, options, request);
  return rod::solve_with<rod::QuaternionRod>(problem, options, request);
}

}  // namespace kneering
