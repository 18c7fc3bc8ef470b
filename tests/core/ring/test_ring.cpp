// The ring preset (MODEL.md §5): a closed-form linear (Castigliano) check,
// symmetry, the two formulations, energy balance, and input validation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "kneering/common/errors.hpp"
#include "kneering/ring/ring.hpp"
#include "kneering/rod/section.hpp"

using namespace kneering;
using Eigen::Vector3d;

namespace {
constexpr double pi = std::numbers::pi;

RingDesign design(double aspect, const char* material = "steel") {
  RingDesign d;
  d.material = material_by_name(material);
  d.b = aspect * d.h;
  return d;
}

// Normalized difference of two ring solutions (lengths by R, forces by
// EI33/R^2, moments by EI33/R).
double normalized_diff(const RingSolution& a, const RingSolution& b, const RingDesign& d) {
  const double EI33 = d.material.E * d.h * d.b * d.b * d.b / 12;
  const double F = EI33 / (d.R * d.R), M = EI33 / d.R;
  return std::max({std::abs(a.Xe - b.Xe) / d.R, std::abs(a.Ye - b.Ye) / d.R, std::abs(a.Ze - b.Ze) / d.R,
                   (a.force_L - b.force_L).cwiseAbs().maxCoeff() / F,
                   (a.moment_L - b.moment_L).cwiseAbs().maxCoeff() / M});
}

// Strain energy int (M1^2/GJ + M2^2/EI22 + M3^2/EI33 + N1^2/EA) / 2 ds,
// Simpson's rule over the uniform stations (deformed-frame components).
double strain_energy(const RingSolution& s, const RodStiffness& k) {
  const size_t n = s.shape.size() - 1;
  EXPECT_EQ(n % 2, 0u);
  const double h = s.shape.back().s / double(n);
  double U = 0;
  for (size_t i = 0; i <= n; ++i) {
    const Vector3d M = s.shape[i].frame.transpose() * s.shape[i].moment;
    const double N1 = s.shape[i].frame.col(0).dot(s.shape[i].force);
    const double e = 0.5 * (M(0) * M(0) / k.GJ + M(1) * M(1) / k.EI22 + M(2) * M(2) / k.EI33 + N1 * N1 / k.EA);
    U += ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2)) * h / 3 * e;
  }
  return U;
}
}  // namespace

