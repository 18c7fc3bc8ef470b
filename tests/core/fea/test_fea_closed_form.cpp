// CalculiX's rigid-body rotation convention and the deck, checked on straight
// strips with closed-form answers (MODEL.md §9: "check its rotation convention
// for a rigid body's rotational node on a case with a known answer"). Runs
// ccx; skipped when it is not installed (scripts/install-deps.sh installs it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "kneering/fea/fea_deck.hpp"
#include "kneering/fea/fea_results.hpp"
#include "kneering/fea/fea_run.hpp"
#include "kneering/rod/section.hpp"

using namespace kneering;
using namespace kneering::fea;
namespace fs = std::filesystem;

namespace {

constexpr double kL = 0.1, kB = 0.005, kH = 0.001, kE = 200e9, kNu = 0.25;

struct EndResult {
  Eigen::Vector3d ref_u, rot_rf;
  std::vector<FrdStep> frd;
};

// The strip along X, clamped at x = 0, its end face rigid and moved by `motion`.
EndResult solve_strip(const EndMotion& motion, const MeshSize& size, const std::string& job, double length = kL,
                      double increment = 0.1) {
  const HexMesh mesh = swept_hex20_mesh(straight_centreline(length), kB, kH, size);
  DeckSpec spec;
  spec.E = kE;
  spec.nu = kNu;
  spec.ref_point = Eigen::Vector3d(length, 0, 0);
  spec.steps = {motion};
  spec.increment = increment;
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "fea_closed_form";
  const CcxOutput out = run_ccx(dir, job, write_deck(mesh, spec));
  const std::vector<DatRecord> dat = parse_dat(out.dat);
  return {dat_value(dat, "displacements", "REF", 1.0), dat_value(dat, "forces", "ROT", 1.0),
          parse_frd(out.frd, int(mesh.nodes.size()))};
}

#define SKIP_WITHOUT_CCX() \
  if (!find_ccx()) GTEST_SKIP() << "ccx not installed (Debian calculix-ccx)"

}  // namespace

// End rotation phi about +Y, end otherwise free: a pure end moment bends the
// strip (in its plane: the width b lies along Z) into a circular arc of
// radius L/phi. Closed forms (Euler-Bernoulli, inextensible centreline):
//   M_y = E I phi / L, I = h b^3 / 12;
//   tip u_x = L sin(phi)/phi - L, u_z = -L (1 - cos phi)/phi.
// A large phi (1 rad) tells the rotation vector apart from sin or tan
// conventions; the sign of u_z checks the right-hand rule about +Y.
TEST(FeaClosedForm, CantileverUnderEndRotationFollowsTheArc) {
  SKIP_WITHOUT_CCX();
  const double phi = 1.0;
  EndMotion m;
  m.rotation = Eigen::Vector3d(0, phi, 0);
  const EndResult r = solve_strip(m, {20, 2, 2}, "cantilever");
  const double I = kH * kB * kB * kB / 12;
  // The measured errors, for docs/FEA.md (the assertions below bound them).
  std::printf("cantilever 20x2x2: M_y %+.3f %%, u_z %+.4f %%, u_x %+.2e L\n",
              100 * (r.rot_rf.y() / (kE * I * phi / kL) - 1),
              100 * (r.ref_u.z() / (-kL * (1 - std::cos(phi)) / phi) - 1),
              (r.ref_u.x() - (kL * std::sin(phi) / phi - kL)) / kL);
  EXPECT_NEAR(r.rot_rf.y(), kE * I * phi / kL, 0.005 * kE * I * phi / kL);
  EXPECT_NEAR(r.ref_u.z(), -kL * (1 - std::cos(phi)) / phi, 0.002 * kL);
  EXPECT_NEAR(r.ref_u.x(), kL * std::sin(phi) / phi - kL, 0.002 * kL);
  EXPECT_NEAR(r.ref_u.y(), 0, 1e-9);
  EXPECT_NEAR(r.rot_rf.x(), 0, 1e-6 * r.rot_rf.y());
  EXPECT_NEAR(r.rot_rf.z(), 0, 1e-6 * r.rot_rf.y());
}

