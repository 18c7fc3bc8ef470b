// Multiple shooting with Newton (Appendix, A.1-A.4) for both rod
// formulations, with load stepping and step halving.
//
// Unknowns: x = [x_1 ... x_m], the 13-component state at each node s_i
// (A.2). Residuals (A.3): continuity C_i = X(s_{i+1}; s_i, x_i) - x_{i+1}
// (13 (m-1)) and the boundary conditions g (13: at the root 3 position or
// force, 3 orientation or moment, and the state's norm constraint; at the
// tip 3 + 3). Newton (A.4) x <- x + alpha dx with DC dx = -C, solved by
// condensing: dx_{i+1} = Phi_i dx_i + C_i gives dx_m = G dx_1 + c and
// (B_0 + B_L G) dx_1 = -g - B_L c (a 13 x 13 system).
// Phi_i = dX(s_{i+1})/dx_i: exactly from the variational equations (forward
// differentiation of the RK4 steps: the derivative of the discrete flow) or
// by forward finite differences (as the paper).
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "kneering/common/errors.hpp"
#include "kneering/rod/rod_problem.hpp"
#include "dual.hpp"
#include "rod_formulations.hpp"
#include "rod_integrators.hpp"

namespace kneering {

using Mat13 = Eigen::Matrix<double, rod::kStateSize, rod::kStateSize>;

struct ShootingJacobian {
  std::vector<Mat13> Phi;  // dX(s_{i+1}) / dx_i
  Mat13 B0, BL;            // dg / dx_1, dg / dx_m
  Eigen::FullPivLU<Mat13> lu;  // of B_0 + B_L Phi_{m-1} ... Phi_1
  int nodes = 0;
  Formulation formulation = Formulation::Quaternion;
  long options_tag = 0;    // integrator and steps it was computed with
};

namespace rod {
namespace {

using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kStateSize, 1>>;
using Vec13 = State<double>;

// One end in normalized units, with its ramp from the undeformed pose.
struct EndSpec {
  std::array<bool, 3> position_given{};
  Eigen::Vector3d position_ref = Eigen::Vector3d::Zero(), position_target = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  bool frame_given = false;
  Eigen::Matrix3d frame_ref = Eigen::Matrix3d::Identity();
  Eigen::AngleAxisd frame_rotation{0, Eigen::Vector3d::UnitX()};  // frame_ref^T target
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double force_sign = 1;  // n = sign * applied: +1 at the tip, -1 at the root

