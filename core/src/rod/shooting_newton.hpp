#pragma once
// Newton's method (A.4) on the shooting system at one load factor
// (docs/SOLVER.md "Newton"): exact Newton with a fresh DC, or the chord
// (simplified Newton) iteration with the Jacobian of a nearby solve,
// accelerated by Broyden's rank-one updates of its inverse. The stopping
// rules are small predicates that write the outcome and its numbers.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kneering/common/errors.hpp"
#include "shooter.hpp"

namespace kneering::rod {

enum class StepResult { Converged, Failed, Singular, SingularFrame };

inline std::string singular_frame_message(const PaperSingularity& e, double len) {
  return "paper formulation singular: T11 = " + format_number(e.T11) + " at s = " + format_number(e.s * len) +
         " m (bending rotation alpha -> 180 deg, eq. 15 divides by 1 + T11); use formulation quaternion";
}

// A direction v along which DC v is wanted at the solution (the tangent's
// first product): the evaluation expected to converge is made with dual
// numbers, so that it also gives DC v.
template <class F>
struct Probe {
  const Eigen::VectorXd* direction = nullptr;
  typename Shooter<F>::Residual slope;  // DC v at the returned x, when valid
  bool valid = false;
};

// The inverse of a chord Jacobian J_0 with Broyden's second ("bad") update
// H_{k+1} = H_k + (s - H_k y) y^T / (y^T y) (s the step, y the change of the
// residual): H_k z = J_0^{-1} z + sum_i u_i (y_i^T z). Superlinear where the
// chord iteration alone contracts linearly at the Jacobian's staleness. The
// corrections live in the Jacobian, so a continuation carries them along.
class BroydenInverse {
 public:
  static constexpr size_t kMaxUpdates = 40;  // then the oldest are dropped

  explicit BroydenInverse(ShootingJacobian& jac) : u_(jac.broyden_u), y_(jac.broyden_y) {}
  // base(z) = J_0^{-1} z.
  template <class Base>
  Eigen::VectorXd apply(const Eigen::VectorXd& z, const Base& base) const {
    Eigen::VectorXd out = base(z);
    for (size_t i = 0; i < u_.size(); ++i) out += u_[i] * y_[i].dot(z);
    return out;
  }
  template <class Base>
  void update(const Eigen::VectorXd& s, const Eigen::VectorXd& y, const Base& base) {
    const double yy = y.squaredNorm();
    if (!(yy > 0) || !std::isfinite(yy)) return;
    if (u_.size() >= kMaxUpdates) {
      u_.erase(u_.begin());
      y_.erase(y_.begin());
    }
    u_.push_back((s - apply(y, base)) / yy);
    y_.push_back(y);
  }

 private:
  std::vector<Eigen::VectorXd>& u_;
  std::vector<Eigen::VectorXd>& y_;
};

template <class F>
class ShootingNewton {
 public:
  using Residual = typename Shooter<F>::Residual;

  ShootingNewton(const Shooter<F>& sh, ShootingSummary& summary) : sh_(sh), o_(sh.options()), sum_(summary) {}

  // Iterates at load factor lambda from x (updated in place). jac: the chord
  // Jacobian to start with (chord = true), or null; on return the last one used.
  StepResult solve(Eigen::VectorXd& x, double lambda, std::shared_ptr<ShootingJacobian>& jac, bool chord,
                   Probe<F>* probe, std::string& why) {
    lambda_ = lambda;
    chord_ = chord;
    start_ = -1;
    previous_ = std::numeric_limits<double>::infinity();
    rate_ = 1;
    Eigen::VectorXd last_x, last_r;
    for (int it = 0;; ++it) {
      Residual res;
      bool fresh = false;
      try {
        fresh = evaluate(x, it, jac, probe, res);
      } catch (const PaperSingularity& e) {
        why = singular_frame_message(e, sh_.normalized().len) + ", load factor " + format_number(lambda);
        jac.reset();
        return StepResult::SingularFrame;
      }
      record(res.norm);
      if (converged(res.norm)) return StepResult::Converged;
      if (auto stop = diverged(res.norm, it); stop) return fail(std::move(*stop), why);
      if (auto stop = exhausted(res.norm, it); stop) return fail(std::move(*stop), why);
      const Eigen::VectorXd r = sh_.flat(res);
      const auto base = [&](const Eigen::VectorXd& z) { return inverse(z, *jac); };
      if (!fresh && last_r.size() == r.size()) BroydenInverse(*jac).update(x - last_x, r - last_r, base);
      Eigen::VectorXd dx;
      if (!sh_.newton_step(res, *jac, dx)) {
        why = "singular Jacobian DC at load factor " + format_number(lambda) + ", residual " + format_number(res.norm) +
              " (the boundary conditions may not hold the rod)";
        return StepResult::Singular;
      }
      if (!fresh) dx = -BroydenInverse(*jac).apply(r, base);
      last_x = x;
      last_r = r;
      x += step_length(x, dx, res.norm, fresh) * dx;
      rate_ = std::isfinite(previous_) ? std::min(1.0, res.norm / previous_) : 1.0;
      previous_ = res.norm;
      ++sum_.iterations;
    }
  }

