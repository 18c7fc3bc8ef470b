// Section stresses (docs/MODEL.md §8) against independent references:
// Timoshenko & Goodier's table for the torsion of rectangular bars, the
// thin-strip limit, and the beam formulas applied to the solved moments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/rod/section.hpp"
#include "kneering/rod/section_stress.hpp"

using namespace kneering;

namespace {
// Timoshenko & Goodier, Theory of Elasticity (3rd ed.), §109, table for a
// rectangular bar b x a (b >= a): tau_max = k G theta a = T / (k2 b a^2),
// J = k1 b a^3.
struct TableRow {
  double ratio, k, k1, k2;
};
constexpr TableRow kTable[] = {{1.0, 0.675, 0.141, 0.208}, {1.5, 0.848, 0.196, 0.231}, {2.0, 0.930, 0.229, 0.246},
                               {3.0, 0.985, 0.263, 0.267}, {5.0, 0.999, 0.291, 0.291}, {10.0, 1.000, 0.312, 0.312}};
}  // namespace

TEST(SectionStress, ShearFactorMatchesTimoshenkoTable) {
  for (const TableRow& row : kTable) {
    const double a = 1e-3, b = row.ratio * a;
    const double k = torsion_shear_factor(b, a);
    EXPECT_NEAR(k, row.k, 1e-3) << "b/a = " << row.ratio;
    // The table's k2 from our k and J: T = G J theta, tau = k G theta a = T / (k2 b a^2).
    const double k2 = saint_venant_torsion_constant(b, a) / (k * b * a * a * a);
    EXPECT_NEAR(k2, row.k2, 1.5e-3) << "b/a = " << row.ratio;
  }
}

// For b/h -> infinity only the n = 1 term survives: 1 - k ~ (8/pi^2) / cosh(pi b / 2h);
// the factor is symmetric in its two sides.
TEST(SectionStress, ThinStripLimitAndSymmetry) {
  for (double ratio : {4.0, 6.0, 10.0}) {
    const double k = torsion_shear_factor(ratio, 1.0);
    const double lead = 8 / (std::numbers::pi * std::numbers::pi) / std::cosh(std::numbers::pi * ratio / 2);
    EXPECT_NEAR((1 - k) / lead, 1.0, 2e-3) << "b/h = " << ratio;  // next term ~ exp(-pi b/h)/9
    EXPECT_DOUBLE_EQ(torsion_shear_factor(1.0, ratio), k);
  }
  EXPECT_DOUBLE_EQ(torsion_shear_factor(100.0, 1.0), 1.0);
  EXPECT_THROW(torsion_shear_factor(0.0, 1.0), InvalidInput);
  EXPECT_THROW(torsion_shear_factor(1.0, std::nan("")), InvalidInput);
}

// On solved rings the stresses from the curvatures equal the beam formulas on
// the internal moments and force: tau = M_t / (k2 b h^2) with Timoshenko's
// k2 = 0.312 for b/h = 10, and sigma = |N|/A + M2 (h/2)/I22 + M3 (b/2)/I33.
TEST(SectionStress, StressesOfASolvedRingFollowFromItsLoads) {
  RingDesign bio;
  bio.knee = KneeJoint::Bio;
  for (const RingDesign& d : {RingDesign{}, bio}) {
    const RingModel model(d);
    const RingSolution ring = model.solve(deg_to_rad(75));
    ASSERT_TRUE(ring.summary.IsSolutionUsable()) << ring.summary.BriefReport();
    const SectionProperties sec = rectangle_section(d.b, d.h);
    const std::vector<StationStress> st = ring_stresses(d, ring);
    ASSERT_EQ(st.size(), ring.shape.size());
    double tau_max = 0;
    for (size_t i = 0; i < st.size(); ++i) {
      const RodSample& r = ring.shape[i];
      const Eigen::Vector3d m = r.frame.transpose() * r.moment;  // deformed-frame components
      const double axial = std::abs(r.frame.col(0).dot(r.force)) / sec.A;
      const double sigma = axial + std::abs(m.y()) * 0.5 * d.h / sec.I22 + std::abs(m.z()) * 0.5 * d.b / sec.I33;
      EXPECT_NEAR(st[i].normal, sigma, 1e-6 * sigma + 1e-3) << "s = " << r.s;
      EXPECT_NEAR(st[i].shear, std::abs(m.x()) / (0.312 * d.b * d.h * d.h), 3e-3 * st[i].shear + 1e-3) << "s = " << r.s;
      EXPECT_GE(st[i].von_mises_bound, std::max(st[i].normal, std::sqrt(3.0) * st[i].shear));
      tau_max = std::max(tau_max, st[i].shear);
    }
    const PeakStress peak = peak_stresses(st);
    EXPECT_DOUBLE_EQ(peak.shear.shear, tau_max);
    EXPECT_GT(peak.von_mises_bound.von_mises_bound, 0);
    // The paper's ring at 75 deg: hundreds of MPa, below a spring steel's yield.
    EXPECT_GT(peak.von_mises_bound.von_mises_bound, 50e6);
    EXPECT_LT(peak.von_mises_bound.von_mises_bound, 2000e6);
  }
}

// The undeformed ring (theta = 0 on the pin knee) carries no stress.
TEST(SectionStress, TheUndeformedRingIsStressFree) {
  const RingDesign d;
  const RingSolution ring = RingModel(d).solve(0.0);
  ASSERT_TRUE(ring.summary.IsSolutionUsable());
  const PeakStress peak = peak_stresses(ring_stresses(d, ring));
  EXPECT_LT(peak.von_mises_bound.von_mises_bound, 1e-3);  // Pa
}