// Small twist, linear theory. The half ring in the X-Z plane,
// r(beta) = R (1 - cos beta, 0, -sin beta), tangent t = (sin b, 0, -cos b),
// i_y = (cos b, 0, sin b), i_z = -Y. The calf foot (beta = pi, at (2R, 0, 0))
// rotates by theta about X with Y = Z = 0 held; the in-plane problem
// (F_X = 0, no in-plane motion) carries no load, so the tip loads are
// F = F_Y Y, M = M_X X + M_Z Z. The internal moment at beta is
//   m = M + (r(pi) - r(beta)) x F = (M_X - R sin(b) F_Y, 0, M_Z + R (1 + cos b) F_Y),
// its torsion T = m . t and out-of-plane bending B = m . i_y (stiffness EI22):
//   dT/d(F_Y, M_X, M_Z) = (-R (1 + cos b), sin b, -cos b),
//   dB/d(F_Y, M_X, M_Z) = (R sin b, cos b, sin b).
// The complementary energy U = int (T^2/2GJ + B^2/2EI22) R db gives by
// Castigliano (delta_Y, phi_X, phi_Z) = C (F_Y, M_X, M_Z) with
//   C_ij = R int_0^pi (t_i t_j / GJ + b_i b_j / EI22) db,
// and the twist (0, theta, 0) needs (F_Y, M_X, M_Z) = C^-1 (0, theta, 0).
TEST(Ring, SmallTwistMatchesCastigliano) {
  for (double aspect : {2.0, 6.0, 10.0}) {
    const RingDesign d = design(aspect);
    const SectionProperties sec = rectangle_section(d.b, d.h);
    const double GJ = d.material.G() * sec.J, EI22 = d.material.E * sec.I22, R = d.R;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    const int n = 2000;  // Simpson on trigonometric polynomials: error ~ 1e-13
    for (int i = 0; i <= n; ++i) {
      const double b = pi * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      const Vector3d t(-R * (1 + std::cos(b)), std::sin(b), -std::cos(b)),
          bb(R * std::sin(b), std::cos(b), std::sin(b));
      C += w * (pi / n) / 3 * R * (t * t.transpose() / GJ + bb * bb.transpose() / EI22);
    }
    const double theta = 1e-4;
    const Vector3d P = C.inverse() * Vector3d(0, theta, 0);  // F_Y, M_X, M_Z
    ShootingOptions o;
    o.tolerance = 1e-14;
    RingModel model(d, o);
    const RingSolution s = model.solve(theta);
    ASSERT_TRUE(s.summary.IsSolutionUsable()) << s.summary.BriefReport();
    EXPECT_NEAR(s.Mt / P(1), 1.0, 1e-6) << "b/h = " << aspect;
    EXPECT_NEAR(s.moment_L.x(), P(1), 1e-6 * std::abs(P(1)));
    EXPECT_NEAR(s.force_L.y(), P(0), 1e-6 * std::abs(P(0)));
    EXPECT_NEAR(s.moment_L.z(), P(2), 1e-6 * std::abs(P(1)));
    EXPECT_NEAR(s.force_L.x(), 0.0, 1e-12);  // the prismatic joint carries no X force
    // Reactions at the thigh foot: n(0) = F, m(0) = M + (2R, 0, 0) x F
    // (out-of-plane components; the in-plane ones are second order,
    // O(theta^2 EI33 / R^2), and EI33 >> EI22).
    const Vector3d F(0, P(0), 0), M(P(1), 0, P(2));
    const Vector3d m0 = M + Vector3d(2 * R, 0, 0).cross(F);
    const Vector3d n0 = s.shape.front().force, mm0 = s.shape.front().moment;
    EXPECT_NEAR(n0.y(), F.y(), 1e-6 * std::abs(F.y()));
    EXPECT_NEAR(mm0.x(), m0.x(), 1e-6 * m0.norm());
    EXPECT_NEAR(mm0.z(), m0.z(), 1e-6 * m0.norm());
    const double EI33 = d.material.E * sec.I33;
    EXPECT_LT(std::abs(n0.x()) + std::abs(n0.z()), 10 * theta * theta * EI33 / (R * R));
    EXPECT_LT(std::abs(mm0.y()), 10 * theta * theta * EI33 / R);
    EXPECT_GT(s.Mt, 0);
  }
}

TEST(Ring, Example1IsSymmetricInTheta) {
  const RingDesign d = design(2);
  RingModel model(d);
  for (double deg : {15.0, 45.0, 90.0, 150.0}) {
    const RingSolution p = model.solve(deg_to_rad(deg)), m = model.solve(-deg_to_rad(deg));
    ASSERT_TRUE(p.summary.IsSolutionUsable() && m.summary.IsSolutionUsable());
    EXPECT_NEAR(m.Mt_norm, -p.Mt_norm, 1e-9) << deg;
    EXPECT_NEAR(m.Xe / d.R, p.Xe / d.R, 1e-9) << deg;
    EXPECT_NEAR(p.Ye, 0, 1e-13);
    EXPECT_NEAR(p.Ze, 0, 1e-13);
    EXPECT_GT(p.Mt, 0);
    EXPECT_LT(p.Xe, 0);  // twisting shortens the diameter
  }
}

TEST(Ring, UndeformedAtZeroFlexion) {
  RingModel model(design(3));
  const RingSolution s = model.solve(0.0);
  ASSERT_TRUE(s.summary.IsSolutionUsable());
  EXPECT_NEAR(s.Xe, 0, 1e-14);
  EXPECT_NEAR(s.Mt, 0, 1e-14);
  ASSERT_GE(s.shape.size(), 65u);
  for (const RodSample& p : s.shape) {
    const double a = p.s / model.design().R;
    EXPECT_LT((p.position - model.design().R * Vector3d(1 - std::cos(a), 0, -std::sin(a))).norm(), 1e-12);
  }
}

