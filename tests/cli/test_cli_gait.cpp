// kneering-cli gait and sensor on a time series (issue 10), as a user runs them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_process.hpp"

using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

const std::string kMotions = std::string(KNEERING_SOURCE_DIR) + "/resources/motions/";

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_gait";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST(CliGait, SeatedCycleColumnsAndSummary) {
  const auto r = run_cli("gait --format json --motion " + kMotions + "seated_flexion.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::vector<std::string> cols = {
      "t_s",       "theta_deg",     "omega_rad_s",  "alpha_rad_s2",      "Xe_mm",
      "Ye_mm",     "Ze_mm",         "f_rr_N",       "f_rtheta_N",        "tau_r_Nm",
      "Mt_Nm",     "sigma_max_MPa", "tau_max_MPa",  "von_mises_max_MPa", "f_n_N",
      "f_theta_N", "tau_a_Nm",      "f_n_noring_N", "f_theta_noring_N",  "tau_a_noring_Nm"};
  EXPECT_EQ(j["columns"].get<std::vector<std::string>>(), cols);
  EXPECT_EQ(j["rows"].size(), 801u);
  // Minimum-jerk strokes of 90 deg in 1.5 s: peak omega 1.875 * pi/2 / 1.5 rad/s.
  EXPECT_NEAR(j["summary"]["omega_max_rad_s"].get<double>(), 1.875 * M_PI / 2 / 1.5, 0.01);
  EXPECT_NEAR(j["summary"]["omega_min_rad_s"].get<double>(), -1.875 * M_PI / 2 / 1.5, 0.01);
  EXPECT_EQ(j["summary"]["clamped_samples"], 0);
  EXPECT_GT(j["summary"]["fatigue_safety_factor"].get<double>(), 0);
  // With minus without is minus the ring's load, row by row (6a'-c').
  for (const auto& row : j["rows"])
    EXPECT_NEAR(row["tau_a_Nm"].get<double>() - row["tau_a_noring_Nm"].get<double>(), -row["tau_r_Nm"].get<double>(),
                1e-9);
}

TEST(CliGait, NegativeFlexionRefusedUntilSignGivenAndClampWarns) {
  const std::string f = kMotions + "walking_gait2354.mot";
  auto r = run_cli("gait --motion " + f);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("--flexion-sign -1"), std::string::npos) << r.err;
  r = run_cli("gait --flexion-sign -1 --format json --motion " + f);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["summary"]["clamped_samples"].get<int>(), 0);
  EXPECT_NE(r.err.find("clamped"), std::string::npos) << r.err;
  r = run_cli("gait --flexion-sign -1 --out-of-range error --motion " + f);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line"), std::string::npos) << r.err;
}

TEST(CliGait, MalformedFileExit2WithLineAndNothingOnStdout) {
  const auto f = write_file("bad.csv", "t_s,theta_deg\n0,1\n0.1,2\n0.2,x\n0.3,4\n");
  const auto r = run_cli("gait --motion " + f.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("line 4"), std::string::npos) << r.err;
  const auto n = run_cli("gait --lowpass-hz 60 --motion " + kMotions + "seated_flexion.csv");
  EXPECT_EQ(n.exit_code, 2);
  EXPECT_NE(n.err.find("Nyquist"), std::string::npos) << n.err;
}

TEST(CliGait, OutDirWritesCsvAndFigures) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_gait" / "out";
  fs::remove_all(dir);
  const auto r = run_cli("gait --motion " + kMotions + "seated_flexion.csv --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"gait.csv", "gait_angle.png", "gait_xe.png", "gait_stress.png", "gait_forces.png", "gait_rainflow.png"})
    EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
}

TEST(CliSensorSeries, TimeColumnGivesRatesAndUncertainty) {
  // X_e of theta = 0 (just above X_e(0) = 0 by noise), 20, 40, 60, 80 deg.
  std::string text = "t_s,xe_mm\n0,0.00002\n";
  for (int i = 1; i < 5; ++i) {
    const auto r = run_cli("ring --knee bio --format json --theta-deg " + std::to_string(20 * i));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    text += std::to_string(0.1 * i) + "," + nlohmann::json::parse(r.out)["rows"][0]["Xe_mm"].dump() + "\n";
  }
  const auto f = write_file("xe_t.csv", text);
  const auto r = run_cli("sensor --format json --calibration-deg 0:120:5 --lowpass-hz 0 --xe-csv " + f.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& rows = j["rows"];
  EXPECT_EQ(rows[0]["at_extension"], true);
  EXPECT_EQ(rows[0]["theta_deg"].get<double>(), 0.0);
  // 20 deg per 0.1 s: omega = 200 deg/s mid-series.
  EXPECT_NEAR(rows[2]["omega_rad_s"].get<double>(), 200 * M_PI / 180, 1e-3);
  EXPECT_GT(rows[0]["theta_uncertainty_deg"].get<double>(), rows[3]["theta_uncertainty_deg"].get<double>());
  EXPECT_NE(r.err.find("at_extension"), std::string::npos) << r.err;
}
