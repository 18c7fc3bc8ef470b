// The paper's figures (MODEL.md §7): checks against independent formulas and
// physical limits, never numbers printed by the code under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "kneering/common/errors.hpp"
#include "kneering/knee/knee_kinematics.hpp"
#include "kneering/studies/study.hpp"

using namespace kneering;

namespace {

StudySettings coarse(double step_deg = 10) {
  StudySettings s;
  s.theta_step_deg = step_deg;
  return s;
}

const Series& series(const FigureData& f, size_t panel, const std::string& name) {
  for (const Series& s : f.panels.at(panel).series)
    if (s.name == name) return s;
  throw std::runtime_error("no series " + name + " in " + f.id);
}

double polyline_length(const std::vector<double>& x, const std::vector<double>& y) {
  double L = 0;
  for (size_t i = 1; i < x.size(); ++i) L += std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
  return L;
}

}  // namespace

TEST(Study, UnknownFigureAndBadSettingsAreRefusedWithTheValue) {
  try {
    make_figure("fig11");
    FAIL() << "fig11 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("fig11"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fig10"), std::string::npos) << "lists the allowed ids";
  }
  StudySettings s;
  s.theta_step_deg = 0;
  EXPECT_THROW(make_figure("fig3", s), InvalidInput);
  s = {};
  s.theta_max_deg = 151;
  EXPECT_THROW(make_figure("fig3", s), InvalidInput);
  s = {};
  s.threads = 0;
  EXPECT_THROW(make_figure("fig8", s), InvalidInput);
}

TEST(Study, ThetaAxisIsInclusiveAndInDegrees) {
  const auto t = coarse(10).thetas();
  ASSERT_EQ(t.size(), 13u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), deg_to_rad(120), 1e-15);
  const FigureData f = make_figure("fig3", coarse(10));
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].series.size(), 3u);
  EXPECT_DOUBLE_EQ(f.panels[0].series[0].x.back(), 120.0);
}

// Fig. 9: Y_e and Z_e are the offsets (9) prescribed at the calf foot,
// computed here from (7), (8) directly: Y_e = h cos(theta) - s_slide sin(theta),
// Z_e = h sin(theta).
TEST(Study, Fig9OffsetsAreEquation9OfModel3) {
  const StudySettings s = coarse(15);
  const FigureData f = make_figure("fig9", s);
  const Series& ye = series(f, 0, "Y_e");
  const Series& ze = series(f, 0, "Z_e");
  ASSERT_EQ(ye.x.size(), s.thetas().size());
  for (size_t i = 0; i < ye.x.size(); ++i) {
    const double t = deg_to_rad(ye.x[i]);
    const double h = model3_h(t, s.knee.a), sl = model3_s_slide(t, s.knee.a);
    EXPECT_NEAR(ye.y[i], 1e3 * (h * std::cos(t) - sl * std::sin(t)), 1e-9) << ye.x[i];
    EXPECT_NEAR(ze.y[i], 1e3 * h * std::sin(t), 1e-9) << ze.x[i];
  }
}

// Fig. 7: the calf foot of Example 1 stays on the X axis (Y_e = Z_e = 0), the
// ring is nearly inextensible (axial strain n/EA ~ 1e-7), so the deformed
// centreline keeps the undeformed length; the feet sit at 0 and 2R + X_e.
TEST(Study, Fig7IsAnInextensibleRingWithItsFootOnTheAxis) {
  const FigureData f = make_figure("fig7");
  ASSERT_EQ(f.panels.size(), 3u);
  for (const Panel& p : f.panels) EXPECT_TRUE(p.equal_axes) << p.title;
  const Series& xz = series(f, 0, "deformed, theta = 45 deg");
  const Series& xy = series(f, 1, "deformed, theta = 45 deg");
  const Series& yz = series(f, 2, "deformed, theta = 45 deg");
  const Series& ghost = series(f, 0, "undeformed");
  EXPECT_TRUE(ghost.dashed);
  ASSERT_GE(xz.x.size(), 65u);
  EXPECT_NEAR(xz.x.front(), 0, 1e-12);
  EXPECT_NEAR(xz.y.front(), 0, 1e-12);
  EXPECT_NEAR(yz.x.back(), 0, 1e-9);  // Y(L) / R
  EXPECT_NEAR(yz.y.back(), 0, 1e-9);  // Z(L) / R
  EXPECT_NEAR(ghost.x.back(), 2, 1e-12);
  // 3D polyline length of the deformed and of the undeformed centreline.
  double deformed = 0;
  for (size_t i = 1; i < xz.x.size(); ++i)
    deformed += std::sqrt(std::pow(xz.x[i] - xz.x[i - 1], 2) + std::pow(xy.y[i] - xy.y[i - 1], 2) +
                          std::pow(xz.y[i] - xz.y[i - 1], 2));
  const double undeformed = polyline_length(ghost.x, ghost.y);
  EXPECT_NEAR(deformed, undeformed, 1e-4 * undeformed);
  // The twist moves the ring out of its plane: a visible Y excursion.
  EXPECT_GT(*std::max_element(xy.y.begin(), xy.y.end()) - *std::min_element(xy.y.begin(), xy.y.end()), 1e-2);
}