TEST(Ring, FormulationsAgreeOnEveryExample) {
  struct Case {
    RingDesign d;
    double deg;
  };
  std::vector<Case> cases;
  for (double aspect : {2.0, 3.0, 6.0})
    for (const char* mat : {"steel", "delrin"})
      for (double deg : {45.0, 120.0}) cases.push_back({design(aspect, mat), deg});
  RingDesign bio;  // Example 2: Table 4 steel ring, Model 3 knee
  bio.knee = KneeJoint::Bio;
  for (double deg : {30.0, 90.0, 150.0}) cases.push_back({bio, deg});
  bio.offsets = Offsets::Kinematic;
  cases.push_back({bio, 120.0});
  RingDesign w = design(2);
  w.self_weight = true;
  w.torsion = Torsion::Polar;
  cases.push_back({w, 60.0});
  // The paper's variables vary faster where 1 + T11 is small (the calf foot
  // at large theta), so its discretization error at the default 4 steps per
  // segment reaches 4e-8 in Example 2 at 150 deg; at 8 steps both are
  // converged below 1e-9 (docs/SOLVER.md).
  ShootingOptions fine;
  fine.steps_per_segment = 8;
  for (const Case& c : cases) {
    const RingSolution q = RingModel(c.d, fine, Formulation::Quaternion).solve(deg_to_rad(c.deg));
    const RingSolution a = RingModel(c.d, fine, Formulation::Paper).solve(deg_to_rad(c.deg));
    ASSERT_TRUE(q.summary.IsSolutionUsable()) << q.summary.BriefReport();
    ASSERT_TRUE(a.summary.IsSolutionUsable()) << a.summary.BriefReport();
    EXPECT_LT(normalized_diff(q, a, c.d), 1e-8)
        << c.d.material.name << " b/h " << c.d.b / c.d.h << " " << to_string(c.d.knee) << " " << c.deg << " deg";
  }
}

// Example 2: the calf foot sits at the prescribed offsets (9), and the
// strain energy changes at the rate of the work of the attachment:
// dU/dtheta = n(L) . d(0, Y_e, Z_e)/dtheta + m(L) . X (X is free with n_X = 0).
TEST(Ring, Example2OffsetsAndEnergyBalance) {
  RingDesign d;
  d.knee = KneeJoint::Bio;
  RingModel model(d);
  const SectionProperties sec = rectangle_section(d.b, d.h);
  const RodStiffness k = rod_stiffness(sec, d.material);
  const double theta = deg_to_rad(60), dt = 1e-4;
  const RingSolution s = model.solve(theta), sp = model.solve(theta + dt, &s), sm = model.solve(theta - dt, &s);
  ASSERT_TRUE(s.summary.IsSolutionUsable() && sp.summary.IsSolutionUsable() && sm.summary.IsSolutionUsable());
  const Eigen::Vector2d off = model.end_offsets(theta);
  EXPECT_NEAR(s.Ye, off(0), 1e-13);
  EXPECT_NEAR(s.Ze, off(1), 1e-13);
  const double hh = 0.0253 * theta * (0.146 + theta * (0.493 - 0.107 * theta));  // (8) times r_maj
  EXPECT_NEAR(off(1), hh * std::sin(theta), 1e-12);
  const double dU = (strain_energy(sp, k) - strain_energy(sm, k)) / (2 * dt);
  const Eigen::Vector2d doff = (model.end_offsets(theta + dt) - model.end_offsets(theta - dt)) / (2 * dt);
  const double power = s.force_L.y() * doff(0) + s.force_L.z() * doff(1) + s.moment_L.x();
  EXPECT_NEAR(dU / power, 1.0, 1e-6) << dU << " " << power;
  // Calf loads (MODEL.md §5): F_c = -n(L), e_r = (0, cos, sin), e_theta = (0, -sin, cos).
  EXPECT_NEAR(s.calf.f_rr, -(s.force_L.y() * std::cos(theta) + s.force_L.z() * std::sin(theta)), 1e-12);
  EXPECT_NEAR(s.calf.f_rtheta, -(-s.force_L.y() * std::sin(theta) + s.force_L.z() * std::cos(theta)), 1e-12);
  EXPECT_NEAR(s.calf.tau_r, -(s.moment_L.x() + s.Ye * s.force_L.z() - s.Ze * s.force_L.y()), 1e-12);
}