 private:
  // The residual at x into res; true if DC was built at x (exact Newton).
  bool evaluate(const Eigen::VectorXd& x, int it, std::shared_ptr<ShootingJacobian>& jac, Probe<F>* probe,
                Residual& res) {
    const bool refresh = !jac || !chord_;
    if (refresh) jac = std::make_shared<ShootingJacobian>();
    if (probe) probe->valid = false;
    // Dual numbers cost about 2.5 plain evaluations: only where this
    // evaluation is expected to converge (at the last contraction rate).
    const bool last = rate_ * previous_ < 10 * o_.tolerance;
    if (probe && !refresh && it > 0 && last && probe->direction->size() == x.size()) {
      auto both = sh_.evaluate_dual(x, *probe->direction, lambda_);
      res = std::move(both.value);
      probe->slope = std::move(both.slope);
      probe->valid = true;
    } else {
      res = sh_.evaluate(x, lambda_, refresh ? jac.get() : nullptr);
    }
    if (refresh) ++sum_.jacobian_evaluations;
    if (!refresh && slow(res.norm)) {
      if (probe) probe->valid = false;
      // A fresh DC at x: the chord iteration goes on from it (rebuilt again if slow).
      jac = std::make_shared<ShootingJacobian>();
      res = sh_.evaluate(x, lambda_, jac.get());
      ++sum_.jacobian_evaluations;
      return true;
    }
    return refresh;
  }

  Eigen::VectorXd inverse(const Eigen::VectorXd& z, const ShootingJacobian& jac) const {
    Eigen::VectorXd dx;
    sh_.newton_step(sh_.unflat(z), jac, dx);  // DC dx = -z
    return -dx;
  }

  // Backtracking on the step length while the residual does not fall
  // (ShootingOptions::line_search, exact steps only).
  double step_length(const Eigen::VectorXd& x, const Eigen::VectorXd& dx, double norm, bool fresh) const {
    double t = o_.alpha;
    if (!o_.line_search || !fresh) return t;
    for (int halving = 0; halving < 6; ++halving) {
      double trial = std::numeric_limits<double>::infinity();
      try {
        trial = sh_.residual_only(Eigen::VectorXd(x + t * dx), lambda_);
      } catch (const PaperSingularity&) {
      }
      if (trial < norm) break;
      t *= 0.5;
    }
    return t;
  }

  void record(double norm) {
    if (start_ < 0) start_ = norm;
    sum_.residual = norm;
    sum_.history.push_back(norm);
  }
  StepResult fail(std::string message, std::string& why) const {
    why = std::move(message);
    return StepResult::Failed;
  }

  // The stopping rules.
  bool converged(double norm) const { return norm < o_.tolerance; }
  // The chord iteration contracts less than 2x: rebuild DC.
  bool slow(double norm) const { return norm > 0.5 * previous_ && norm >= o_.tolerance; }
  std::optional<std::string> diverged(double norm, int it) const {
    if (std::isfinite(norm) && norm <= 1e6 * std::max(1.0, start_)) return std::nullopt;
    return "Newton diverged: residual " + format_number(norm) + " after " + std::to_string(it) +
           " iterations at load factor " + format_number(lambda_);
  }
  std::optional<std::string> exhausted(double norm, int it) const {
    if (it < o_.max_iterations) return std::nullopt;
    return "not converged: residual " + format_number(norm) + " > tolerance " + format_number(o_.tolerance) +
           " after " + std::to_string(it) + " iterations (max_iterations) at load factor " + format_number(lambda_);
  }

  const Shooter<F>& sh_;
  const ShootingOptions& o_;
  ShootingSummary& sum_;
  double lambda_ = 1, start_ = -1, previous_ = 0, rate_ = 1;
  bool chord_ = false;
};

}  // namespace kneering::rod
