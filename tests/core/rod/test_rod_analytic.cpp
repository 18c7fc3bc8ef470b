// The rod solver against closed-form and independently computed solutions:
// the circle of a straight rod under an end moment, the large-deflection
// cantilever (elastica) under a tip load, and the order of the integrators.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "kneering/rod/rod_problem.hpp"

using namespace kneering;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
constexpr double pi = std::numbers::pi;

// Straight rod, L = 1, clamped at the origin along X, free tip loaded by the
// fixed moment kappa EI33 about Z: with n = 0 everywhere (17) gives the
// constant curvature kappa, so the centreline is the circle
//   p(s) = (sin(kappa s), 1 - cos(kappa s), 0) / kappa,  frame = R_Z(kappa s).
RodProblem circle_problem(double kappa) {
  RodProblem p;
  p.length = 1.0;
  p.stiffness = {1e3, 0.7, 1.3, 1.0};
  p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
  p.tip = RodEnd::free(Vector3d::Zero(), Vector3d(0, 0, kappa * 1.0));
  p.load_steps = 4;
  return p;
}

double circle_error(const RodSolution& s, double kappa) {
  double err = 0;
  for (const RodStation& st : s.shape) {
    const Vector3d p(std::sin(kappa * st.s) / kappa, (1 - std::cos(kappa * st.s)) / kappa, 0);
    const Matrix3d f = Eigen::AngleAxisd(kappa * st.s, Vector3d::UnitZ()).toRotationMatrix();
    err = std::max({err, (st.position - p).cwiseAbs().maxCoeff(), (st.frame - f).cwiseAbs().maxCoeff()});
  }
  return err;
}

// Planar elastica of a cantilever (L = 1, EI = 1) under a tip load P
// perpendicular to its undeformed axis, computed independently of the
// solver: with psi the (downward) slope, psi'' = -P cos(psi), psi(0) = 0,
// psi'(1) = 0, so psi'^2 = 2P (sin psi_L - sin psi) and
//   1      = int_0^psi_L dpsi / psi',
//   x_L    = psi'(0) / P = sqrt(2 sin(psi_L) / P),
//   delta  = int_0^psi_L sin(psi) dpsi / psi'.
// The substitution psi = psi_L - u^2 removes the end singularity; Simpson's
// rule on the smooth integrand, bisection on psi_L.
struct Elastica {
  double psi_L, x_L, delta;
};
Elastica elastica(double P) {
  auto integrals = [P](double psiL, double& length, double& delta) {
    const int n = 4000;
    const double umax = std::sqrt(psiL), h = umax / n;
    length = delta = 0;
    for (int i = 0; i <= n; ++i) {
      const double u = i * h;
      // 2u / sqrt(2P (sin psiL - sin(psiL - u^2))), sin a - sin b = 2 cos((a+b)/2) sin((a-b)/2)
      const double g = i == 0 ? 2 / std::sqrt(2 * P * std::cos(psiL))
                              : 2 * u / std::sqrt(4 * P * std::cos(psiL - u * u / 2) * std::sin(u * u / 2));
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      length += w * g * h / 3;
      delta += w * g * std::sin(psiL - u * u) * h / 3;
    }
  };
  double lo = 1e-6, hi = pi / 2 - 1e-9, length = 0, delta = 0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    integrals(mid, length, delta);
    (length < 1.0 ? lo : hi) = mid;
  }
  const double psiL = 0.5 * (lo + hi);
  integrals(psiL, length, delta);
  return {psiL, std::sqrt(2 * std::sin(psiL) / P), delta};
}
}  // namespace

TEST(RodAnalytic, EndMomentBendsAStraightRodIntoACircle) {
  for (Formulation f : {Formulation::Quaternion, Formulation::Paper}) {
    const double kappa = 0.9 * pi;  // the paper's formulation stops before 180 deg
    const RodSolution s = solve_rod(circle_problem(kappa), ShootingOptions{}, {f});
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
    EXPECT_GE(s.shape.size(), 65u);
    EXPECT_LT(circle_error(s, kappa), 1e-9) << to_string(f);
    EXPECT_LT(s.tip_force.norm(), 1e-9);
    // The support holds the moment: -m(0) = -(kappa EI33) Z.
    EXPECT_NEAR(s.root_moment.z(), -kappa, 1e-9);
    for (const RodStation& st : s.shape) EXPECT_NEAR(st.curvature.z(), kappa, 1e-8);
  }
  // Beyond 180 deg (and a full circle): only the quaternion formulation.
  const double kappa = 1.9 * pi;
  const RodSolution s = solve_rod(circle_problem(kappa), ShootingOptions{}, {Formulation::Quaternion});
  ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
  EXPECT_LT(circle_error(s, kappa), 1e-9);
}

TEST(RodAnalytic, CantileverTipLoadMatchesTheElastica) {
  for (double P : {1.0, 3.0, 8.0}) {
    const Elastica ref = elastica(P);
    RodProblem p;
    p.length = 1;
    p.stiffness = {1e10, 1.0, 1.0, 1.0};  // practically inextensible: e = F1/EA < 1e-9
    p.root = RodEnd::clamped(Vector3d::Zero(), Matrix3d::Identity());
    p.tip = RodEnd::free(Vector3d(0, -P, 0));
    p.load_steps = 4;
    for (Formulation f : {Formulation::Quaternion, Formulation::Paper}) {
      const RodSolution s = solve_rod(p, ShootingOptions{}, {f});
      ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
      EXPECT_NEAR(s.tip_position.x(), ref.x_L, 1e-8) << "P = " << P;
      EXPECT_NEAR(s.tip_position.y(), -ref.delta, 1e-8) << "P = " << P;
      EXPECT_NEAR(std::abs(s.tip_position.z()), 0.0, 1e-12);
      // tip slope: the tangent makes the angle -psi_L with X
      EXPECT_NEAR(std::atan2(-s.tip_frame(1, 0), s.tip_frame(0, 0)), ref.psi_L, 1e-8);
      // reactions: -n(0) = (0, P, 0), root moment P x_L about Z
      EXPECT_NEAR(s.root_force.y(), P, 1e-9);
      EXPECT_NEAR(s.root_moment.z(), P * ref.x_L, 1e-8);
    }
  }
}

// Observed order log2(e(h) / e(h/2)) on the circle of a straight rod (one
// segment, tight tolerance so that only the integrator's error remains).
TEST(RodAnalytic, IntegratorsShowTheirOrder) {
  const double kappa = 1.5 * pi;
  auto error = [&](Integrator integ, int steps, Formulation f) {
    ShootingOptions o;
    o.nodes = 2;
    o.integrator = integ;
    o.steps_per_segment = steps;
    o.tolerance = 1e-13;
    RodSolveRequest req{f};
    req.min_stations = 2;
    const RodSolution s = solve_rod(circle_problem(kappa), o, req);
    EXPECT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
    return (s.tip_position - Vector3d(std::sin(kappa) / kappa, (1 - std::cos(kappa)) / kappa, 0)).norm();
  };
  for (Formulation f : {Formulation::Quaternion}) {
    const double e1 = error(Integrator::RK4, 8, f), e2 = error(Integrator::RK4, 16, f),
                 e3 = error(Integrator::RK4, 32, f);
    EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3) << e1 << " " << e2;
    EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.3) << e2 << " " << e3;
    const double g1 = error(Integrator::Extrapolation8, 2, f), g2 = error(Integrator::Extrapolation8, 4, f);
    EXPECT_NEAR(std::log2(g1 / g2), 8.0, 0.6) << g1 << " " << g2;
  }
}
