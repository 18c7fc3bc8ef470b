// The design space (MODEL.md §8): the exact scalings against direct solves,
// the continuation against independent assessments, the Pareto front
// against brute force, failures and cancellation as rows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/design/design_space.hpp"

namespace kneering {
namespace {

AssessOptions grid_options(double step_deg = 20) {
  AssessOptions o;
  for (double d = 0; d <= 120 + 1e-9; d += step_deg) o.thetas.push_back(deg_to_rad(d));
  return o;
}

// Rows agree to the solver tolerance (1e-10 of the normalized residual).
void expect_same_assessment(const DesignAssessment& x, const DesignAssessment& y, double rel = 1e-7) {
  ASSERT_TRUE(x.solved() && y.solved());
  ASSERT_EQ(x.rows.size(), y.rows.size());
  auto near = [rel](double a, double b, double scale) { return std::abs(a - b) <= rel * scale; };
  double xe = 0, dxe = 0, vm = 0, tau = 0, f = 0;
  for (const AssessRow& r : y.rows) {
    xe = std::max(xe, std::abs(r.Xe));
    dxe = std::max(dxe, std::abs(r.dXe_dtheta));
    vm = std::max(vm, r.von_mises_max);
    tau = std::max(tau, std::abs(r.d_tau_a));
    f = std::max({f, std::abs(r.d_f_n), std::abs(r.d_f_theta)});
  }
  for (size_t i = 0; i < x.rows.size(); ++i) {
    const AssessRow &a = x.rows[i], &b = y.rows[i];
    const double deg = rad_to_deg(a.theta);
    EXPECT_TRUE(near(a.Xe, b.Xe, xe)) << deg << ": " << a.Xe << " vs " << b.Xe;
    EXPECT_TRUE(near(a.dXe_dtheta, b.dXe_dtheta, 100 * dxe)) << deg << ": " << a.dXe_dtheta << " vs " << b.dXe_dtheta;
    EXPECT_TRUE(near(a.von_mises_max, b.von_mises_max, vm)) << deg;
    EXPECT_TRUE(near(a.sigma_max, b.sigma_max, vm)) << deg;
    EXPECT_TRUE(near(a.tau_max, b.tau_max, vm)) << deg;
    EXPECT_TRUE(near(a.d_tau_a, b.d_tau_a, tau)) << deg;
    EXPECT_TRUE(near(a.d_f_n, b.d_f_n, f)) << deg;
    EXPECT_TRUE(near(a.d_f_theta, b.d_f_theta, f)) << deg;
  }
  EXPECT_EQ(x.verdict, y.verdict);
  EXPECT_NEAR(x.yield_safety_factor, y.yield_safety_factor, rel * y.yield_safety_factor);
  EXPECT_NEAR(x.fatigue_safety_factor, y.fatigue_safety_factor, rel * y.fatigue_safety_factor);
}

TEST(DesignSpace, EScalingMatchesADirectSolve) {
  const RingDesign steel;
  RingDesign other = steel;  // a custom material with steel's nu: only E and the strengths differ
  other.material = Material{"custom", 70e9, steel.material.nu, 2700, 300e6, 400e6, 120e6};
  double e = 0, l = 0;
  ASSERT_TRUE(exactly_scalable(steel, other, &e, &l));
  EXPECT_DOUBLE_EQ(e, 70e9 / 193e9);
  EXPECT_EQ(l, 1.0);
  const AssessOptions o = grid_options();
  const DesignAssessment scaled = scale_assessment(assess_design(steel, o), other, o);
  expect_same_assessment(scaled, assess_design(other, o));
}

TEST(DesignSpace, SimilarityMatchesADirectSolve) {
  const RingDesign base;  // pin knee: zero end offsets
  RingDesign big = base;
  big.R *= 1.7;
  big.b *= 1.7;
  big.h *= 1.7;
  big.material = material_by_name("steel");
  double e = 0, l = 0;
  ASSERT_TRUE(exactly_scalable(base, big, &e, &l));
  EXPECT_NEAR(l, 1.7, 1e-15);
  const AssessOptions o = grid_options();
  const DesignAssessment direct = assess_design(big, o);
  expect_same_assessment(scale_assessment(assess_design(base, o), big, o), direct);
  EXPECT_GT(std::abs(direct.rows.back().Xe), 1.5 * std::abs(assess_design(base, o).rows.back().Xe));
}

// What is not exact: h at fixed b/h and R (R/b changes the axial stiffness
// 12 R^2 / b^2), other nu, the bio knee's offsets under similarity, self-weight.
TEST(DesignSpace, WhatIsNotExactIsRefused) {
  const RingDesign base;
  RingDesign thicker = base;
  thicker.h *= 1.5;
  thicker.b *= 1.5;
  EXPECT_FALSE(exactly_scalable(base, thicker, nullptr, nullptr));
  // ...and pretending it were (stresses ~ h at fixed strain shape) misses the direct solve beyond the tolerance.
  const AssessOptions o = grid_options(60);
  const DesignAssessment a = assess_design(base, o), b = assess_design(thicker, o);
  const double pretend = a.rows.back().Xe;  // similarity at fixed R would keep X_e
  EXPECT_GT(std::abs(b.rows.back().Xe - pretend), 1e-8 * std::abs(pretend));
  RingDesign nu = base;
  nu.material.nu = 0.3;
  EXPECT_FALSE(exactly_scalable(base, nu, nullptr, nullptr));
  RingDesign bio = base, bio_big = base;
  bio.knee = bio_big.knee = KneeJoint::Bio;
  bio_big.R *= 2;
  bio_big.b *= 2;
  bio_big.h *= 2;
  EXPECT_FALSE(exactly_scalable(bio, bio_big, nullptr, nullptr));
  RingDesign bio_e = bio;
  bio_e.material.E *= 2;
  EXPECT_TRUE(exactly_scalable(bio, bio_e, nullptr, nullptr));  // E scaling holds with offsets too
  RingDesign weight = base;
  weight.self_weight = true;
  EXPECT_FALSE(exactly_scalable(weight, weight, nullptr, nullptr));
}

TEST(DesignSpace, ParetoFrontAgainstBruteForce) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> v(0, 12);  // small integers: many ties
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 1 + trial % 40;
    std::vector<double> a(n), b(n);
    std::unique_ptr<bool[]> el(new bool[n]);
    for (int i = 0; i < n; ++i) {
      a[i] = v(rng);
      b[i] = v(rng);
      el[i] = v(rng) > 2;
    }
    if (trial % 7 == 0) a[0] = std::nan("");
    const auto front = pareto_front(a, b, std::span<const bool>(el.get(), n));
    for (int i = 0; i < n; ++i) {
      bool dominated = false;
      for (int j = 0; j < n; ++j)
        if (j != i && el[j] && !std::isnan(a[j]) && a[j] <= a[i] && b[j] <= b[i] && (a[j] < a[i] || b[j] < b[i]))
          dominated = true;
      const bool expected = el[i] && !std::isnan(a[i]) && !dominated;
      EXPECT_EQ(front[i], expected) << "trial " << trial << " point " << i;
    }
  }
}