  Eigen::Matrix3d frame_at(double lambda) const {
    return frame_ref * Eigen::AngleAxisd(lambda * frame_rotation.angle(), frame_rotation.axis()).toRotationMatrix();
  }
};

EndSpec make_end(const RodEnd& e, const Eigen::Vector3d& p_ref, const Eigen::Matrix3d& f_ref, double len,
                 double force_scale, double moment_scale, double sign) {
  EndSpec s;
  s.force_sign = sign;
  s.position_ref = p_ref / len;
  for (int i = 0; i < 3; ++i) {
    s.position_given[i] = e.position[i].has_value();
    s.position_target(i) = e.position[i] ? *e.position[i] / len : s.position_ref(i);
  }
  s.force = e.force / force_scale;
  s.moment = e.moment / moment_scale;
  s.frame_given = e.frame.has_value();
  s.frame_ref = f_ref;
  if (e.frame) s.frame_rotation = Eigen::AngleAxisd(f_ref.transpose() * *e.frame);
  return s;
}

// The normalized problem.
struct Normalized {
  double len = 1, force_scale = 1, moment_scale = 1;  // l, EI33/l^2, EI33/l
  double L = 1;                                       // normalized length
  RodCoefficients coeff;                              // loads at lambda = 1
  EndSpec root, tip;
};

Normalized normalize(const RodProblem& p) {
  Normalized n;
  n.len = p.reference_length.value_or(p.length);
  const double EI = p.stiffness.EI33;
  n.force_scale = EI / (n.len * n.len);
  n.moment_scale = EI / n.len;
  n.L = p.length / n.len;
  RodCoefficients& c = n.coeff;
  c.EA = p.stiffness.EA / n.force_scale;
  c.GJ = p.stiffness.GJ / (EI);
  c.EI22 = p.stiffness.EI22 / EI;
  c.EI33 = 1;
  c.k = p.curvature * n.len;
  c.f = p.distributed_force / (n.force_scale / n.len);
  c.l = p.distributed_moment / (n.moment_scale / n.len);
  c.undeformed = UndeformedRod(p.reference_position / n.len, p.reference_frame, c.k);
  n.root = make_end(p.root, p.reference_position, p.reference_frame, n.len, n.force_scale, n.moment_scale, -1);
  n.tip = make_end(p.tip, c.undeformed.position(n.L) * n.len, c.undeformed.frame(n.L), n.len, n.force_scale,
                   n.moment_scale, 1);
  return n;
}

RodCoefficients at_load(const Normalized& n, double lambda) {
  RodCoefficients c = n.coeff;
  c.f *= lambda;
  c.l *= lambda;
  c.distributed = c.f.squaredNorm() + c.l.squaredNorm() > 0;
  return c;
}

template <class S>
Vec3<S> orientation_error(const Eigen::Matrix3d& target, const Mat3<S>& D) {
  const Mat3<S> r = target.transpose().template cast<S>() * D;
  return Vec3<S>(S(0.5) * (r(2, 1) - r(1, 2)), S(0.5) * (r(0, 2) - r(2, 0)), S(0.5) * (r(1, 0) - r(0, 1)));
}

// Three position-or-force rows and three orientation-or-moment rows of one end.
template <class S>
void end_rows(const EndSpec& e, const Pose<S>& pose, double lambda, S* out) {
  for (int i = 0; i < 3; ++i) {
    if (e.position_given[i]) {
      out[i] = pose.p(i) - S(e.position_ref(i) + lambda * (e.position_target(i) - e.position_ref(i)));
    } else {
      out[i] = pose.n(i) - S(e.force_sign * lambda * e.force(i));
    }
  }
  if (e.frame_given) {
    const Vec3<S> err = orientation_error<S>(e.frame_at(lambda), pose.D);
    for (int i = 0; i < 3; ++i) out[3 + i] = err(i);
  } else {
    for (int i = 0; i < 3; ++i) out[3 + i] = pose.m(i) - S(e.force_sign * lambda * e.moment(i));
  }
}

template <class F>
class Shooter {
 public:
  Shooter(const Normalized& n, const ShootingOptions& o) : n_(n), o_(o), m_(o.nodes) {
    for (int i = 0; i < m_; ++i) s_.push_back(n.L * i / (m_ - 1));
  }

  int nodes() const { return m_; }
  Formulation formulation() const {
    return std::is_same_v<F, PaperRod> ? Formulation::Paper : Formulation::Quaternion;
  }
  long options_tag() const { return static_cast<long>(o_.integrator) * 100000L + o_.steps_per_segment; }
  double node_s(int i) const { return s_[i]; }

  // Undeformed state at every node (the exact solution at lambda = 0).
  Eigen::VectorXd undeformed_guess() const {
    Eigen::VectorXd x(kStateSize * m_);
    const RodCoefficients c = at_load(n_, 0);
    for (int i = 0; i < m_; ++i) {
      Pose<double> pose{c.undeformed.position(s_[i]), c.undeformed.frame(s_[i]), Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero()};
      x.segment<kStateSize>(kStateSize * i) = F::from_pose(s_[i], pose, c);
    }
    return x;
  }

