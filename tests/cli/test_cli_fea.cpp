// kneering-cli fea as a user runs it: the paper's ring at 60 deg against the
// rod (within the differences docs/FEA.md measures), --out files, the cache
// that assess reads, and the exit codes (bad input 2, no ccx 4, ccx failing 3).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::run_process;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(KNEERING_TEST_OUT) / "cli_fea" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// kneering-cli with a private cache directory (and optionally a ccx).
kneering::test::ProcessResult cli(const std::string& args, const fs::path& cache, const std::string& env = "") {
  return run_process("XDG_CACHE_HOME='" + cache.string() + "' " + env + " " + KNEERING_CLI + " " + args);
}

bool have_ccx() { return run_process("command -v ccx").exit_code == 0; }

}  // namespace

// Mesh 24x2x2 (coarse, seconds): docs/FEA.md measures (fea - rod)/|rod| at
// 60 deg as -1.4 % in X_e (the solid's foot slides farther) and +0.8 % in M_t
// on converged meshes; the coarse mesh adds under 0.2 %.
TEST(CliFea, PaperRingAt60DegreesAgreesWithTheRod) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not installed (Debian calculix-ccx)";
  const fs::path dir = scratch("paper60");
  const auto r = cli("fea --theta-deg 60 --mesh 24x2x2 --format json --out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  const auto& row = j["rows"][0];
  EXPECT_DOUBLE_EQ(row["theta_deg"].get<double>(), 60.0);
  EXPECT_LT(row["fea_Xe_mm"].get<double>(), 0) << "the calf foot slides toward the thigh foot";
  EXPECT_GT(row["fea_Mt_Nm"].get<double>(), 0) << "M_t holds the flexion (MODEL.md §5)";
  EXPECT_NEAR(row["Xe_rel_diff"].get<double>(), -0.014, 0.004);
  EXPECT_NEAR(row["Mt_rel_diff"].get<double>(), 0.008, 0.003);
  // Interior von Mises: the solid's nodal stresses against the rod's bound
  // sqrt(sigma^2 + 3 tau^2) (MODEL.md §8): measured +2.6 % on this mesh.
  EXPECT_LT(std::abs(row["vm_interior_rel_diff"].get<double>()), 0.06);
  // The relative differences are what the columns say.
  EXPECT_NEAR(
      row["Xe_rel_diff"].get<double>(),
      (row["fea_Xe_mm"].get<double>() - row["rod_Xe_mm"].get<double>()) / std::abs(row["rod_Xe_mm"].get<double>()),
      1e-9);
  for (const char* f : {"ring.inp", "ring.frd", "ring.dat", "ring_theta60.vtu"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_EQ(j["summary"]["mesh"], "24x2x2");

  // assess of the same design now shows the 3D check from the cache; another design does not.
  const auto a = cli("assess --theta-deg 0:60:30 --format json", dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto s = nlohmann::json::parse(a.out)["summary"];
  ASSERT_TRUE(s.contains("fea_Mt_rel_diff")) << a.out;
  EXPECT_NEAR(s["fea_Mt_rel_diff"][0].get<double>(), row["Mt_rel_diff"].get<double>(), 1e-12);
  EXPECT_EQ(s["fea_mesh"], "24x2x2");
  EXPECT_EQ(s["fea_element"], "C3D20R");
  EXPECT_DOUBLE_EQ(s["fea_grading"].get<double>(), 0.8) << "the default grading (docs/FEA.md)";
  const auto other = cli("assess --theta-deg 0:60:30 --format json --h-mm 0.7", dir);
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_FALSE(nlohmann::json::parse(other.out)["summary"].contains("fea_Mt_rel_diff"));
}

TEST(CliFea, BadInputIsExit2) {
  kneering::test::expect_bad_input("fea --mesh 1x2x2", {"--mesh", "1x2x2", "[2, 2000]"});
  kneering::test::expect_bad_input("fea --mesh 24x2", {"--mesh", "NSxNWxNT"});
  kneering::test::expect_bad_input("fea --theta-deg 200", {"--theta-deg", "200"});
  kneering::test::expect_bad_input("fea --increment 0", {"--increment", "(0, 1]"});
  kneering::test::expect_bad_input("fea --self-weight", {"self-weight"});
}

TEST(CliFea, MissingCcxIsExit4NamingThePackage) {
  const fs::path dir = scratch("missing");
  const auto r = cli("fea --theta-deg 30 --mesh 4x1x1", dir, "KNEERING_CCX=/nonexistent/ccx");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("calculix-ccx"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliFea, FailingCcxIsExit3WithWhatCcxSaid) {
  const fs::path dir = scratch("failing");
  const fs::path fake = dir / "fake-ccx";
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\necho ' *ERROR: too many cutbacks'\necho ' best residual 3.2e-2'\nexit 201\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  const auto r = cli("fea --theta-deg 30 --mesh 4x1x1", dir, "KNEERING_CCX='" + fake.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("too many cutbacks"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}