// The same rotation about -Y mirrors the answer (u_z flips, u_x stays).
TEST(FeaClosedForm, OppositeRotationMirrorsTheTip) {
  SKIP_WITHOUT_CCX();
  EndMotion plus, minus;
  plus.rotation = Eigen::Vector3d(0, 0.5, 0);
  minus.rotation = Eigen::Vector3d(0, -0.5, 0);
  const EndResult a = solve_strip(plus, {12, 2, 2}, "mirror_plus");
  const EndResult b = solve_strip(minus, {12, 2, 2}, "mirror_minus");
  EXPECT_LT(a.ref_u.z(), 0) << "+Y rotation moves the tip of an X strip toward -Z";
  std::printf("mirror: u_z %+.2e, u_x %+.2e, M_y %+.2e (relative)\n", (b.ref_u.z() + a.ref_u.z()) / a.ref_u.z(),
              (b.ref_u.x() - a.ref_u.x()) / a.ref_u.x(), (b.rot_rf.y() + a.rot_rf.y()) / a.rot_rf.y());
  EXPECT_NEAR(b.ref_u.z(), -a.ref_u.z(), 1e-6 * std::abs(a.ref_u.z()));
  EXPECT_NEAR(b.ref_u.x(), a.ref_u.x(), 1e-6 * std::abs(a.ref_u.x()));
  EXPECT_NEAR(b.rot_rf.y(), -a.rot_rf.y(), 1e-6 * std::abs(a.rot_rf.y()));
}

// End rotation phi about the strip's own axis X, the end's Y and Z held, X
// free: Saint-Venant torsion, T = G J phi / L with J of the rectangle (the
// project's series, section.hpp). A small twist keeps the Wagner (trapezoidal)
// term E h b^5 phi^3 / (360 L^3) below 1e-4 of T. The clamped and rigid ends
// restrain warping, which stiffens a strip by an end effect: T L = GJ phi + c/L.
// Two lengths (L, 2L, same element size) remove it: GJ phi = 2 (TL)_2L - (TL)_L.
TEST(FeaClosedForm, TwistedStripCarriesTheSaintVenantTorque) {
  SKIP_WITHOUT_CCX();
  const double phi = 0.1;
  EndMotion m;
  m.rotation = Eigen::Vector3d(phi, 0, 0);
  m.ref_displacement = {std::nullopt, 0.0, 0.0};
  const EndResult shorter = solve_strip(m, {20, 4, 2}, "torsion_L", kL, 0.5);
  const EndResult longer = solve_strip(m, {40, 4, 2}, "torsion_2L", 2 * kL, 0.5);
  const double G = kE / (2 * (1 + kNu));
  const double GJphi = G * saint_venant_torsion_constant(kB, kH) * phi;
  const double TL1 = shorter.rot_rf.x() * kL, TL2 = longer.rot_rf.x() * 2 * kL;
  std::printf("torsion: L %+.2f %%, 2L %+.2f %%, extrapolated %+.3f %%\n", 100 * (TL1 / GJphi - 1),
              100 * (TL2 / GJphi - 1), 100 * ((2 * TL2 - TL1) / GJphi - 1));
  EXPECT_GT(shorter.rot_rf.x(), 0) << "a positive rotation vector about X needs a positive torque";
  EXPECT_GT(TL1, TL2) << "restrained warping stiffens the shorter strip more";
  EXPECT_GT(TL2, GJphi) << "restrained warping can only stiffen";
  EXPECT_NEAR(2 * TL2 - TL1, GJphi, 0.003 * GJphi);
  // End effect halves when the length doubles (c / L): within 10 %.
  EXPECT_NEAR((TL1 - GJphi) / (TL2 - GJphi), 2.0, 0.2);
  // Torsion shortens the strip only to second order (the Wagner effect).
  EXPECT_LT(std::abs(shorter.ref_u.x()), 1e-3 * kL);
}
