#pragma once
// The tangent of a converged solution with respect to a parameter of the end
// conditions (docs/SOLVER.md "Tangent"), by the implicit function theorem.
#include <memory>
#include <string>

#include "kneering/common/errors.hpp"
#include "shooting_newton.hpp"

namespace kneering::rod {

// The tangent t = dx/dp at a converged x (implicit function theorem): DC t =
// -dC/dp, where only the boundary rows depend on p: dg/dp by central
// differences of g at p -+ step (cheap: no integration). Solved by iterative
// refinement with the chord Jacobian J: t <- t - J^{-1} (DC t + dC/dp), with DC t
// exact (Shooter::directional, about 1.2 residual evaluations; finite
// differences of the residual lose 1e-4 of t to rounding, amplified by the
// stiff DC^{-1}); when J contracts too slowly, DC is rebuilt at x.
inline bool same_rod(const RodProblem& a, const RodProblem& b) {
  return a.length == b.length && a.curvature == b.curvature && a.stiffness.EA == b.stiffness.EA &&
         a.stiffness.GJ == b.stiffness.GJ && a.stiffness.EI22 == b.stiffness.EI22 &&
         a.stiffness.EI33 == b.stiffness.EI33 && a.distributed_force == b.distributed_force &&
         a.distributed_moment == b.distributed_moment && a.reference_position == b.reference_position &&
         a.reference_frame == b.reference_frame && a.reference_length == b.reference_length;
}

inline void check_tangent_request(const RodProblem& p, const RodTangentRequest& req) {
  if (!(req.step > 0 && std::isfinite(req.step)))
    throw InvalidInput("tangent: the parameter step " + format_number(req.step) + " must be positive");
  if (!same_rod(p, *req.minus) || !same_rod(p, *req.plus))
    throw InvalidInput("tangent: the problems at p -+ step must differ only in their end conditions");
  req.minus->validate();
  req.plus->validate();
}

// first: DC guess at x from the Newton solve's last evaluation (Probe), if any.
template <class F>
RodTangent tangent_of(const Shooter<F>& sh, const RodTangentRequest& req, const Eigen::VectorXd& x,
                      std::shared_ptr<ShootingJacobian>& jac, const Probe<F>& first) {
  using Sh = Shooter<F>;
  const int m = sh.nodes(), N = kStateSize;
  const Normalized nm = normalize(*req.minus), np = normalize(*req.plus);
  const Sh shm(nm, sh.options()), shp(np, sh.options());
  const RodCoefficients c = at_load(sh.normalized(), 1.0);
  const Vec13 x0 = Sh::node(x, 0), xL = Sh::node(x, m - 1);
  const Vec13 g_p = (shp.boundary(x0, xL, c, 1.0) - shm.boundary(x0, xL, c, 1.0)) / (2 * req.step);

  RodTangent out;
  typename Sh::Residual rho;  // the residual of the linear system DC t + dC/dp
  rho.C.assign(m - 1, Vec13::Zero());
  Eigen::VectorXd t = Eigen::VectorXd::Zero(N * m), dt;
  if (req.guess && req.guess->size() == N * m && req.guess->allFinite()) t = *req.guess;
  double previous = std::numeric_limits<double>::infinity();
  constexpr double kTolerance = 1e-6;  // relative correction at which t is kept (its error ~ the rate x this)
  constexpr int kMaxProducts = 8;
  bool use_first = first.valid && req.guess && t.size() == req.guess->size();
  for (;;) {
    const double t_norm = t.cwiseAbs().maxCoeff();
    if (use_first) {
      rho = first.slope;  // rho = DC t + dC/dp
      rho.g += g_p;
      use_first = false;
    } else if (t_norm > 0) {
      rho = sh.evaluate_dual(x, t, 1.0).slope;  // rho = DC t + dC/dp
      ++out.products;
      rho.g += g_p;
    } else {
      rho.g = g_p;
    }
    if (!sh.newton_step(rho, *jac, dt)) {
      out.message = "tangent: singular Jacobian";
      return out;
    }
    t += dt;
    const double step = dt.cwiseAbs().maxCoeff();
    out.correction = step / std::max(t.cwiseAbs().maxCoeff(), 1e-300);
    if (t_norm > 0 && out.correction < kTolerance) break;
    if (out.products >= kMaxProducts) {
      out.message = "tangent: refinement did not converge, last correction " + format_number(out.correction) +
                    " of |t| after " + std::to_string(out.products) + " products";
      return out;
    }
    // Linear convergence at the chord Jacobian's rate: when more than 4 more
    // products would be needed, rebuild DC at x (it also serves the next warm start).
    const double rate = step / previous;
    if (t_norm > 0 && !out.fresh_jacobian && rate > 0 &&
        (rate >= 1 || std::log(kTolerance / out.correction) / std::log(rate) > 4)) {
      auto fresh = std::make_shared<ShootingJacobian>();
      sh.evaluate(x, 1.0, fresh.get());
      jac = fresh;
      out.fresh_jacobian = true;
    }
    previous = step;
  }
  out.unknowns = t;
  // d tip position / dp through the pose of the last node (no integration).
  const Vec13 tL = Sh::node(t, m - 1);
  const double eta = 1e-6 / std::max(1.0, tL.cwiseAbs().maxCoeff());
  const Vec3<double> pp = F::pose(sh.normalized().L, Vec13(xL + eta * tL), c).p;
  const Vec3<double> pm = F::pose(sh.normalized().L, Vec13(xL - eta * tL), c).p;
  out.tip_position = (pp - pm) / (2 * eta) * sh.normalized().len;
  out.converged = out.unknowns.allFinite() && out.tip_position.allFinite();
  if (!out.converged) out.message = "tangent: not finite";
  return out;
}

}  // namespace kneering::rod
