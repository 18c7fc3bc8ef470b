// The shooting's integrations in lanes (docs/SOLVER.md "Integrations in
// lanes"): the AVX-512 passes (eight segments or finite-difference columns
// at a time), the AVX2 passes (four) and the baseline passes (two, a lone
// one in doubles) give the same numbers bit for bit. The groups fall differently for each node count, so
// a segment integrated in a lane on one path is integrated alone in doubles,
// or in another lane, on the other: equality here is the lanes' claim that
// each lane computes what the double code computes, operation for operation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "kneering/common/units.hpp"
#include "kneering/design/assessment.hpp"
#include "kneering/rod/rod_problem.hpp"
#include "kneering/rod/simd.hpp"
#include "rod/general_problem.hpp"

using namespace kneering;
using Eigen::Vector3d;

namespace {

using kneering::rod_tests::general_problem;

struct Outcome {
  RodSolution solution;
  ShootingSystem system;
};

// The solve with its tangent in Z and 100 stations, and C, DC at a point off the solution.
Outcome run(const ShootingOptions& o, SimdPath cap) {
  cap_simd_path(cap);
  const double dz = 1e-4;
  const RodProblem p = general_problem(0.15), minus = general_problem(0.15 - dz), plus = general_problem(0.15 + dz);
  RodSolveRequest req;
  req.min_stations = 100;
  req.tangent = RodTangentRequest{&minus, &plus, dz, nullptr};
  Outcome r;
  r.solution = solve_rod(p, o, req);
  if (r.solution.summary.IsSolutionUsable()) {
    const Eigen::VectorXd off = r.solution.unknowns + 1e-3 * Eigen::VectorXd::Ones(r.solution.unknowns.size());
    r.system = shooting_system(p, o, Formulation::Quaternion, off);
  }
  cap_simd_path(SimdPath::Avx512);
  return r;
}

void expect_identical(const Outcome& a, const Outcome& b, const std::string& what) {
  ASSERT_TRUE(a.solution.summary.IsSolutionUsable()) << what << ": " << a.solution.summary.message;
  ASSERT_TRUE(b.solution.summary.IsSolutionUsable()) << what << ": " << b.solution.summary.message;
  EXPECT_EQ(a.solution.summary.iterations, b.solution.summary.iterations) << what;
  EXPECT_TRUE(a.solution.unknowns == b.solution.unknowns) << what;
  ASSERT_TRUE(a.solution.tangent.converged) << what << ": " << a.solution.tangent.message;
  EXPECT_TRUE(a.solution.tangent.unknowns == b.solution.tangent.unknowns) << what;
  EXPECT_EQ(a.solution.tangent.products, b.solution.tangent.products) << what;
  ASSERT_EQ(a.solution.shape.size(), b.solution.shape.size()) << what;
  for (size_t k = 0; k < a.solution.shape.size(); ++k) {
    const RodStation &x = a.solution.shape[k], &y = b.solution.shape[k];
    EXPECT_EQ(x.s, y.s) << what << ", station " << k;
    EXPECT_TRUE(x.position == y.position && x.frame == y.frame && x.force == y.force && x.moment == y.moment &&
                x.curvature == y.curvature)
        << what << ", station " << k;
  }
  EXPECT_TRUE(a.system.C == b.system.C) << what;
  EXPECT_TRUE(a.system.DC == b.system.DC) << what;
}

TEST(Lanes, AllPathsAgreeBitForBit) {
  RecordProperty("simd", simd_path_name(simd_path()));  // the paths above it run as the best one below
  for (const Integrator integrator : {Integrator::Extrapolation8, Integrator::RK4})
    for (const JacobianKind jacobian : {JacobianKind::FiniteDifference, JacobianKind::Variational})
      for (const int nodes : {2, 3, 4, 5, 6, 8, 9, 13}) {
        ShootingOptions o;
        o.nodes = nodes;
        o.integrator = integrator;
        o.jacobian = jacobian;
        o.steps_per_segment = integrator == Integrator::RK4 ? 12 : 4;
        const std::string what = std::string(integrator == Integrator::RK4 ? "rk4" : "extrapolation8") +
                                 (jacobian == JacobianKind::Variational ? ", variational" : ", fd") + ", " +
                                 std::to_string(nodes) + " nodes";
        const Outcome base = run(o, SimdPath::Baseline);
        expect_identical(run(o, SimdPath::Avx2), base, what + ", avx2");
        expect_identical(run(o, SimdPath::Avx512), base, what + ", avx512");
      }
}

// The design review of the Table 4 ring on the bio knee (the ring's solves
// with their tangents, the stations' stresses, the knee's forces) on both
// paths: every row the same.
TEST(Lanes, ADesignReviewIsTheSameOnAllPaths) {
  RingDesign d;  // Table 4: steel, R 76.2 mm, b 6.35 mm, h 0.635 mm
  d.knee = KneeJoint::Bio;
  AssessOptions o;
  for (int deg = 0; deg <= 120; deg += 5) o.thetas.push_back(deg_to_rad(deg));
  cap_simd_path(SimdPath::Baseline);
  const DesignAssessment base = assess_design(d, o);
  ASSERT_TRUE(base.solved());
  for (const SimdPath cap : {SimdPath::Avx2, SimdPath::Avx512}) {
    cap_simd_path(cap);
    const DesignAssessment wide = assess_design(d, o);
    ASSERT_TRUE(wide.solved());
    ASSERT_EQ(base.rows.size(), wide.rows.size());
    for (size_t i = 0; i < base.rows.size(); ++i) {
      const AssessRow &a = base.rows[i], &b = wide.rows[i];
      EXPECT_TRUE(a.Xe == b.Xe && a.dXe_dtheta == b.dXe_dtheta && a.sigma_max == b.sigma_max &&
                  a.tau_max == b.tau_max && a.von_mises_max == b.von_mises_max && a.d_tau_a == b.d_tau_a &&
                  a.d_f_n == b.d_f_n && a.d_f_theta == b.d_f_theta)
          << rad_to_deg(a.theta) << " deg, " << simd_path_name(cap);
    }
    EXPECT_EQ(base.yield_safety_factor, wide.yield_safety_factor);
    EXPECT_EQ(base.verdict, wide.verdict);
  }
  cap_simd_path(SimdPath::Avx512);
}

// The switch itself: a cap lowers the path, and the top cap gives the
// processor's choice back.
TEST(Lanes, ThePathCanBeCapped) {
  const SimdPath native = simd_path();
  cap_simd_path(SimdPath::Baseline);
  EXPECT_EQ(simd_path(), SimdPath::Baseline);
  cap_simd_path(SimdPath::Avx2);
  EXPECT_EQ(simd_path(), std::min(native, SimdPath::Avx2));
  cap_simd_path(SimdPath::Avx512);
  EXPECT_EQ(simd_path(), native);
  EXPECT_STREQ(simd_path_name(SimdPath::Avx2), "avx2");
}

}  // namespace