  // [a, b] in `steps` fixed steps of the chosen integrator; calls visit(s, x) at each step end.
  template <class S, class Visit>
  State<S> integrate(double a, double b, int steps, State<S> x, const RodCoefficients& c, Visit&& visit) const {
    const double h = (b - a) / steps;
    const auto f = [&c](double s, const State<S>& y) { return F::rhs(s, y, c); };
    for (int k = 0; k < steps; ++k) {
      const double s = a + k * h;
      x = o_.integrator == Integrator::Extrapolation8 ? extrapolation8_step(f, s, x, h) : rk4_step(f, s, x, h);
      visit(s + h, x);
    }
    return x;
  }
  // The shape between two nodes in `steps` >= steps_per_segment steps. With
  // Extrapolation8 and steps at most 0.4 of the shooting's, by its order-6
  // member (13 instead of 21 evaluations a step): as accurate as the shooting
  // itself there, within 7e-11 of order-8 sampling over the design grid
  // (docs/SOLVER.md "Stations").
  template <class Visit>
  void sample(double a, double b, int steps, Vec13 x, const RodCoefficients& c, Visit&& visit) const {
    if (o_.integrator != Integrator::Extrapolation8 || 2 * steps < 5 * o_.steps_per_segment)
      return void(integrate(a, b, steps, x, c, visit));
    const double h = (b - a) / steps;
    const auto f = [&c](double s, const Vec13& y) { return F::rhs(s, y, c); };
    for (int k = 0; k < steps; ++k) {
      x = extrapolation6_step(f, a + k * h, x, h);
      visit(a + (k + 1) * h, x);
    }
  }
  template <class S>
  State<S> integrate(double a, double b, int steps, const State<S>& x, const RodCoefficients& c) const {
    return integrate(a, b, steps, x, c, [](double, const State<S>&) {});
  }

  template <class S>
  State<S> boundary(const State<S>& x0, const State<S>& xL, const RodCoefficients& c, double lambda) const {
    State<S> g;
    end_rows(n_.root, F::pose(0.0, x0, c), lambda, g.data());
    g(6) = F::norm_residual(x0);
    end_rows(n_.tip, F::pose(n_.L, xL, c), lambda, g.data() + 7);
    return g;
  }

  // Continuity residuals C_i (m - 1), boundary residuals g, ||.||_inf of all.
  struct Residual {
    std::vector<Vec13> C;
    Vec13 g;
    double norm = 0;
  };

  // Evaluates the residuals at x; if jac is given, also DC (Phi_i, B_0, B_L)
  // and the LU factors of the condensed matrix B_0 + B_L G.
  Residual evaluate(const Eigen::VectorXd& x, double lambda, ShootingJacobian* jac) const {
    const RodCoefficients c = at_load(n_, lambda);
    Residual res;
    res.C.resize(m_ - 1);
    const bool exact = o_.jacobian == JacobianKind::Variational;
    if (jac) jac->Phi.resize(m_ - 1);
    const int steps = o_.steps_per_segment;
    for (int i = 0; i + 1 < m_; ++i) {
      const Vec13 xi = node(x, i);
      Vec13 end;
      if (jac && exact) {
        const State<AD> xe = integrate<AD>(s_[i], s_[i + 1], steps, seeded(xi), c);
        for (int r = 0; r < kStateSize; ++r) {
          end(r) = xe(r).value();
          jac->Phi[i].row(r) = xe(r).derivatives().transpose();
        }
      } else {
        end = integrate<double>(s_[i], s_[i + 1], steps, xi, c);
        if (jac) {
          for (int j = 0; j < kStateSize; ++j) {
            Vec13 xp = xi;
            const double h = o_.fd_step * std::max(1.0, std::abs(xi(j)));
            xp(j) += h;
            jac->Phi[i].col(j) = (integrate<double>(s_[i], s_[i + 1], steps, xp, c) - end) / h;
          }
        }
      }
      res.C[i] = end - node(x, i + 1);
      res.norm = std::max(res.norm, res.C[i].cwiseAbs().maxCoeff());
    }
    const Vec13 x0 = node(x, 0), xL = node(x, m_ - 1);
    if (jac && exact) {
      const State<AD> g0 = boundary<AD>(seeded(x0), constant(xL), c, lambda);
      const State<AD> gL = boundary<AD>(constant(x0), seeded(xL), c, lambda);
      for (int r = 0; r < kStateSize; ++r) {
        res.g(r) = g0(r).value();
        jac->B0.row(r) = g0(r).derivatives().transpose();
        jac->BL.row(r) = gL(r).derivatives().transpose();
      }
    } else {
      res.g = boundary<double>(x0, xL, c, lambda);
      if (jac) {
        for (int j = 0; j < kStateSize; ++j) {
          Vec13 xp = x0, xq = xL;
          const double h0 = o_.fd_step * std::max(1.0, std::abs(x0(j)));
          const double hL = o_.fd_step * std::max(1.0, std::abs(xL(j)));
          xp(j) += h0;
          xq(j) += hL;
          jac->B0.col(j) = (boundary<double>(xp, xL, c, lambda) - res.g) / h0;
          jac->BL.col(j) = (boundary<double>(x0, xq, c, lambda) - res.g) / hL;
        }
      }
    }
    res.norm = std::max(res.norm, res.g.cwiseAbs().maxCoeff());
    if (!std::isfinite(res.norm)) res.norm = std::numeric_limits<double>::infinity();
    if (jac) {
      Mat13 G = Mat13::Identity();
      for (int i = 0; i + 1 < m_; ++i) G = jac->Phi[i] * G;
      jac->lu.compute(jac->B0 + jac->BL * G);
      jac->nodes = m_;
    }
    return res;
  }

