// Section properties of the rectangle (MODEL.md §5) against independent
// references: Timoshenko & Goodier's table value and the thin-strip asymptote.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kneering/common/errors.hpp"
#include "kneering/rod/section.hpp"

using namespace kneering;

// Timoshenko & Goodier, Theory of Elasticity (3rd ed.), torsion of
// rectangular bars, table: k1 = 0.1406 for a square, J = k1 b^4.
TEST(Section, SquareTorsionConstantMatchesTimoshenkoTable) {
  const double b = 0.01;
  EXPECT_NEAR(saint_venant_torsion_constant(b, b) / std::pow(b, 4), 0.1406, 5e-5);
}

// For b/h -> infinity, tanh(n pi b / 2h) -> 1 and the series gives
// J = (b h^3 / 3)(1 - c h/b), c = (192/pi^5) sum_{n odd} 1/n^5 = (192/pi^5)(31/32) zeta(5) = 0.630247...
// (the textbook's 0.630). The neglected tanh terms are below exp(-pi b/h).
TEST(Section, ThinStripAsymptote) {
  const double zeta5 = 1.0369277551433699263;
  const double c = 192.0 / std::pow(std::numbers::pi, 5) * 31.0 / 32.0 * zeta5;
  EXPECT_NEAR(c, 0.630, 5e-4);
  const double h = 1e-3;
  for (double ratio : {12.0, 20.0, 50.0, 100.0}) {
    const double b = ratio * h;
    const double asym = b * h * h * h / 3 * (1 - c * h / b);
    EXPECT_NEAR(saint_venant_torsion_constant(b, h) / asym, 1.0, 1e-12) << "b/h = " << ratio;
    EXPECT_NEAR(saint_venant_torsion_constant(b, h) / (b * h * h * h / 3 * (1 - 0.630 * h / b)), 1.0, 1e-4);
  }
}

// The truncated series equals a brute-force sum of 10^5 terms to 1e-12.
TEST(Section, SeriesIsConvergedTo1e12) {
  for (double ratio : {1.0, 2.0, 3.0, 6.0}) {
    const double p = ratio, q = 1.0;
    long double sum = 0;
    for (long n = 1; n < 200000; n += 2)
      sum += std::tanh(static_cast<long double>(n) * std::numbers::pi_v<long double> * p / (2 * q)) /
             std::pow(static_cast<long double>(n), 5);
    const double ref = static_cast<double>(p * q * q * q / 3 *
                                           (1 - 192 / std::pow(std::numbers::pi_v<long double>, 5) * (q / p) * sum));
    EXPECT_NEAR(saint_venant_torsion_constant(p, q) / ref, 1.0, 1e-12) << ratio;
    EXPECT_DOUBLE_EQ(saint_venant_torsion_constant(q, p), saint_venant_torsion_constant(p, q));
  }
}

TEST(Section, RectangleProperties) {
  const double b = 6.35e-3, h = 0.635e-3;
  const SectionProperties s = rectangle_section(b, h);
  EXPECT_DOUBLE_EQ(s.A, b * h);
  EXPECT_DOUBLE_EQ(s.I22, b * h * h * h / 12);
  EXPECT_DOUBLE_EQ(s.I33, h * b * b * b / 12);
  EXPECT_DOUBLE_EQ(s.J, saint_venant_torsion_constant(b, h));
  // J is below the polar moment (Saint-Venant's inequality) and above the thin-strip bound with 0.63.
  EXPECT_LT(s.J, s.I22 + s.I33);
  const SectionProperties polar = rectangle_section(b, h, Torsion::Polar);
  EXPECT_DOUBLE_EQ(polar.J, s.I22 + s.I33);
}

TEST(Section, StiffnessFromMaterial) {
  const SectionProperties s = rectangle_section(2e-3, 1e-3);
  const Material steel;  // 193 GPa, nu 0.25
  const RodStiffness k = rod_stiffness(s, steel);
  EXPECT_DOUBLE_EQ(k.EA, 193e9 * s.A);
  EXPECT_DOUBLE_EQ(k.GJ, 193e9 / 2.5 * s.J);
  EXPECT_DOUBLE_EQ(k.EI22, 193e9 * s.I22);
  EXPECT_DOUBLE_EQ(k.EI33, 193e9 * s.I33);
}

TEST(Section, BadInputNamesTheValue) {
  try {
    rectangle_section(0.0, 1e-3);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("width b"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rectangle_section(1e-3, std::nan("")), InvalidInput);
  EXPECT_THROW(saint_venant_torsion_constant(-1, 1), InvalidInput);
  RodStiffness k{1, 1, 1, 0};
  try {
    k.validate();
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("EI33"), std::string::npos) << e.what();
  }
}
