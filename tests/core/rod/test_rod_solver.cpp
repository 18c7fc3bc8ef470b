// The multiple-shooting solver: agreement of the two formulations, of the
// exact and finite-difference Jacobians, equilibrium, failure reporting and
// bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "kneering/common/errors.hpp"
#include "kneering/rod/rod_problem.hpp"
#include "rod/general_problem.hpp"

using namespace kneering;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
constexpr double pi = std::numbers::pi;

using kneering::rod_tests::general_problem;

// Pinned root (orientation free, zero moment), clamped displaced tip.
RodProblem pinned_root_problem() {
  RodProblem p;
  p.length = 1.0;
  p.stiffness = {5e2, 0.8, 1.5, 1.0};
  p.root = RodEnd::free(Vector3d::Zero(), Vector3d(0, 0, 0));
  for (int i = 0; i < 3; ++i) p.root.position[i] = 0.0;
  p.tip = RodEnd::clamped(Vector3d(0.9, 0.2, -0.1), Eigen::AngleAxisd(0.4, Vector3d::UnitY()).toRotationMatrix());
  p.load_steps = 4;
  return p;
}

double max_diff(const RodSolution& a, const RodSolution& b) {
  return std::max(
      {(a.tip_position - b.tip_position).cwiseAbs().maxCoeff(), (a.tip_frame - b.tip_frame).cwiseAbs().maxCoeff(),
       (a.tip_force - b.tip_force).cwiseAbs().maxCoeff(), (a.tip_moment - b.tip_moment).cwiseAbs().maxCoeff(),
       (a.root_force - b.root_force).cwiseAbs().maxCoeff(), (a.root_moment - b.root_moment).cwiseAbs().maxCoeff()});
}
}  // namespace