// M_t R / (E I33) depends on the material only through GJ / (E I33) =
// J / (2 (1 + nu) I33), and the shape is independent of E (a displacement-
// driven problem, no self-weight): two materials with the same nu and
// different E give identical normalized curves; a different nu does not.
TEST(Study, NormalizedTwistingMomentDependsOnTheMaterialOnlyThroughNu) {
  const std::vector<double> thetas{deg_to_rad(10), deg_to_rad(40), deg_to_rad(80), deg_to_rad(120)};
  const Material steel = material_by_name("steel");
  const Material soft{"custom", 1.7e9, steel.nu, 1000};
  Material other_nu = steel;
  other_nu.nu = 0.45;
  auto mt = [&](const Material& m) {
    std::vector<double> out;
    for (const RingSolution& s : solve_ring_sweep(example1_ring(m, 3), thetas, {}, Formulation::Quaternion))
      out.push_back(s.Mt_norm);
    return out;
  };
  const auto a = mt(steel), b = mt(soft), c = mt(other_nu);
  double max_nu_effect = 0;
  for (size_t i = 0; i < thetas.size(); ++i) {
    EXPECT_NEAR(a[i], b[i], 1e-8) << "theta index " << i;
    max_nu_effect = std::max(max_nu_effect, std::abs(a[i] - c[i]));
  }
  EXPECT_GT(max_nu_effect, 1e-4) << "nu changes GJ/EI33 and must change M_t R/(E I33)";
}

TEST(Study, Fig8HasTwelveSweepsAndThreadsDoNotChangeTheResult) {
  StudySettings s = coarse(20);
  const FigureData one = make_fig8(s);
  s.threads = 2;
  const FigureData two = make_figure("fig8", s);
  ASSERT_EQ(one.panels.size(), 1u);
  ASSERT_EQ(one.panels[0].series.size(), 12u);
  for (size_t i = 0; i < 12; ++i) {
    const Series& x = one.panels[0].series[i];
    EXPECT_EQ(x.y.size(), s.thetas().size());
    EXPECT_EQ(x.name, two.panels[0].series[i].name);
    EXPECT_EQ(x.y, two.panels[0].series[i].y) << x.name;  // independent sweeps: bitwise equal
    EXPECT_NEAR(x.y.front(), 0, 1e-9) << "no twist, no moment at theta = 0";
  }
}

// The "without ring" curves of Fig. 10 are the bio knee's inverse dynamics
// with zero calf loads, and "with ring" adds exactly the ring's loads.
TEST(Study, Fig10WithoutRingIsInverseDynamicsWithZeroLoads) {
  const StudySettings s = coarse(10);
  const Fig10Data d = compute_fig10(s, example2_ring());
  ASSERT_EQ(d.theta.size(), 13u);
  for (size_t i = 0; i < d.theta.size(); ++i) {
    const KneeForces ref = inverse_dynamics(KneeJoint::Bio, d.theta[i], s.knee, s.body);
    EXPECT_DOUBLE_EQ(d.without_ring[i].f_n, ref.f_n);
    EXPECT_DOUBLE_EQ(d.without_ring[i].f_theta, ref.f_theta);
    EXPECT_DOUBLE_EQ(d.without_ring[i].tau_a, ref.tau_a);
  }
  const FigureData f = fig10_figure(d);
  ASSERT_EQ(f.panels.size(), 3u);
  EXPECT_TRUE(series(f, 1, "without ring").dashed);
  EXPECT_EQ(d.differences[1].quantity, "f_theta");
  EXPECT_DOUBLE_EQ(d.differences[1].paper_pct, 14.5);
}

