// Readers of CalculiX's .dat and .frd files on hand-made files in ccx 2.20's
// layout, the ccx runner against fake executables (missing, failing), the
// .vtu writer and the per-design cache. No ccx needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "kneering/fea/fea_cache.hpp"
#include "kneering/fea/fea_results.hpp"
#include "kneering/fea/fea_run.hpp"
#include "kneering/fea/fea_vtu.hpp"

using namespace kneering;
using namespace kneering::fea;
namespace fs = std::filesystem;

namespace {
const char* kDat = R"(

 displacements (vx,vy,vz) for set REF and time  0.1000000E+01

       742 -9.887715E-04  0.000000E+00  1.500000E-05

 forces (fx,fy,fz) for set ROT and time  0.1000000E+01

       743  1.349055E-01 -2.529787E-01 -8.555408E-02

 displacements (vx,vy,vz) for set REF and time  0.2000000E+01

       742 -3.287380E-03  0.000000E+00  0.000000E+00
)";

// Two nodes, one step: DISP then STRESS blocks (fixed width: " -1", I10, E12.5).
const char* kFrd =
    "    1C\n"
    "    1PSTEP                         1           1           1          \n"
    "  100CL  101 1.00000E+00           2                     0    1           1\n"
    " -4  DISP        4    1\n"
    " -5  D1          1    2    1    0\n"
    " -1         1 1.00000E-03-2.00000E-03 3.00000E-03\n"
    " -1         2 0.00000E+00 0.00000E+00 5.00000E-04\n"
    " -3\n"
    "    1PSTEP                         2           1           1          \n"
    "  100CL  101 1.00000E+00           2                     0    1           1\n"
    " -4  STRESS      6    1\n"
    " -5  SXX         1    4    1    1\n"
    " -1         1 1.00000E+08 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00\n"
    " -1         2 0.00000E+00 0.00000E+00 0.00000E+00 5.00000E+07 0.00000E+00 0.00000E+00\n"
    " -3\n"
    " 9999\n";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(KNEERING_TEST_OUT) / "fea_results" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct EnvVar {
  std::string name;
  EnvVar(const std::string& n, const std::string& v) : name(n) { ::setenv(n.c_str(), v.c_str(), 1); }
  ~EnvVar() { ::unsetenv(name.c_str()); }
};
}  // namespace

TEST(FeaResults, DatBlocksByQuantitySetAndTime) {
  const std::vector<DatRecord> r = parse_dat(kDat);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].quantity, "displacements");
  EXPECT_EQ(r[0].set, "REF");
  EXPECT_EQ(r[0].node, 742);
  EXPECT_DOUBLE_EQ(dat_value(r, "displacements", "REF", 1.0).x(), -9.887715e-4);
  EXPECT_DOUBLE_EQ(dat_value(r, "displacements", "REF", 1.0).z(), 1.5e-5);
  EXPECT_DOUBLE_EQ(dat_value(r, "forces", "ROT", 1.0).x(), 1.349055e-1);
  EXPECT_DOUBLE_EQ(dat_value(r, "displacements", "REF", 2.0).x(), -3.28738e-3);
  EXPECT_THROW(dat_value(r, "forces", "ROT", 2.0), std::runtime_error);
  EXPECT_THROW(parse_dat(" forces (fx,fy,fz) for set ROT and time  0.1E+01\n  743 1.0 oops\n"), std::runtime_error);
}

TEST(FeaResults, FrdFixedWidthFieldsIncludingTouchingNegatives) {
  const std::vector<FrdStep> s = parse_frd(kFrd, 2);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].time, 1.0);
  EXPECT_DOUBLE_EQ(s[0].displacement[0].y(), -2e-3);  // "1.00000E-03-2.00000E-03": no separating blank
  EXPECT_DOUBLE_EQ(s[0].displacement[1].z(), 5e-4);
  EXPECT_DOUBLE_EQ(s[0].stress[0][0], 1e8);
  EXPECT_DOUBLE_EQ(s[0].stress[1][3], 5e7);
}

TEST(FeaResults, VonMisesOfUniaxialAndPureShear) {
  EXPECT_DOUBLE_EQ(von_mises({-2e8, 0, 0, 0, 0, 0}), 2e8);
  EXPECT_NEAR(von_mises({0, 0, 0, 5e7, 0, 0}), std::sqrt(3.0) * 5e7, 1e-6);
  EXPECT_NEAR(von_mises({1e8, 1e8, 1e8, 0, 0, 0}), 0, 1e-6) << "hydrostatic";
}

TEST(FeaRun, MissingCcxNamesThePackage) {
  EnvVar e("KNEERING_CCX", "/nonexistent/ccx");
  EXPECT_FALSE(find_ccx());
  try {
    run_ccx(scratch("missing"), "job", "*HEADING\n");
    FAIL() << "no exception";
  } catch (const CcxMissing& x) {
    EXPECT_NE(std::string(x.what()).find("calculix-ccx"), std::string::npos) << x.what();
  }
}

TEST(FeaRun, FailingCcxIsNotConvergedAndQuotesItsError) {
  const fs::path dir = scratch("failing");
  const fs::path fake = dir / "fake-ccx";
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\necho ' increment 3 attempt 5'\necho ' *ERROR: increment size smaller than minimum'\n"
         "echo ' best solution and residual are'\nexit 201\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  EnvVar e("KNEERING_CCX", fake.string());
  try {
    run_ccx(dir, "job", "*HEADING\n");
    FAIL() << "no exception";
  } catch (const FeaNotConverged& x) {
    const std::string m = x.what();
    EXPECT_NE(m.find("increment size smaller than minimum"), std::string::npos) << m;
    EXPECT_NE(m.find("exit 201"), std::string::npos) << m;
  }
  EXPECT_TRUE(fs::exists(dir / "job.inp")) << "the deck stays for a look";
}

