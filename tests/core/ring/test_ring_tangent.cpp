// dX_e/dtheta of the ring by the implicit function theorem (RingSolveRequest::
// tangent) against central differences of tightly converged solves, across
// the two formulations, the mirror symmetry of the pin knee at theta = 0, and
// warm starts with a tangent guess.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kneering/common/units.hpp"
#include "kneering/ring/ring.hpp"

using namespace kneering;

namespace {

RingSolution with_tangent(const RingModel& m, double theta, const RingSolution* warm = nullptr,
                          const Eigen::VectorXd* guess = nullptr) {
  RingSolveRequest r;
  r.tangent = true;
  r.warm = warm;
  r.tangent_guess = guess;
  return m.solve(theta, r);
}

// The Richardson limit of central differences at h = 0.02 and 0.01 rad (error O(h^4)).
double richardson_slope(const RingModel& tight, double theta) {
  const RingSolution base = tight.solve(theta);
  auto D = [&](double h) { return (tight.solve(theta + h, &base).Xe - tight.solve(theta - h, &base).Xe) / (2 * h); };
  const double d1 = D(0.02), d2 = D(0.01);
  return d2 + (d2 - d1) / 3;
}

struct Case {
  KneeJoint knee;
  Formulation formulation;
};

class RingTangent : public ::testing::TestWithParam<Case> {};

TEST_P(RingTangent, EqualsConvergedCentralDifferences) {
  RingDesign d;
  d.knee = GetParam().knee;
  ShootingOptions tight;
  tight.tolerance = 1e-13;
  const RingModel model(d, {}, GetParam().formulation), reference(d, tight, GetParam().formulation);
  double largest = 0;
  std::vector<std::pair<double, double>> pairs;
  for (double deg : {5.0, 30.0, 60.0, 90.0, 120.0}) {
    const RingSolution s = with_tangent(model, deg_to_rad(deg));
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << deg;
    ASSERT_TRUE(s.has_tangent) << deg << ": " << s.tangent_message;
    pairs.emplace_back(s.dXe_dtheta, richardson_slope(reference, deg_to_rad(deg)));
    largest = std::max(largest, std::abs(pairs.back().second));
  }
  ASSERT_GT(largest, 1e-3);  // mm per rad at least: not a trivial zero
  for (const auto& [tangent, fd] : pairs) EXPECT_NEAR(tangent, fd, 1e-6 * largest);
}

INSTANTIATE_TEST_SUITE_P(KneesAndFormulations, RingTangent,
                         ::testing::Values(Case{KneeJoint::Pin, Formulation::Quaternion},
                                           Case{KneeJoint::Pin, Formulation::Paper},
                                           Case{KneeJoint::Bio, Formulation::Quaternion},
                                           Case{KneeJoint::Bio, Formulation::Paper}));

TEST(RingTangent, FormulationsAgree) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  const RingModel q(d, {}, Formulation::Quaternion), p(d, {}, Formulation::Paper);
  for (double deg : {15.0, 75.0, 110.0}) {
    const RingSolution a = with_tangent(q, deg_to_rad(deg)), b = with_tangent(p, deg_to_rad(deg));
    ASSERT_TRUE(a.has_tangent && b.has_tangent);
    EXPECT_NEAR(a.dXe_dtheta, b.dXe_dtheta, 1e-6 * std::abs(a.dXe_dtheta)) << deg;
  }
}

// The pin knee is mirror-symmetric: X_e(-theta) = X_e(theta), so dX_e/dtheta(0) = 0.
TEST(RingTangent, ZeroAtFullExtensionOfThePinKnee) {
  const RingModel m{RingDesign{}};
  const RingSolution s = with_tangent(m, 0.0), t = with_tangent(m, deg_to_rad(30));
  ASSERT_TRUE(s.has_tangent && t.has_tangent);
  EXPECT_LT(std::abs(s.dXe_dtheta), 1e-9 * std::abs(t.dXe_dtheta));
  // Odd in theta.
  const RingSolution u = with_tangent(m, deg_to_rad(-30));
  ASSERT_TRUE(u.has_tangent);
  EXPECT_NEAR(u.dXe_dtheta, -t.dXe_dtheta, 1e-7 * std::abs(t.dXe_dtheta));
}

TEST(RingTangent, WarmStartWithAGuessGivesTheSameSlope) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  const RingModel m(d);
  const RingSolution prev = with_tangent(m, deg_to_rad(58));
  const RingSolution cold = with_tangent(m, deg_to_rad(60));
  const RingSolution warm = with_tangent(m, deg_to_rad(60), &prev, &prev.tangent);
  ASSERT_TRUE(prev.has_tangent && cold.has_tangent && warm.has_tangent);
  EXPECT_NEAR(warm.dXe_dtheta, cold.dXe_dtheta, 1e-7 * std::abs(cold.dXe_dtheta));
  EXPECT_NEAR(warm.Xe, cold.Xe, 1e-9 * d.R);
}

}  // namespace