TEST(RodSolver, FormulationsAgreeTo1e8) {
  for (const RodProblem& p : {general_problem(), pinned_root_problem()}) {
    const RodSolution q = solve_rod(p, {}, {Formulation::Quaternion});
    const RodSolution a = solve_rod(p, {}, {Formulation::Paper});
    ASSERT_TRUE(q.summary.IsSolutionUsable()) << q.summary.BriefReport();
    ASSERT_TRUE(a.summary.IsSolutionUsable()) << a.summary.BriefReport();
    EXPECT_LT(max_diff(q, a), 1e-8);  // L = EI33 = 1: already normalized
    ASSERT_EQ(q.shape.size(), a.shape.size());
    for (size_t i = 0; i < q.shape.size(); ++i) {
      EXPECT_LT((q.shape[i].position - a.shape[i].position).cwiseAbs().maxCoeff(), 1e-8);
      EXPECT_LT((q.shape[i].curvature - a.shape[i].curvature).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

// Global equilibrium of the whole rod: -n(0) + n(L) + f L = 0 and
// -m(0) + m(L) + p(L) x n(L) - p(0) x n(0) + int (p x f + l) ds = 0.
TEST(RodSolver, SolutionIsInEquilibrium) {
  const RodProblem p = general_problem();
  const RodSolution s = solve_rod(p, {}, {Formulation::Quaternion});
  ASSERT_TRUE(s.summary.IsSolutionUsable());
  const Vector3d f = p.distributed_force, l = p.distributed_moment;
  EXPECT_LT((s.root_force + s.tip_force + f * p.length).norm(), 1e-10);
  // int p ds by the trapezoid rule on the (fine) stations is not exact, so
  // integrate p x f with Simpson's rule over the uniform stations.
  ASSERT_EQ((s.shape.size() - 1) % 2, 0u);
  Vector3d ip = Vector3d::Zero();
  const double h = p.length / double(s.shape.size() - 1);
  for (size_t i = 0; i < s.shape.size(); ++i) {
    const double w = (i == 0 || i + 1 == s.shape.size()) ? 1 : (i % 2 ? 4 : 2);
    ip += w * h / 3 * s.shape[i].position;
  }
  const Vector3d balance =
      s.root_moment + s.tip_moment + s.tip_position.cross(s.tip_force) + ip.cross(f) + l * p.length;
  EXPECT_LT(balance.norm(), 1e-8);
  // The prescribed component holds, the free ones carry the applied force.
  EXPECT_NEAR(s.tip_position.z(), 0.15, 1e-12);
  EXPECT_NEAR(s.tip_force.x(), 0.4, 1e-12);
  EXPECT_NEAR(s.tip_force.y(), -0.9, 1e-12);
  EXPECT_LT((s.tip_moment - p.tip.moment).norm(), 1e-12);
}

// Small uniform load on a cantilever: linear beam theory delta = q L^4 / (8 EI),
// tip slope q L^3 / (6 EI); the nonlinear correction is O(q^2).
TEST(RodSolver, DistributedLoadMatchesLinearBeamTheory) {
  RodProblem p;
  p.length = 2.0;
  p.stiffness = {1e9, 3.0, 7.0, 5.0};
  p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  p.tip = RodEnd::free();
  const double q = 1e-6;
  p.distributed_force = Vector3d(0, 0, -q);  // bends about i_y: EI22 = 7
  for (Formulation f : {Formulation::Quaternion, Formulation::Paper}) {
    ShootingOptions o;
    o.tolerance = 1e-14;
    const RodSolution s = solve_rod(p, o, {f});
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
    EXPECT_NEAR(-s.tip_position.z() / (q * std::pow(2.0, 4) / (8 * 7.0)), 1.0, 1e-6);
    EXPECT_NEAR(s.tip_frame(2, 0) / (-q * 8.0 / (6 * 7.0)), 1.0, 1e-6);
  }
}

// DC from the variational equations against forward differences, at a
// converged solution and at a perturbed point.
TEST(RodSolver, VariationalJacobianMatchesFiniteDifferences) {
  const RodProblem p = general_problem();
  for (Formulation f : {Formulation::Quaternion, Formulation::Paper}) {
    const RodSolution s = solve_rod(p, {}, {f});  // default: finite differences
    ASSERT_TRUE(s.summary.IsSolutionUsable());
    Eigen::VectorXd x = s.unknowns;
    for (int pass = 0; pass < 2; ++pass) {
      ShootingOptions exact, fd;
      exact.jacobian = JacobianKind::Variational;
      fd.jacobian = JacobianKind::FiniteDifference;
      fd.fd_step = 1e-7;
      const ShootingSystem a = shooting_system(p, exact, f, x), b = shooting_system(p, fd, f, x);
      EXPECT_LT((a.C - b.C).cwiseAbs().maxCoeff(), 1e-13);  // same residual up to rounding
      const double scale = a.DC.cwiseAbs().maxCoeff();
      EXPECT_LT((a.DC - b.DC).cwiseAbs().maxCoeff() / scale, 1e-6) << to_string(f) << " pass " << pass;
      x += 1e-3 * Eigen::VectorXd::LinSpaced(x.size(), -1, 1);
    }
    ShootingOptions exact;
    exact.jacobian = JacobianKind::Variational;
    const RodSolution sf = solve_rod(p, exact, {f});
    ASSERT_TRUE(sf.summary.IsSolutionUsable()) << sf.summary.BriefReport();
    EXPECT_LT(max_diff(s, sf), 1e-9);
  }
}

TEST(RodSolver, NewtonConvergesQuadratically) {
  RodProblem p = general_problem();
  p.load_steps = 1;
  for (JacobianKind kind : {JacobianKind::Variational, JacobianKind::FiniteDifference}) {
    ShootingOptions o;
    o.jacobian = kind;
    const RodSolution s = solve_rod(p, o, {Formulation::Quaternion});
    ASSERT_TRUE(s.summary.IsSolutionUsable());
    const auto& h = s.summary.history;
    ASSERT_GE(h.size(), 3u);
    // Once in the basin, r_{k+1} <= C r_k^2 with a modest C.
    int checked = 0;
    for (size_t k = 0; k + 1 < h.size(); ++k) {
      if (h[k] < 1e-2 && h[k + 1] > 1e-13) {
        EXPECT_LT(h[k + 1], 100 * h[k] * h[k] + 1e-6 * h[k]) << k;  // FD: linear at rate ~1e-7
        ++checked;
      }
    }
    EXPECT_GE(checked, 1);
  }
}

TEST(RodSolver, NonConvergenceIsReportedWithItsResidual) {
  ShootingOptions o;
  o.max_iterations = 1;
  o.max_halvings = 0;
  RodProblem p = general_problem();
  p.load_steps = 1;
  const RodSolution s = solve_rod(p, o, {Formulation::Quaternion});
  EXPECT_FALSE(s.summary.IsSolutionUsable());
  EXPECT_EQ(s.summary.termination, Termination::NoConvergence);
  EXPECT_GT(s.summary.residual, o.tolerance);
  const std::string msg = s.summary.BriefReport();
  EXPECT_NE(msg.find("residual"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max_iterations"), std::string::npos) << msg;
  EXPECT_TRUE(s.shape.empty());
  EXPECT_EQ(s.jacobian, nullptr);
}

// A straight rod rolled by an end moment past 180 deg: T11 -> -1 in the
// paper's variables (eq. 15); the quaternion formulation has no such limit.
TEST(RodSolver, PaperFormulationSingularityIsDetected) {
  RodProblem p;
  p.stiffness = {1e3, 1.0, 1.0, 1.0};
  p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  p.tip = RodEnd::free(Vector3d::Zero(), Vector3d(0, 0, 1.2 * pi));
  p.load_steps = 6;
  ShootingOptions o;
  o.max_halvings = 4;
  const RodSolution a = solve_rod(p, o, {Formulation::Paper});
  EXPECT_EQ(a.summary.termination, Termination::Singular) << a.summary.BriefReport();
  EXPECT_NE(a.summary.message.find("T11"), std::string::npos) << a.summary.message;
  EXPECT_FALSE(a.summary.IsSolutionUsable());
  const RodSolution q = solve_rod(p, o, {Formulation::Quaternion});
  ASSERT_TRUE(q.summary.IsSolutionUsable()) << q.summary.BriefReport();
  EXPECT_NEAR(q.tip_frame(0, 0), std::cos(1.2 * pi), 1e-9);
}

TEST(RodSolver, WarmStartReproducesTheColdSolution) {
  RodProblem p = general_problem();
  const RodSolution cold = solve_rod(p, {}, {Formulation::Quaternion});
  ASSERT_TRUE(cold.summary.IsSolutionUsable());
  p.tip.force.x() += 0.01;  // a nearby problem
  const RodSolution c2 = solve_rod(p, {}, {Formulation::Quaternion});
  RodSolveRequest req{Formulation::Quaternion};
  req.warm = &cold.unknowns;
  req.warm_jacobian = cold.jacobian.get();
  const RodSolution w = solve_rod(p, {}, req);
  ASSERT_TRUE(w.summary.IsSolutionUsable());
  EXPECT_LT(max_diff(w, c2), 1e-9);
  EXPECT_LT(w.summary.iterations, c2.summary.iterations);
}

TEST(RodSolver, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(ShootingOptions{}.IsValid(&error)) << error;
  ShootingOptions o;
  o.integrator = Integrator::RK45;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("integrator"), std::string::npos);
  EXPECT_EQ(ShootingSummary{}.termination, Termination::NotSolved);
  EXPECT_FALSE(ShootingSummary{}.IsSolutionUsable());
}

TEST(RodSolver, BadInputNamesTheField) {
  auto expect_error = [](const RodProblem& p, const ShootingOptions& o, const std::string& word) {
    try {
      solve_rod(p, o);
      ADD_FAILURE() << "no throw for " << word;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  RodProblem p = general_problem();
  p.length = -1;
  expect_error(p, {}, "length");
  p = general_problem();
  p.tip.frame = Matrix3d::Identity() * 2.0;
  expect_error(p, {}, "tip.frame");
  p = general_problem();
  p.load_steps = 0;
  expect_error(p, {}, "load_steps");
  p = general_problem();
  p.stiffness.GJ = 0;
  expect_error(p, {}, "GJ");
  p = general_problem();
  p.root = RodEnd::free();
  p.tip = RodEnd::free();
  expect_error(p, {}, "not held");
  p = general_problem();
  p.curvature.x() = std::nan("");
  expect_error(p, {}, "curvature");
  ShootingOptions o;
  o.nodes = 1;
  expect_error(general_problem(), o, "nodes");
  o = {};
  o.alpha = 0;
  expect_error(general_problem(), o, "alpha");
}
