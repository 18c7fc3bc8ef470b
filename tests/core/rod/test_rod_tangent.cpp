// The tangent of a rod solution with respect to a parameter of its end
// conditions (RodTangent, docs/SOLVER.md "Tangent") against closed forms: the
// circle under an end moment, and the foreshortening of a cantilever whose
// tip is moved sideways; and against central differences of converged solves
// for a large 3D deflection, in both formulations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/rod/rod_problem.hpp"

using namespace kneering;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Straight rod, L = 1, clamped along X, tip moment kappa EI33 about Z: the
// circle p(L) = (sin k, 1 - cos k, 0) / k (test_rod_analytic), so
// dp(L)/dk = ((k cos k - sin k) / k^2, (k sin k - 1 + cos k) / k^2, 0).
RodProblem circle(double kappa) {
  RodProblem p;
  p.length = 1.0;
  p.stiffness = {1e3, 0.7, 1.3, 1.0};
  p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  p.tip = RodEnd::free(Vector3d::Zero(), Vector3d(0, 0, kappa));
  p.load_steps = 4;
  return p;
}

RodSolution solve_with_tangent(const RodProblem& p, const RodProblem& minus, const RodProblem& plus, double step,
                               Formulation f, ShootingOptions o = {}) {
  RodSolveRequest req;
  req.formulation = f;
  req.tangent = RodTangentRequest{&minus, &plus, step, nullptr};
  return solve_rod(p, o, req);
}

class TangentBothFormulations : public ::testing::TestWithParam<Formulation> {};

TEST_P(TangentBothFormulations, CircleUnderAnEndMoment) {
  for (double k : {0.3, 1.0, 2.5}) {
    const double dk = 1e-4;
    const RodSolution s = solve_with_tangent(circle(k), circle(k - dk), circle(k + dk), dk, GetParam());
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.message;
    ASSERT_TRUE(s.tangent.converged) << s.tangent.message;
    const Vector3d exact((k * std::cos(k) - std::sin(k)) / (k * k), (k * std::sin(k) - 1 + std::cos(k)) / (k * k), 0);
    EXPECT_LT((s.tangent.tip_position - exact).cwiseAbs().maxCoeff(), 1e-7) << "kappa " << k;
  }
}

// Cantilever, L = 1, tip moved to Y = d with X free of force and the tip free
// to turn: for d << L the tip moves back by (3/5) d^2 / L (the end-loaded
// cantilever's shortening, int_0^L w'^2 / 2 ds with w = d (3 s^2 L - s^3) / (2 L^3)),
// so dX/dd = -(6/5) d / L; the prescribed Y moves at the rate 1.
RodProblem sideways(double d) {
  RodProblem p;
  p.length = 1.0;
  p.stiffness = {1e9, 0.8, 1.0, 1.0};  // nearly inextensible
  p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  p.tip = RodEnd::free();
  p.tip.position[1] = d;
  p.tip.position[2] = 0.0;
  return p;
}

TEST_P(TangentBothFormulations, CantileverForeshortening) {
  for (double d : {1e-3, 4e-3}) {
    const double step = 1e-6;
    const RodSolution s = solve_with_tangent(sideways(d), sideways(d - step), sideways(d + step), step, GetParam());
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.message;
    ASSERT_TRUE(s.tangent.converged) << s.tangent.message;
    EXPECT_NEAR(s.tangent.tip_position.y(), 1.0, 1e-9);
    EXPECT_NEAR(s.tangent.tip_position.z(), 0.0, 1e-9);
    // The next term of the series is O(d^3): relative 1e-5 at d = 4e-3.
    EXPECT_NEAR(s.tangent.tip_position.x() / (-1.2 * d), 1.0, 2e-5) << "d " << d;
  }
}

