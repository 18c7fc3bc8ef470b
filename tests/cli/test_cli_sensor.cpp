// kneering-cli sensor: round trip through `ring`, CSV series, range handling.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

double ring_xe_mm(double theta_deg) {
  const auto r = run_cli("ring --knee bio --format json --theta-deg " + std::to_string(theta_deg));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["rows"][0]["Xe_mm"].get<double>();
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_sensor";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kFast = " --calibration-deg 0:120:5";

}  // namespace

// theta -> X_e by `ring` (printed with 10 significant digits) -> theta by
// `sensor`: X_e carries ~1e-10 relative rounding, so theta within 1e-5 deg.
TEST(CliSensor, RoundTripThroughTheRingCommand) {
  for (double deg : {25.0, 80.0}) {
    char xe[64];
    std::snprintf(xe, sizeof xe, "%.12g", ring_xe_mm(deg));
    const auto r = run_cli(std::string("sensor --format json --xe-mm ") + xe + kFast);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto row = nlohmann::json::parse(r.out)["rows"][0];
    EXPECT_EQ(row["in_range"], true);
    EXPECT_NEAR(row["theta_deg"].get<double>(), deg, 1e-5);
    EXPECT_TRUE(row["f_n_N"].is_number());
  }
}

TEST(CliSensor, CsvSeriesEchoesTimeAndXe) {
  const double a = ring_xe_mm(10), b = ring_xe_mm(50), c = ring_xe_mm(100);
  const fs::path f = write_file("series.csv", "# recorded\nt_s,xe_mm\n0.0," + std::to_string(a) + "\n0.5," +
                                                  std::to_string(b) + "\n1.0," + std::to_string(c) + "\n");
  const auto r = run_cli("sensor --format json --xe-csv " + f.string() + kFast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["rows"].size(), 3u);
  EXPECT_EQ(doc["columns"][0], "t_s");
  EXPECT_EQ(doc["rows"][1]["t_s"], 0.5);
  EXPECT_NEAR(doc["rows"][2]["theta_deg"].get<double>(), 100, 1e-4);
}

TEST(CliSensor, OutOfRangeIsAnErrorByDefaultAndAFlagOnRequest) {
  const auto bad = run_cli(std::string("sensor --xe-mm 1000") + kFast);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("1000 mm is outside the calibrated range ["), std::string::npos) << bad.err;

  const fs::path f = write_file("mixed.csv", "xe_mm\n1000\n" + std::to_string(ring_xe_mm(30)) + "\n");
  const auto err = run_cli("sensor --xe-csv " + f.string() + kFast);
  EXPECT_EQ(err.exit_code, 2);
  EXPECT_TRUE(err.out.empty());
  EXPECT_NE(err.err.find("line 2"), std::string::npos) << err.err;

  const auto flagged = run_cli("sensor --format json --out-of-range flag --xe-csv " + f.string() + kFast);
  ASSERT_EQ(flagged.exit_code, 0) << flagged.err;
  const auto doc = nlohmann::json::parse(flagged.out);
  EXPECT_EQ(doc["rows"][0]["in_range"], false);
  EXPECT_TRUE(doc["rows"][0]["theta_deg"].is_null());
  EXPECT_EQ(doc["rows"][1]["in_range"], true);
  EXPECT_EQ(doc["summary"]["out_of_range_rows"], 1);
  EXPECT_NE(flagged.err.find("outside the calibrated range"), std::string::npos);
}

TEST(CliSensor, BadInputExitsTwoWithEmptyStdout) {
  const fs::path nocol = write_file("nocol.csv", "time,x\n0,1\n");
  const fs::path badnum = write_file("badnum.csv", "xe_mm\n0.1\nabc\n");
  const std::pair<std::string, std::string> cases[] = {
      {"sensor", "--xe-mm"},
      {"sensor --xe-mm 0.1 --xe-csv " + nocol.string(), "excludes"},
      {"sensor --xe-csv " + nocol.string(), "xe_mm"},
      {"sensor --xe-csv " + badnum.string(), "abc"},
      {"sensor --xe-csv /nonexistent/file.csv", "/nonexistent/file.csv"},
      {"sensor --xe-mm 0.1 --calibration-deg 0:160:1", "160"},
      {"sensor --xe-mm 0.1 --out-of-range maybe", "maybe"},
  };
  for (const auto& [args, needle] : cases) kneering::test::expect_bad_input(args, {needle});
}