TEST(Ring, Example1CalfTorqueIsMinusTheTwistingMoment) {
  RingModel model(design(3));
  const RingSolution s = model.solve(deg_to_rad(70));
  ASSERT_TRUE(s.summary.IsSolutionUsable());
  EXPECT_DOUBLE_EQ(s.calf.tau_r, -s.Mt);
  const double EI33 = model.design().material.E * model.design().h * std::pow(model.design().b, 3) / 12;
  EXPECT_NEAR(s.Mt_norm, s.Mt * model.design().R / EI33, 1e-15);
}

TEST(Ring, SweepMatchesColdSolves) {
  RingModel model(design(2));
  std::vector<double> thetas;
  for (int i = 0; i <= 120; i += 1) thetas.push_back(deg_to_rad(i));
  const auto sweep = model.sweep(thetas);
  ASSERT_EQ(sweep.size(), thetas.size());
  for (int deg : {1, 37, 90, 120}) {
    const RingSolution cold = model.solve(deg_to_rad(deg));
    ASSERT_TRUE(sweep[deg].summary.IsSolutionUsable());
    EXPECT_LT(normalized_diff(sweep[deg], cold, model.design()), 1e-9) << deg;
  }
  int calls = 0;
  const auto part = model.sweep(thetas, [&](int done, int total) {
    EXPECT_EQ(total, 121);
    ++calls;
    return done < 3;
  });
  EXPECT_EQ(part.size(), 3u);
  EXPECT_EQ(calls, 3);
}

// The sweep's predictor (extrapolation through earlier solutions, Broyden
// corrections carried in the Jacobian) changes where Newton starts, never
// where it ends: a flexion cycle with its turn, a motion-like sequence with
// near repeats and uneven steps, on the pin and the bio knee, each angle
// within 1e-9 (normalized) of a cold solve.
TEST(Ring, SweepOverCyclesAndUnevenStepsMatchesColdSolves) {
  for (const bool bio : {false, true}) {
    RingDesign d = design(10);
    if (bio) d.knee = KneeJoint::Bio;
    const RingModel model(d);
    std::vector<double> deg;
    for (int i = 0; i <= 120; i += 2) deg.push_back(i);
    for (int i = 118; i >= 0; i -= 2) deg.push_back(i);
    for (double t : {30.0, 30.0, 30.001, 31.5, 31.0, 45.0, 44.0, 10.0}) deg.push_back(t);
    std::vector<double> thetas;
    for (double t : deg) thetas.push_back(deg_to_rad(t));
    const auto sweep = model.sweep(thetas);
    ASSERT_EQ(sweep.size(), thetas.size()) << sweep.back().summary.BriefReport();
    for (size_t i : {size_t{7}, size_t{60}, size_t{61}, size_t{90}, size_t{121}, size_t{122}, size_t{123}, size_t{124},
                     size_t{126}, size_t{127}, size_t{128}}) {
      const RingSolution cold = model.solve(thetas[i]);
      ASSERT_TRUE(sweep[i].summary.IsSolutionUsable()) << i;
      EXPECT_LT(normalized_diff(sweep[i], cold, d), 1e-9) << (bio ? "bio " : "pin ") << deg[i] << " deg, #" << i;
    }
  }
}