  double residual_only(const Eigen::VectorXd& x, double lambda) const { return evaluate(x, lambda, nullptr).norm; }

  // The residual at x and DC v (exact: forward differentiation of the
  // discrete flow along v), both in the layout of a residual.
  struct DualResidual {
    Residual value, slope;
  };
  DualResidual evaluate_dual(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double lambda) const {
    const RodCoefficients c = at_load(n_, lambda);
    const auto seed = [](const Vec13& a, const Vec13& d) {
      State<Dual> y;
      for (int j = 0; j < kStateSize; ++j) y(j) = Dual(a(j), d(j));
      return y;
    };
    const auto split = [](const State<Dual>& y, Vec13& value, Vec13& slope) {
      for (int j = 0; j < kStateSize; ++j) {
        value(j) = y(j).v;
        slope(j) = y(j).d;
      }
    };
    DualResidual out;
    out.value.C.resize(m_ - 1);
    out.slope.C.resize(m_ - 1);
    Vec13 end, d_end;
    for (int i = 0; i + 1 < m_; ++i) {
      split(integrate<Dual>(s_[i], s_[i + 1], o_.steps_per_segment, seed(node(x, i), node(v, i)), c), end, d_end);
      out.value.C[i] = end - node(x, i + 1);
      out.slope.C[i] = d_end - node(v, i + 1);
      out.value.norm = std::max(out.value.norm, out.value.C[i].cwiseAbs().maxCoeff());
    }
    split(boundary<Dual>(seed(node(x, 0), node(v, 0)), seed(node(x, m_ - 1), node(v, m_ - 1)), c, lambda), out.value.g,
          out.slope.g);
    out.value.norm = std::max(out.value.norm, out.value.g.cwiseAbs().maxCoeff());
    if (!std::isfinite(out.value.norm)) out.value.norm = std::numeric_limits<double>::infinity();
    return out;
  }

  // Newton step by condensing; false if the condensed matrix is singular.
  bool newton_step(const Residual& res, const ShootingJacobian& jac, Eigen::VectorXd& dx) const {
    if (!jac.lu.isInvertible()) return false;
    Vec13 cacc = Vec13::Zero();
    for (int i = 0; i + 1 < m_; ++i) cacc = jac.Phi[i] * cacc + res.C[i];
    dx.resize(kStateSize * m_);
    Vec13 d = jac.lu.solve(Vec13(-res.g - jac.BL * cacc));
    if (!d.allFinite()) return false;
    dx.segment<kStateSize>(0) = d;
    for (int i = 0; i + 1 < m_; ++i) {
      d = jac.Phi[i] * d + res.C[i];
      dx.segment<kStateSize>(kStateSize * (i + 1)) = d;
    }
    return true;
  }