// The peak-relative difference follows its definition (MODEL.md §7),
// recomputed here over theta < 90 deg, and is bounded by the pointwise maximum.
TEST(Study, Fig10DifferencesFollowTheirDefinition) {
  const StudySettings s = coarse(5);
  const Fig10Data d = compute_fig10(s, example2_ring());
  double dmax = 0, wmax = 0;
  for (size_t i = 0; i < d.theta.size(); ++i)
    if (d.theta[i] < deg_to_rad(89.999)) {
      dmax = std::max(dmax, std::abs(d.with_ring[i].tau_a - d.without_ring[i].tau_a));
      wmax = std::max(wmax, std::abs(d.without_ring[i].tau_a));
    }
  EXPECT_NEAR(d.differences[2].peak_relative_pct, 100 * dmax / wmax, 1e-12);
  for (const Fig10Difference& x : d.differences) {
    EXPECT_GT(x.peak_relative_pct, 0) << x.quantity;
    EXPECT_GE(x.pointwise_max_pct, x.peak_relative_pct * (1 - 1e-12)) << x.quantity;
    EXPECT_LT(x.theta_pointwise_deg, 90) << x.quantity;
  }
}

// Limit: the ring's loads are proportional to E for prescribed end motions,
// so an infinitely soft ring leaves the knee forces unchanged, and doubling
// E doubles the differences.
TEST(Study, Fig10DifferencesVanishForAnInfinitelySoftRingAndScaleWithE) {
  const StudySettings s = coarse(10);
  RingDesign soft = example2_ring();
  soft.material = Material{"custom", 1e3, 0.35, 1420};  // 1 kPa, the smallest E the tool accepts
  RingDesign softer2 = soft;
  softer2.material.E = 2e3;
  const Fig10Data a = compute_fig10(s, soft), b = compute_fig10(s, softer2);
  for (size_t q = 0; q < 3; ++q) {
    EXPECT_LT(a.differences[q].peak_relative_pct, 1e-6) << a.differences[q].quantity;
    EXPECT_NEAR(b.differences[q].peak_relative_pct, 2 * a.differences[q].peak_relative_pct,
                1e-6 * b.differences[q].peak_relative_pct)
        << a.differences[q].quantity;
  }
}

// Fig. 4b: the mean printed with the ratio panel is the uniform-in-theta mean
// of the plotted ratio (trapezoid rule on a fine grid, to 1e-3).
TEST(Study, Fig4bMeanIsTheAverageOfTheRatioCurve) {
  StudySettings s;
  s.theta_step_deg = 0.25;
  s.theta_min_deg = 10;  // away from theta = 0 where v_slide may vanish
  const FigureData f = make_figure("fig4b", s);
  ASSERT_EQ(f.panels.size(), 2u);
  const Series& r = series(f, 1, "v_roll / v_slide");
  const Series& m = series(f, 1, "mean");
  ASSERT_EQ(r.x.size(), s.thetas().size()) << "the ratio is finite on 10..120 deg";
  double area = 0;
  for (size_t i = 1; i < r.x.size(); ++i) area += 0.5 * (r.y[i] + r.y[i - 1]) * (r.x[i] - r.x[i - 1]);
  EXPECT_NEAR(m.y.front(), area / (r.x.back() - r.x.front()), 1e-3 * std::abs(m.y.front()));
}

// Fig. 3 and 4a show Model 3 consistently: contact = x0 - s_roll + s_slide.
TEST(Study, Fig3Model3IsX0MinusRollingPlusSlidingOfFig4a) {
  const StudySettings s = coarse(5);
  const FigureData f3 = make_figure("fig3", s), f4 = make_figure("fig4a", s);
  const Series& c = series(f3, 0, "Model 3 (rolling and sliding)");
  const Series& roll = series(f4, 0, "s_roll");
  const Series& slide = series(f4, 0, "s_slide (7)");
  for (size_t i = 0; i < c.x.size(); ++i) EXPECT_NEAR(c.y[i], 1e3 * s.knee.x0 - roll.y[i] + slide.y[i], 1e-9) << c.x[i];
}

// Progress counts every solved angle of the 12 sweeps; returning false stops
// the study with StudyCancelled (on one or two threads).
TEST(Study, Fig8ReportsProgressAndCanBeCancelled) {
  StudySettings s = coarse(30);
  std::atomic<int> last{0}, calls{0};
  make_fig8(s, [&](int done, int total) {
    EXPECT_EQ(total, 12 * 5);
    last = done;
    ++calls;
    return true;
  });
  EXPECT_EQ(last.load(), 60);
  EXPECT_EQ(calls.load(), 60);
  for (int threads : {1, 2}) {
    s.threads = threads;
    EXPECT_THROW(make_fig8(s, [](int done, int) { return done < 7; }), StudyCancelled) << threads;
  }
  EXPECT_THROW(make_figure("fig9", coarse(10), [](int done, int) { return done < 3; }), StudyCancelled);
}