TEST(Ring, ShapeHasStationsFramesAndLoads) {
  RingModel model(design(2));
  const RingSolution s = model.solve(pi / 4);
  ASSERT_GE(s.shape.size(), 65u);
  EXPECT_NEAR(s.shape.back().s, pi * model.design().R, 1e-15);
  EXPECT_LT(s.shape.front().position.norm(), 1e-15);
  EXPECT_LT((s.shape.back().position - Vector3d(2 * model.design().R + s.Xe, s.Ye, s.Ze)).norm(), 1e-12);
  EXPECT_LT((s.shape.back().force - s.force_L).norm(), 1e-9 * s.force_L.norm() + 1e-12);
  for (const RodSample& p : s.shape)
    EXPECT_LT((p.frame.transpose() * p.frame - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  // The calf foot frame is R_X(theta) times its undeformed frame.
  Eigen::Matrix3d f0;
  f0 << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Matrix3d target = Eigen::AngleAxisd(pi / 4, Vector3d::UnitX()).toRotationMatrix() * f0;
  EXPECT_LT((s.shape.back().frame - target).cwiseAbs().maxCoeff(), 1e-10);
}

// The stations between shooting nodes (sampled by the integrator from the
// nodes) against a solve with 71 nodes, whose nodes sit on those stations:
// the same centreline, frames and loads to 1e-9 (normalized), both knees.
TEST(Ring, StationsBetweenNodesEqualNodesOfAFinerSolve) {
  for (KneeJoint knee : {KneeJoint::Pin, KneeJoint::Bio}) {
    RingDesign d = design(10);
    d.knee = knee;
    ShootingOptions coarse, fine;
    coarse.tolerance = fine.tolerance = 1e-12;
    fine.nodes = 71;
    const double theta = 100 * pi / 180;
    const RingSolution a = RingModel(d, coarse).solve(theta), b = RingModel(d, fine).solve(theta);
    ASSERT_TRUE(a.summary.IsSolutionUsable() && b.summary.IsSolutionUsable());
    ASSERT_EQ(a.shape.size(), 71u);   // 7 segments x 10 steps
    ASSERT_EQ(b.shape.size(), 281u);  // 70 segments x 4 steps
    const double EI33 = d.material.E * d.h * d.b * d.b * d.b / 12, F = EI33 / (d.R * d.R), M = EI33 / d.R;
    double worst = 0;
    for (size_t j = 0; j < a.shape.size(); ++j) {
      const RodSample &p = a.shape[j], &q = b.shape[4 * j];
      ASSERT_NEAR(p.s, q.s, 1e-12);
      worst = std::max({worst, (p.position - q.position).cwiseAbs().maxCoeff() / d.R,
                        (p.frame - q.frame).cwiseAbs().maxCoeff(), (p.force - q.force).cwiseAbs().maxCoeff() / F,
                        (p.moment - q.moment).cwiseAbs().maxCoeff() / M});
    }
    EXPECT_LT(worst, 1e-9) << "knee " << static_cast<int>(knee);
  }
}

TEST(Ring, NonConvergenceIsReported) {
  ShootingOptions o;
  o.max_iterations = 1;
  o.max_halvings = 0;
  RingModel model(design(2), o);
  const RingSolution s = model.solve(deg_to_rad(90));
  EXPECT_EQ(s.summary.termination, Termination::NoConvergence);
  EXPECT_FALSE(s.summary.IsSolutionUsable());
  EXPECT_NE(s.summary.message.find("residual"), std::string::npos) << s.summary.message;
  EXPECT_TRUE(s.shape.empty());
}

TEST(Ring, BadDesignsAreRejectedWithTheirRange) {
  auto expect_error = [](const RingDesign& d, const std::string& word) {
    try {
      RingModel m(d);
      ADD_FAILURE() << "no throw for " << word;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  RingDesign d;
  d.R = 5e-4;
  expect_error(d, "ring radius R");
  d = {};
  d.b = d.h * 200;
  expect_error(d, "b/h");
  d = {};
  d.b = d.h / 2;
  expect_error(d, "b/h");
  d = {};
  d.material.E = -1;
  expect_error(d, "E");
  ShootingOptions o;
  o.tolerance = 0;
  EXPECT_THROW(RingModel(RingDesign{}, o), InvalidInput);
  RingModel model{RingDesign{}};
  EXPECT_THROW(model.solve(deg_to_rad(151)), InvalidInput);
  EXPECT_THROW(model.solve(std::nan("")), InvalidInput);
}