  static Vec13 node(const Eigen::VectorXd& x, int i) { return x.segment<kStateSize>(kStateSize * i); }
  static State<AD> seeded(const Vec13& v) {
    State<AD> s;
    for (int j = 0; j < kStateSize; ++j) s(j) = AD(v(j), kStateSize, j);
    return s;
  }
  static State<AD> constant(const Vec13& v) {
    State<AD> s;
    for (int j = 0; j < kStateSize; ++j) s(j) = AD(v(j), Eigen::Matrix<double, kStateSize, 1>::Zero());
    return s;
  }

  const Normalized& normalized() const { return n_; }
  const ShootingOptions& options() const { return o_; }

 private:
  const Normalized& n_;
  const ShootingOptions& o_;
  int m_;
  std::vector<double> s_;
};

enum class StepResult { Converged, Failed, Singular, SingularFrame };

std::string singular_frame_message(const PaperSingularity& e, double len) {
  return "paper formulation singular: T11 = " + format_number(e.T11) + " at s = " + format_number(e.s * len) +
         " m (bending rotation alpha -> 180 deg, eq. 15 divides by 1 + T11); use formulation quaternion";
}

// A direction v along which DC v is wanted at the solution (the tangent's
// first product): chord iterations after the first evaluate the residual
// with dual numbers, so the converging evaluation also gives DC v.
template <class F>
struct Probe {
  const Eigen::VectorXd* direction = nullptr;
  typename Shooter<F>::Residual slope;  // DC v at the returned x, when valid
  bool valid = false;
};

// Newton iterations (A.4) at one load factor; x is updated in place. With
// chord = true the given Jacobian is reused (simplified Newton) while the
// residual falls at least 2x per iteration, then refreshed every iteration.
// On return jac holds the last Jacobian used.
template <class F>
StepResult newton(const Shooter<F>& sh, Eigen::VectorXd& x, double lambda, ShootingSummary& sum, std::string& why,
                  std::shared_ptr<ShootingJacobian>& jac, bool chord, Probe<F>* probe = nullptr) {
  const ShootingOptions& o = sh.options();
  double start = -1, previous = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    const bool refresh = !jac || !chord;
    if (refresh) jac = std::make_shared<ShootingJacobian>();
    typename Shooter<F>::Residual res;
    if (probe) probe->valid = false;
    try {
      if (probe && !refresh && it > 0 && probe->direction->size() == x.size()) {
        auto both = sh.evaluate_dual(x, *probe->direction, lambda);
        res = std::move(both.value);
        probe->slope = std::move(both.slope);
        probe->valid = true;
      } else {
        res = sh.evaluate(x, lambda, refresh ? jac.get() : nullptr);
      }
      if (refresh) ++sum.jacobian_evaluations;
      if (!refresh && res.norm > 0.5 * previous && res.norm >= o.tolerance) {
        if (probe) probe->valid = false;
        chord = false;  // slow contraction: exact Newton from here on
        jac = std::make_shared<ShootingJacobian>();
        res = sh.evaluate(x, lambda, jac.get());
        ++sum.jacobian_evaluations;
      }
    } catch (const PaperSingularity& e) {
      why = singular_frame_message(e, sh.normalized().len) + ", load factor " + format_number(lambda);
      jac.reset();
      return StepResult::SingularFrame;
    }
    if (start < 0) start = res.norm;
    sum.residual = res.norm;
    sum.history.push_back(res.norm);
    if (res.norm < o.tolerance) return StepResult::Converged;
    if (!std::isfinite(res.norm) || res.norm > 1e6 * std::max(1.0, start)) {
      why = "Newton diverged: residual " + format_number(res.norm) + " after " + std::to_string(it) +
            " iterations at load factor " + format_number(lambda);
      return StepResult::Failed;
    }
    if (it >= o.max_iterations) {
      why = "not converged: residual " + format_number(res.norm) + " > tolerance " + format_number(o.tolerance) +
            " after " + std::to_string(it) + " iterations (max_iterations) at load factor " + format_number(lambda);
      return StepResult::Failed;
    }
    Eigen::VectorXd dx;
    if (!sh.newton_step(res, *jac, dx)) {
      why = "singular Jacobian DC at load factor " + format_number(lambda) + ", residual " + format_number(res.norm) +
            " (the boundary conditions may not hold the rod)";
      return StepResult::Singular;
    }
    double t = o.alpha;
    if (o.line_search && (refresh || !chord)) {
      // Backtracking on the step length while the residual does not fall.
      for (int halving = 0; halving < 6; ++halving) {
        double trial = std::numeric_limits<double>::infinity();
        try {
          trial = sh.residual_only(Eigen::VectorXd(x + t * dx), lambda);
        } catch (const PaperSingularity&) {
        }
        if (trial < res.norm) break;
        t *= 0.5;
      }
    }
    x += t * dx;
    previous = res.norm;
    ++sum.iterations;
  }
}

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
    const StepResult r = newton(sh, x, 1.0, sum, why, jac, chord, probe);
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
    const StepResult r = newton(sh, trial, next, sum, why, j, static_cast<bool>(j));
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

// The tangent t = dx/dp at a converged x (implicit function theorem): DC t =
// -dC/dp, where only the boundary rows depend on p: dg/dp by central
// differences of g at p -+ step (cheap: no integration). Solved by iterative
// refinement with the chord Jacobian J: t <- t - J^{-1} (DC t + dC/dp), with DC t
// exact (Shooter::directional, about 1.2 residual evaluations; finite
// differences of the residual lose 1e-4 of t to rounding, amplified by the
// stiff DC^{-1}); when J contracts too slowly, DC is rebuilt at x.
bool same_rod(const RodProblem& a, const RodProblem& b) {
  return a.length == b.length && a.curvature == b.curvature && a.stiffness.EA == b.stiffness.EA &&
         a.stiffness.GJ == b.stiffness.GJ && a.stiffness.EI22 == b.stiffness.EI22 &&
         a.stiffness.EI33 == b.stiffness.EI33 && a.distributed_force == b.distributed_force &&
         a.distributed_moment == b.distributed_moment && a.reference_position == b.reference_position &&
         a.reference_frame == b.reference_frame && a.reference_length == b.reference_length;
}

void check_tangent_request(const RodProblem& p, const RodTangentRequest& req) {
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
    // Stations, in SI.
    const RodCoefficients c = at_load(n, 1.0);
    const int per = std::max(o.steps_per_segment, (req.min_stations - 2) / (sh.nodes() - 1) + 1);
    auto station = [&](double s, const Vec13& x) {
      const Pose<double> pose = F::pose(s, x, c);
      RodStation st;
      st.s = s * n.len;
      st.position = pose.p * n.len;
      st.frame = pose.D;
      st.curvature = curvature<double>(pose.D.transpose() * pose.m, c) / n.len;
      st.force = pose.n * n.force_scale;
      st.moment = pose.m * n.moment_scale;
      sol.shape.push_back(st);
    };
    try {
      station(0.0, Shooter<F>::node(sol.unknowns, 0));
      for (int i = 0; i + 1 < sh.nodes(); ++i) {
        sh.sample(sh.node_s(i), sh.node_s(i + 1), per, Shooter<F>::node(sol.unknowns, i), c,
                     [&](double s, const Vec13& x) { station(s, x); });
        // The segment's end is the next node (they differ by < tolerance).
        sol.shape.pop_back();
        station(sh.node_s(i + 1), Shooter<F>::node(sol.unknowns, i + 1));
      }
      const Pose<double> a = F::pose(0.0, Shooter<F>::node(sol.unknowns, 0), c);
      const Pose<double> b = F::pose(n.L, Shooter<F>::node(sol.unknowns, sh.nodes() - 1), c);
      sol.tip_position = b.p * n.len;
      sol.tip_frame = b.D;
      sol.tip_force = b.n * n.force_scale;
      sol.tip_moment = b.m * n.moment_scale;
      sol.root_force = -a.n * n.force_scale;
      sol.root_moment = -a.m * n.moment_scale;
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