TEST(FeaVtu, QuadraticHexahedraWithTheFields) {
  const HexMesh m = swept_hex20_mesh(straight_centreline(0.01), 0.002, 0.001, {2, 1, 1});
  FrdStep s;
  s.displacement.assign(m.nodes.size(), Eigen::Vector3d(1e-3, 0, 0));
  s.stress.assign(m.nodes.size(), {1e8, 0, 0, 0, 0, 0});
  const std::string v = vtu_text(m, s);
  EXPECT_NE(v.find("NumberOfPoints=\"" + std::to_string(m.nodes.size()) + "\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(v.find("Name=\"von_mises_MPa\""), std::string::npos);
  EXPECT_NE(v.find("25 25"), std::string::npos) << "VTK_QUADRATIC_HEXAHEDRON";
  EXPECT_NE(v.find("\n20 40"), std::string::npos) << "offsets";
  EXPECT_EQ(v.find("nan"), std::string::npos);
}

TEST(FeaCache, StoredResultIsFoundForItsDesignOnly) {
  const fs::path dir = scratch("cache");
  EnvVar e("XDG_CACHE_HOME", dir.string());
  RingDesign d;
  RingFeaResult f;
  f.mesh = {12, 2, 2};
  f.element = "C3D20R";
  f.nodes = 100;
  f.elements = 48;
  f.angles.push_back({0.5, -1e-3, 0.2, Eigen::Vector3d(1e-9, 2, 3), 3e8});
  store_fea(d, f, {{-1.01e-3, 0.21, 2.9e8}});
  const auto c = find_cached_fea(d);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fea.angles.size(), 1u);
  EXPECT_DOUBLE_EQ(c->fea.angles[0].Mt, 0.2);
  EXPECT_DOUBLE_EQ(c->rod[0].Xe, -1.01e-3);
  EXPECT_EQ(c->file.parent_path(), dir / "kneering" / "fea");
  RingDesign other = d;
  other.h *= 1.01;
  EXPECT_NE(design_key(other), design_key(d));
  EXPECT_FALSE(find_cached_fea(other));
  // A finer mesh of the same design wins.
  f.mesh = {24, 2, 2};
  f.elements = 96;
  f.angles[0].Mt = 0.25;
  store_fea(d, f, {{-1.01e-3, 0.21, 2.9e8}});
  EXPECT_DOUBLE_EQ(find_cached_fea(d)->fea.angles[0].Mt, 0.25);
}

// Runs of one design that differ only in an option that changes the numbers
// (grading, element, increment, stress exclusion) are separate entries.
TEST(FeaCache, RunsDifferingInGradingOrElementDoNotShareAnEntry) {
  const fs::path dir = scratch("cache-options");
  EnvVar e("XDG_CACHE_HOME", dir.string());
  const RingDesign d;
  RingFeaOptions base;
  base.mesh = {12, 2, 2};
  RingFeaOptions uniform = base, full = base, fine_steps = base, excl = base;
  uniform.end_grading = 0;
  full.element = "C3D20";
  fine_steps.increment = 0.05;
  excl.end_exclusion = 2e-3;
  const std::vector<RingFeaOptions> runs{base, uniform, full, fine_steps, excl};
  std::set<std::string> files;
  for (size_t k = 0; k < runs.size(); ++k) {
    RingFeaResult f;
    f.mesh = runs[k].mesh;
    f.element = runs[k].element;
    f.end_grading = runs[k].end_grading;
    f.increment = runs[k].increment;
    f.end_exclusion = runs[k].end_exclusion;
    f.elements = 48;
    f.angles.push_back({0.5, -1e-3, 0.1 * double(k + 1), Eigen::Vector3d::Zero(), 3e8});
    files.insert(store_fea(d, f, {{-1e-3, 0.1, 3e8}}).string());
    EXPECT_EQ(run_key(f), run_key(runs[k]));
  }
  EXPECT_EQ(files.size(), runs.size()) << "one file per run";
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto c = find_cached_fea(d, runs[k]);
    ASSERT_TRUE(c) << run_key(runs[k]);
    EXPECT_DOUBLE_EQ(c->fea.angles[0].Mt, 0.1 * double(k + 1)) << run_key(runs[k]);
    EXPECT_EQ(run_key(c->fea), run_key(runs[k]));
  }
  RingFeaOptions never = base;
  never.end_grading = 0.3;
  EXPECT_FALSE(find_cached_fea(d, never));
  // Shown: C3D20R, same mesh, graded, the smaller increment (fine_steps) over
  // the others; the C3D20 run never while a C3D20R one exists.
  const auto shown = find_cached_fea(d);
  ASSERT_TRUE(shown);
  EXPECT_EQ(run_key(shown->fea), run_key(fine_steps));
  const std::vector<FeaDifference> diff = fea_differences(*shown);
  ASSERT_EQ(diff.size(), 1u);
  EXPECT_NEAR(diff[0].Mt, (0.4 - 0.1) / 0.1, 1e-12);
  EXPECT_NEAR(diff[0].Xe, 0, 1e-12);
}

TEST(FeaCache, TorsionConstantIsPartOfTheDesignKey) {
  RingDesign d, polar;
  polar.torsion = Torsion::Polar;
  EXPECT_NE(design_key(d), design_key(polar)) << "the rod's numbers (and so the differences) change with it";
}