// Every row equals an independent assess_design of that design (to the solver
// tolerance), with the continuation, the scalings and two threads.
TEST(DesignSpace, RowsEqualIndependentAssessments) {
  DesignGrid g;
  Material steel2 = material_by_name("steel");  // same nu as steel: E-scaled
  steel2.name = "soft-steel";
  steel2.E = 100e9;
  g.materials = {material_by_name("steel"), material_by_name("delrin"), steel2};
  g.aspects = {2, 10};
  g.h = {0.3e-3, 0.6e-3, 0.9e-3};
  g.R = {0.0762};
  ExploreOptions o;
  o.assess = grid_options(30);
  o.jobs = 2;
  int calls = 0;
  const ExploreResult r = explore_design_space(g, o, [&](int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
    return true;
  });
  ASSERT_EQ(r.designs.size(), 18u);
  EXPECT_FALSE(r.cancelled);
  EXPECT_GT(calls, 0);
  int scaled = 0;
  for (const DesignOutcome& d : r.designs) {
    ASSERT_TRUE(d.status.ok()) << d.status.text();
    scaled += d.scaled;
    RingDesign x;
    x.material = d.material;
    x.h = d.h;
    x.b = d.b;
    x.R = d.R;
    expect_same_assessment(d.assessment, assess_design(x, o.assess));
    EXPECT_NEAR(d.angle_resolution_30, d.assessment.rows[1].angle_resolution, 1e-15);  // grid has 30 deg
  }
  EXPECT_EQ(scaled, 6);  // the soft-steel designs
}

TEST(DesignSpace, FailuresAndCancellationAreRows) {
  DesignGrid g;
  g.materials = {material_by_name("steel")};
  g.aspects = {10, 100};  // b = 100 h = 60 mm < R; 200 h would exceed R
  g.h = {0.6e-3, 1.0e-3};
  g.R = {0.0762};
  ExploreOptions o;
  o.assess = grid_options(60);
  o.jobs = 1;
  const ExploreResult r = explore_design_space(g, o);
  ASSERT_EQ(r.designs.size(), 4u);
  EXPECT_TRUE(r.designs[0].status.ok());
  EXPECT_EQ(r.designs[3].status.outcome, SolveOutcome::InvalidInput);
  EXPECT_NE(r.designs[3].status.text().find("invalid: section width b"), std::string::npos)
      << r.designs[3].status.text();
  // A solver that cannot converge: every design a row that says so.
  o.solver.max_iterations = 1;
  o.solver.max_halvings = 0;
  const ExploreResult f = explore_design_space(g, o);
  for (const DesignOutcome& d : f.designs)
    if (d.status.outcome != SolveOutcome::InvalidInput) {
      EXPECT_EQ(d.status.outcome, SolveOutcome::NotConverged) << d.status.text();
      EXPECT_EQ(d.status.text().rfind("not converged: theta = ", 0), 0u) << d.status.text();
    }
  // Cancel after the first design.
  o.solver = {};
  const ExploreResult c = explore_design_space(g, o, [](int done, int) { return done < 2; });
  EXPECT_TRUE(c.cancelled);
  int cancelled = 0;
  for (const DesignOutcome& d : c.designs) cancelled += d.status.outcome == SolveOutcome::Cancelled;
  EXPECT_GE(cancelled, 1);
}

}  // namespace
}  // namespace kneering