// A large 3D deflection (tip turned about two axes and moved): the tangent
// against the Richardson limit of central differences of tightly converged solves.
RodProblem twisted(double p) {
  RodProblem r;
  r.length = 1.0;
  r.stiffness = {300, 0.6, 1.7, 1.0};
  r.curvature = Vector3d(0, 0, 1.0);
  r.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  r.tip = RodEnd::free();
  r.tip.position[1] = 0.2 * p;
  r.tip.frame = Eigen::AngleAxisd(p, Vector3d(1, 0.3, 0).normalized()).toRotationMatrix() *
                Eigen::AngleAxisd(1.0, Vector3d::UnitZ()).toRotationMatrix();
  r.reference_length = 1.0;
  r.load_steps = 6;
  return r;
}

TEST_P(TangentBothFormulations, LargeDeflectionAgainstCentralDifferences) {
  ShootingOptions tight;
  tight.tolerance = 1e-13;
  const double p = 0.9;
  const RodSolution s = solve_with_tangent(twisted(p), twisted(p - 1e-5), twisted(p + 1e-5), 1e-5, GetParam());
  ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.message;
  ASSERT_TRUE(s.tangent.converged) << s.tangent.message;
  RodSolveRequest warm;
  warm.formulation = GetParam();
  const RodSolution base = solve_rod(twisted(p), tight, warm);
  warm.warm = &base.unknowns;
  auto D = [&](double h) {
    return Vector3d(
        (solve_rod(twisted(p + h), tight, warm).tip_position - solve_rod(twisted(p - h), tight, warm).tip_position) /
        (2 * h));
  };
  const Vector3d d1 = D(0.02), d2 = D(0.01);
  const Vector3d richardson = d2 + (d2 - d1) / 3;
  ASSERT_GT(richardson.norm(), 0.05);
  EXPECT_LT((s.tangent.tip_position - richardson).norm(), 1e-6 * richardson.norm())
      << s.tangent.tip_position.transpose() << " vs " << richardson.transpose();
}

INSTANTIATE_TEST_SUITE_P(Formulations, TangentBothFormulations,
                         ::testing::Values(Formulation::Quaternion, Formulation::Paper));

TEST(Tangent, AGuessOnlyChangesTheWork) {
  const double p = 0.9, h = 1e-5;
  const RodSolution cold = solve_with_tangent(twisted(p), twisted(p - h), twisted(p + h), h, Formulation::Quaternion);
  ASSERT_TRUE(cold.tangent.converged);
  // From a nearby solution and its tangent: the same tangent, with fewer products.
  const RodSolution near =
      solve_with_tangent(twisted(p - 0.02), twisted(p - 0.02 - h), twisted(p - 0.02 + h), h, Formulation::Quaternion);
  ASSERT_TRUE(near.tangent.converged);
  RodSolveRequest req;
  req.warm = &near.unknowns;
  req.warm_jacobian = near.jacobian.get();
  const RodProblem minus = twisted(p - h), plus = twisted(p + h);
  req.tangent = RodTangentRequest{&minus, &plus, h, &near.tangent.unknowns};
  const RodSolution warm = solve_rod(twisted(p), {}, req);
  ASSERT_TRUE(warm.tangent.converged) << warm.tangent.message;
  EXPECT_LT((warm.tangent.tip_position - cold.tangent.tip_position).norm(), 1e-7 * cold.tangent.tip_position.norm());
}

TEST(Tangent, OnlyEndConditionsMayDiffer) {
  const RodProblem p = circle(1.0);
  RodProblem stiffer = circle(1.0 + 1e-4);
  stiffer.stiffness.GJ *= 2;
  RodSolveRequest req;
  req.tangent = RodTangentRequest{&p, &stiffer, 1e-4, nullptr};
  EXPECT_THROW(solve_rod(p, {}, req), InvalidInput);
  req.tangent = RodTangentRequest{&p, &p, 0.0, nullptr};
  EXPECT_THROW(solve_rod(p, {}, req), InvalidInput);
}

}  // namespace
