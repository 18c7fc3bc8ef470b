// kneering-cli ring as a user runs it: columns, exit codes, --shape-out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') out.push_back(l);
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_ring";
  fs::create_directories(dir);
  fs::remove(dir / name);
  fs::remove(dir / (name + ".tmp"));
  return dir / name;
}

}  // namespace

TEST(CliRing, CsvHasTheDocumentedColumnsAndEveryRowConverged) {
  const auto r = run_cli("ring --theta-deg 0:60:15");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines_of(r.out);
  ASSERT_EQ(rows.size(), 1u + 5u);
  EXPECT_EQ(rows[0],
            "theta_deg,Xe_mm,Ye_mm,Ze_mm,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm,Mt_norm,iterations,residual,converged,"
            "sigma_max_MPa,tau_max_MPa,von_mises_max_MPa");
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto c = cells(rows[i]);
    ASSERT_EQ(c.size(), 17u);
    EXPECT_DOUBLE_EQ(std::stod(c[0]), 15.0 * double(i - 1));
    EXPECT_EQ(c[13], "true");
    EXPECT_LT(std::stod(c[12]), 1e-10) << "residual below the default tolerance";
    // Example 1: the calf foot stays on the X axis, and X is free (F_x = 0).
    EXPECT_NEAR(std::stod(c[2]), 0, 1e-9);
    EXPECT_NEAR(std::stod(c[3]), 0, 1e-9);
    // Peak stresses: none at theta = 0; the von Mises bound is at least each part.
    const double sigma = std::stod(c[14]), tau = std::stod(c[15]), vm = std::stod(c[16]);
    if (i == 1) {
      EXPECT_LT(vm, 1e-6);
    }
    EXPECT_GE(vm, std::max(sigma, std::sqrt(3.0) * tau) * (1 - 1e-9));
  }
}

TEST(CliRing, JsonRowsAndSummary) {
  const auto r = run_cli("ring --theta-deg 30 --format json --material delrin --aspect 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["rows"].size(), 1u);
  EXPECT_EQ(doc["rows"][0]["converged"], true);
  EXPECT_DOUBLE_EQ(doc["rows"][0]["theta_deg"].get<double>(), 30.0);
  EXPECT_EQ(doc["summary"]["material"], "delrin");
  EXPECT_NEAR(doc["summary"]["b_mm"].get<double>(), 3 * 0.635, 1e-12);
}

// The bio knee prescribes the calf foot offsets (9): Y_e, Z_e non-zero.
TEST(CliRing, BioKneeMovesTheFootOffTheAxis) {
  const auto r = run_cli("ring --theta-deg 60 --knee bio --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto row = nlohmann::json::parse(r.out)["rows"][0];
  EXPECT_GT(std::abs(row["Ye_mm"].get<double>()) + std::abs(row["Ze_mm"].get<double>()), 0.1);
}

// With another r_maj the bio knee's offsets (9) follow the h and s_slide that
// `knee --model 3` reports for it: Y_e = h cos t - s sin t, Z_e = h sin t.
TEST(CliRing, KneeGeometryReachesTheOffsets) {
  const auto ring = run_cli("ring --theta-deg 60 --knee bio --r-maj-mm 30 --format json");
  const auto knee = run_cli("knee --model 3 --theta-deg 60 --r-maj-mm 30 --format json");
  ASSERT_EQ(ring.exit_code, 0) << ring.err;
  ASSERT_EQ(knee.exit_code, 0) << knee.err;
  const auto row = nlohmann::json::parse(ring.out)["rows"][0];
  const auto k = nlohmann::json::parse(knee.out)["rows"][0];
  const double t = std::acos(-1.0) / 3, h = k["h_mm"].get<double>(), s = k["s_slide_mm"].get<double>();
  EXPECT_NEAR(row["Ye_mm"].get<double>(), h * std::cos(t) - s * std::sin(t), 1e-8);
  EXPECT_NEAR(row["Ze_mm"].get<double>(), h * std::sin(t), 1e-8);
}

TEST(CliRing, ShapeOutHasOneRowPerStationAndTheta) {
  const fs::path file = scratch("shape.csv");
  const auto r = run_cli("ring --theta-deg 0:40:20 --format json --shape-out " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto rows = lines_of(ss.str());
  ASSERT_GT(rows.size(), 1u);
  EXPECT_EQ(rows[0], "theta_deg,s_mm,x_mm,y_mm,z_mm,ix_x,ix_y,ix_z,iy_x,iy_y,iy_z,iz_x,iz_y,iz_z");
  std::map<double, int> per_theta;
  std::map<double, std::vector<std::string>> last;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto c = cells(rows[i]);
    ASSERT_EQ(c.size(), 14u) << rows[i];
    per_theta[std::stod(c[0])]++;
    last[std::stod(c[0])] = c;
  }
  ASSERT_EQ(per_theta.size(), 3u);
  const int stations = per_theta.begin()->second;
  EXPECT_GE(stations, 65);
  for (const auto& [theta, n] : per_theta) EXPECT_EQ(n, stations) << theta;
  EXPECT_EQ(rows.size() - 1, 3u * static_cast<size_t>(stations));
  // The last station is the calf foot: x = 2R + X_e of the table, in mm.
  const auto doc = nlohmann::json::parse(r.out);
  for (const auto& row : doc["rows"]) {
    const auto& c = last.at(row["theta_deg"].get<double>());
    EXPECT_NEAR(std::stod(c[1]), 3.14159265358979 * 76.2, 1e-6) << "s(L) = pi R";
    EXPECT_NEAR(std::stod(c[2]), 2 * 76.2 + row["Xe_mm"].get<double>(), 1e-8);
    // Frames are orthonormal: |i_x| = 1.
    EXPECT_NEAR(std::hypot(std::stod(c[5]), std::stod(c[6]), std::stod(c[7])), 1, 1e-9);
  }
}

TEST(CliRing, NotConvergedExitsThreeWithThetaAndResidualAndNoFile) {
  const fs::path file = scratch("fail.csv");
  const auto r = run_cli("ring --theta-deg 80 --max-iterations 1 --tolerance 1e-14 --shape-out " + file.string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("theta = 80"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(CliRing, UnwritableShapeOutExitsTwoWithNothingOnStdout) {
  const auto r = run_cli("ring --theta-deg 10 --shape-out /nonexistent-dir/shape.csv");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("/nonexistent-dir/shape.csv"), std::string::npos) << r.err;
}

TEST(CliRing, BadOptionsExitTwoWithEmptyStdoutAndNameTheValue) {
  const std::pair<const char*, const char*> cases[] = {
      {"ring --theta-deg 0:200:10", "200"},
      {"ring --theta-deg nan", "nan"},
      {"ring --aspect 0.5", "0.5"},
      {"ring --material custom", "--youngs-gpa"},
      {"ring --material unobtainium", "unobtainium"},
      {"ring --format xml", "xml"},
      {"ring --nodes 1", "1"},
      {"ring --radius-mm -5", "-5"},
      {"ring --frobnicate", "--frobnicate"},
  };
  for (const auto& [args, needle] : cases) kneering::test::expect_bad_input(args, {needle});
}
