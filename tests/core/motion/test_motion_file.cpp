// The motion reader (docs/MODEL.md §4): well-formed OpenSim and CSV files,
// and every kind of malformed file refused with the name and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "kneering/common/errors.hpp"
#include "kneering/common/units.hpp"
#include "kneering/motion/motion_file.hpp"

namespace kneering {
namespace {

// An OpenSim file with n rows at 100 Hz of knee_angle_r = sign * (10 + i) deg.
std::string mot(int n, int sign = 1, const std::string& extra_header = "inDegrees=yes\n", int n_rows = -1) {
  std::string s = "Coordinates\nversion=1\nnRows=" + std::to_string(n_rows < 0 ? n : n_rows) + "\nnColumns=4\n" +
                  extra_header + "endheader\ntime\thip_flexion_r\tknee_angle_r\tankle_angle_r\n";
  for (int i = 0; i < n; ++i) s += std::to_string(0.01 * i) + "\t5\t" + std::to_string(sign * (10.0 + i)) + "\t-3\n";
  return s;
}

// Expects InvalidInput whose message contains every piece.
void expect_refused(const std::string& text, const std::string& name, const std::vector<std::string>& pieces,
                    const MotionReadOptions& o = {}) {
  try {
    parse_motion(text, name, o);
    FAIL() << "accepted: " << name;
  } catch (const InvalidInput& e) {
    for (const auto& p : pieces)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " lacks " << p;
  }
}

TEST(MotionFile, ReadsOpenSimInDegrees) {
  const Motion m = parse_motion(mot(8), "walk.mot");
  ASSERT_EQ(m.t.size(), 8u);
  EXPECT_EQ(m.coordinate, "knee_angle_r");
  EXPECT_NEAR(m.dt, 0.01, 1e-12);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(m.theta[i], deg_to_rad(10.0 + i), 1e-12);
  EXPECT_EQ(m.line.front(), 8);  // after 6 header lines and the labels
  EXPECT_EQ(m.clamped, 0);
  EXPECT_TRUE(m.warnings.empty());
}

TEST(MotionFile, InDegreesNoIsRadians) {
  std::string s = "version=1\nnRows=4\nnColumns=2\ninDegrees=no\nendheader\ntime knee_angle_l\n";
  for (int i = 0; i < 4; ++i) s += std::to_string(0.5 * i) + "   " + std::to_string(0.1 * (i + 1)) + "\r\n";
  const Motion m = parse_motion(s, "x.sto");
  EXPECT_EQ(m.coordinate, "knee_angle_l");
  EXPECT_NEAR(m.theta[3], 0.4, 1e-12);
}

TEST(MotionFile, CoordinateOptionAndMissingColumnListsColumns) {
  MotionReadOptions o;
  o.coordinate = "hip_flexion_r";
  EXPECT_NEAR(parse_motion(mot(5), "a.mot", o).theta[0], deg_to_rad(5), 1e-12);
  o.coordinate = "knee_flexion";
  expect_refused(mot(5), "a.mot", {"'a.mot'", "knee_flexion", "time, hip_flexion_r, knee_angle_r, ankle_angle_r"}, o);
}

TEST(MotionFile, ReadsCsv) {
  const std::string s = "# synthetic\nt_s,theta_deg\n0,0\n0.1,10\n0.2,20\n0.3,30\n0.4,40\n";
  const Motion m = parse_motion(s, "cycle.csv");
  ASSERT_EQ(m.t.size(), 5u);
  EXPECT_NEAR(m.theta[4], deg_to_rad(40), 1e-12);
  EXPECT_NEAR(m.dt, 0.1, 1e-12);
  EXPECT_EQ(m.line[0], 3);
}

TEST(MotionFile, NegativeFlexionRefusedNamingTheFlagThenAcceptedWithIt) {
  expect_refused(mot(6, -1), "g2354.mot", {"'g2354.mot'", "negative", "--flexion-sign -1"});
  MotionReadOptions o;
  o.flexion_sign = -1;
  EXPECT_NEAR(parse_motion(mot(6, -1), "g2354.mot", o).theta[2], deg_to_rad(12), 1e-12);
  o.flexion_sign = 2;
  expect_refused(mot(6, -1), "g2354.mot", {"1 or -1"}, o);
}

TEST(MotionFile, OutOfRangeClampFlagError) {
  const std::string s = "t_s,theta_deg\n0,-1\n0.1,10\n0.2,151\n0.3,30\n0.4,-0.5\n";
  const Motion c = parse_motion(s, "r.csv");
  EXPECT_EQ(c.clamped, 3);
  EXPECT_EQ(c.theta[0], 0.0);
  EXPECT_NEAR(c.theta[2], deg_to_rad(150), 1e-15);
  EXPECT_TRUE(c.out_of_range[0] && !c.out_of_range[1] && c.out_of_range[2] && c.out_of_range[4]);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("3 of 5"), std::string::npos) << c.warnings[0];
  MotionReadOptions o;
  o.out_of_range = OutOfRange::Flag;
  const Motion f = parse_motion(s, "r.csv", o);
  EXPECT_EQ(f.clamped, 3);
  EXPECT_TRUE(f.warnings.empty());
  o.out_of_range = OutOfRange::Error;
  expect_refused(s, "r.csv", {"'r.csv' line 2", "-1 deg", "[0, 150]"}, o);
}

TEST(MotionFile, MalformedOpenSim) {
  std::string no_end = mot(5);
  no_end.replace(no_end.find("endheader"), 9, "endheadr");
  expect_refused(no_end, "a.mot", {"'a.mot'", "no 'endheader'"});
  expect_refused(mot(5, 1, "inDegrees=yes\n", 6), "a.mot", {"'a.mot' line 12", "5 rows", "nRows=6"});
  std::string bad = mot(5);
  bad.replace(bad.find("\t12.0"), 5, "\t1x.0");
  expect_refused(bad, "a.mot", {"'a.mot' line 10", "'1x.0", "knee_angle_r", "not a finite number"});
  std::string nan = mot(5);
  nan.replace(nan.find("\t12.000000"), 10, "\tnan");
  expect_refused(nan, "a.mot", {"line 10", "not a finite number"});
  std::string short_row = mot(5);
  short_row.replace(short_row.find("\t-3\n"), 4, "\n");  // first row loses a cell
  expect_refused(short_row, "a.mot", {"line 8", "3 cells", "4 columns"});
  std::string cols = mot(5);
  cols.replace(cols.find("nColumns=4"), 10, "nColumns=5");
  expect_refused(cols, "a.mot", {"line 7", "nColumns=5"});
  expect_refused(mot(5, 1, "inDegrees=maybe\n"), "a.mot", {"line 5", "inDegrees", "yes or no"});
  expect_refused(mot(3), "a.mot", {"3 samples", "at least 4"});
  expect_refused(mot(5).replace(mot(5).find("time"), 4, "tiempo"), "a.mot", {"no time column"});
  std::string no_knee = "nRows=4\nendheader\ntime hip\n0 1\n1 1\n2 1\n3 1\n";
  expect_refused(no_knee, "h.mot", {"knee_angle", "--coordinate", "time, hip"});
}

TEST(MotionFile, TimeNotIncreasingOrNotUniform) {
  expect_refused("t_s,theta_deg\n0,1\n0.1,1\n0.1,1\n0.3,1\n", "t.csv", {"'t.csv' line 4", "does not increase"});
  expect_refused("t_s,theta_deg\n0,1\n0.1,1\n0.2,1\n0.35,1\n0.4,1\n", "t.csv",
                 {"'t.csv' line 5", "time step 0.15 s", "uniformly spaced"});
  // Rounded stamps of 60 Hz with 8 decimals: relative jitter ~1e-6 (MODEL.md §4) pass.
  std::string s = "t_s,theta_deg\n";
  for (int i = 0; i < 120; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.8f,%d\n", i / 60.0, 10 + i % 7);
    s += buf;
  }
  const Motion m = parse_motion(s, "60hz.csv");
  EXPECT_NEAR(m.dt, 1 / 60.0, 1e-9);
}

TEST(MotionFile, FormatFromContentForOtherExtensions) {
  EXPECT_EQ(parse_motion(mot(4), "walk.txt").coordinate, "knee_angle_r");
  EXPECT_EQ(parse_motion("t_s,theta_deg\n0,1\n1,2\n2,3\n3,4\n", "walk.dat").t.size(), 4u);
  expect_refused("", "e.csv", {"'e.csv'", "no header"});
}

TEST(MotionFile, FilesystemRefusalsNameThePath) {
  const auto dir = std::filesystem::temp_directory_path() / "kneering_motion_test";
  std::filesystem::create_directories(dir);
  auto refused = [](const std::filesystem::path& p, const std::string& piece) {
    try {
      read_motion(p);
      ADD_FAILURE() << "accepted " << p;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
    }
  };
  refused(dir / "missing.mot", "does not exist");
  refused(dir, "is a directory");
  { std::ofstream(dir / "empty.mot"); }
  refused(dir / "empty.mot", "is empty");
  {
    std::ofstream f(dir / "ok.mot");
    f << mot(6);
  }
  EXPECT_EQ(read_motion(dir / "ok.mot").t.size(), 6u);
  std::filesystem::resize_file(dir / "ok.mot", kMotionMaxBytes + 1);  // sparse
  refused(dir / "ok.mot", "more than the limit");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kneering
