// kneering-cli knee and dynamics, run as a user would (docs/CLI.md): output
// checked against closed forms, every validation path: exit 2, nothing on
// stdout, a message naming the value.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

namespace kneering {
namespace {

using nlohmann::json;
using test::expect_bad_input;
using test::run_cli;
constexpr double kPi = std::numbers::pi;

json run_json(const std::string& args) {
  const test::ProcessResult r = run_cli(args + " --format json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// ---- knee ------------------------------------------------------------------

TEST(CliKnee, CsvHasTheDocumentedColumnsAndMean) {
  const test::ProcessResult r = run_cli("knee --model 3 --theta-deg 0:120:5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_GE(lines.size(), 27u);
  EXPECT_EQ(lines[0], "theta_deg,contact_mm,s_roll_mm,s_slide_mm,h_mm,rho_mm,v_roll_mm_s,v_slide_mm_s,ratio");
  EXPECT_EQ(lines[1].rfind("0,27,0,0,0,", 0), 0u) << lines[1];  // theta 0: contact at x0, nothing moved
  EXPECT_EQ(lines[25].rfind("120,", 0), 0u) << lines[25];
  EXPECT_EQ(lines[26].rfind("# mean_ratio=", 0), 0u) << lines[26];
  const double mean = std::stod(lines[26].substr(13));
  EXPECT_NEAR(mean, 1.68, 0.1);  // Section II.B c: "average value of 1.68"
}

TEST(CliKnee, Model3RowsAgreeWithTheClosedForms) {
  const json doc = run_json("knee --model 3 --theta-deg 0:150:30");
  ASSERT_EQ(doc["rows"].size(), 6u);
  const double a = 25.3, b = 21.1, w = 1.57, e = std::sqrt(1 - b * b / (a * a));
  for (const json& row : doc["rows"]) {
    const double t = row["theta_deg"].get<double>() * kPi / 180;
    // contact = x0 - s_roll + s_slide; v = omega * (rho, ds_slide/dtheta); (7), (8) in mm.
    EXPECT_NEAR(row["contact_mm"].get<double>(), 27 - row["s_roll_mm"].get<double>() + row["s_slide_mm"].get<double>(),
                1e-8);
    EXPECT_NEAR(row["s_slide_mm"].get<double>(),
                a * (0.113 * std::pow(t, 4) - 0.358 * std::pow(t, 3) + 0.098 * t * t + 0.876 * t), 1e-8);
    EXPECT_NEAR(row["h_mm"].get<double>(), a * (-0.107 * std::pow(t, 3) + 0.493 * t * t + 0.146 * t), 1e-8);
    EXPECT_NEAR(row["v_roll_mm_s"].get<double>(), w * row["rho_mm"].get<double>(), 1e-7);
    EXPECT_NEAR(row["ratio"].get<double>(), row["v_roll_mm_s"].get<double>() / row["v_slide_mm_s"].get<double>(), 1e-8);
    if (std::abs(t - kPi / 2) < 1e-12) {
      EXPECT_NEAR(row["s_roll_mm"].get<double>(), a * std::comp_ellint_2(e), 1e-7);  // quarter perimeter
      EXPECT_NEAR(row["rho_mm"].get<double>(), b * b / a, 1e-8);                     // end of the major axis
    }
  }
  EXPECT_EQ(doc["summary"]["model"], "3");
  EXPECT_EQ(doc["summary"]["mean_ratio_from_deg"], 0.0);
  EXPECT_EQ(doc["summary"]["mean_ratio_to_deg"], 150.0);
}

TEST(CliKnee, Model1RatioIsOnePointSevenAndKinksAtThetaT) {
  const json doc = run_json("knee --model 1 --theta-deg 0:60:10 --theta-t-deg 30");
  const auto& rows = doc["rows"];
  ASSERT_EQ(rows.size(), 7u);
  for (const json& row : rows) EXPECT_NEAR(row["ratio"].get<double>(), 1.7, 1e-12);
  EXPECT_EQ(doc["summary"]["mean_ratio"], 1.7);
  // Contact steps per 10 deg: -(1 - 1/1.7) r (pi/18) with r2 = 32 mm below 30 deg, r1 = 21 mm above.
  const double k = (1 - 1 / 1.7) * kPi / 18;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double step = rows[i]["contact_mm"].get<double>() - rows[i - 1]["contact_mm"].get<double>();
    EXPECT_NEAR(step, -k * (i <= 3 ? 32 : 21), 1e-8) << i;
  }
}

TEST(CliKnee, Model2RatioIsInfiniteInCsvAndNullInJson) {
  const test::ProcessResult r = run_cli("knee --model 2 --theta-deg 10:20:10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_GE(lines.size(), 4u);
  EXPECT_EQ(lines[1].substr(lines[1].rfind(',') + 1), "inf");
  EXPECT_EQ(lines[3], "# mean_ratio=inf");
  const json doc = run_json("knee --model 2 --theta-deg 10:20:10");
  EXPECT_TRUE(doc["rows"][0]["ratio"].is_null());
  EXPECT_EQ(doc["rows"][0]["s_slide_mm"], 0.0);
  EXPECT_TRUE(doc["summary"]["mean_ratio"].is_null());
}

TEST(CliKnee, SingleAngleAndOmega) {
  const json doc = run_json("knee --theta-deg 45 --omega-rad-s 3.14");
  ASSERT_EQ(doc["rows"].size(), 1u);
  const json& row = doc["rows"][0];
  EXPECT_NEAR(row["v_roll_mm_s"].get<double>(), 3.14 * row["rho_mm"].get<double>(), 1e-7);
  EXPECT_NEAR(doc["summary"]["mean_ratio"].get<double>(), row["ratio"].get<double>(), 1e-9);
}

// The geometry flags, tested at the circular limit of each model: a circle of
// radius r rolling without slip rolls an arc r theta, its centre rises
// r (1 - cos theta) (the Models 1 and 2 h), and the curvature radius is r.
TEST(CliKnee, GeometryFlagsAtTheCircularLimit) {
  const double r = 22, x0 = 10;
  const json m2 = run_json("knee --model 2 --r-maj-mm 22 --r-min-mm 22 --x0-mm 10 --theta-deg 0:150:15");
  ASSERT_EQ(m2["rows"].size(), 11u);
  for (const json& row : m2["rows"]) {
    const double t = row["theta_deg"].get<double>() * kPi / 180;
    EXPECT_NEAR(row["s_roll_mm"].get<double>(), r * t, 1e-8) << t;
    EXPECT_NEAR(row["rho_mm"].get<double>(), r, 1e-9) << t;
    EXPECT_NEAR(row["h_mm"].get<double>(), r * (1 - std::cos(t)), 1e-8) << t;
    EXPECT_NEAR(row["contact_mm"].get<double>(), x0 - r * t, 1e-8) << t;  // pure rolling: no slide
  }
  // Model 1 with r1 = r2: one circle, so no kink at theta_t.
  const json m1 = run_json("knee --model 1 --r1-mm 25 --r2-mm 25 --theta-deg 0:120:10");
  for (const json& row : m1["rows"]) {
    const double t = row["theta_deg"].get<double>() * kPi / 180;
    EXPECT_NEAR(row["s_roll_mm"].get<double>(), 25 * t, 1e-8) << t;
    EXPECT_NEAR(row["h_mm"].get<double>(), 25 * (1 - std::cos(t)), 1e-8) << t;
  }
}

// Model 3's fits (7), (8) scale with r_maj: the bio joint's r - r0 in
// `dynamics` is the h that `knee` reports for the same --r-maj-mm.
TEST(CliKnee, GeometryReachesTheDynamics) {
  const json k = run_json("knee --model 3 --r-maj-mm 30 --theta-deg 0:90:30");
  const json d = run_json("dynamics --knee bio --r-maj-mm 30 --theta-deg 0:90:30");
  ASSERT_EQ(k["rows"].size(), d["rows"].size());
  for (size_t i = 0; i < k["rows"].size(); ++i)
    EXPECT_NEAR(1e3 * (d["rows"][i]["r_m"].get<double>() - 0.2453), k["rows"][i]["h_mm"].get<double>(), 1e-8) << i;
  EXPECT_NEAR(k["rows"][3]["h_mm"].get<double>() / 30,
              run_json("knee --model 3 --theta-deg 90")["rows"][0]["h_mm"].get<double>() / 25.3, 1e-12);
}

TEST(CliKnee, BadInput) {
  expect_bad_input("knee --model 1 --r1-mm 0.5", {"--r1-mm", "0.5", "[1, 100] mm"});
  expect_bad_input("knee --model 1 --r2-mm 500", {"--r2-mm", "500", "[1, 100] mm"});
  expect_bad_input("knee --r-maj-mm 20 --r-min-mm 25", {"--r-min-mm", "25", "[1, 20] mm"});
  expect_bad_input("knee --x0-mm -1", {"--x0-mm", "-1", "[0, 100] mm"});
  expect_bad_input("knee --r-maj-mm nan", {"--r-maj-mm", "nan"});
  expect_bad_input("ring --knee bio --r-maj-mm 200", {"--r-maj-mm", "200", "[1, 100] mm"});
  expect_bad_input("knee --theta-deg 0:200:5", {"--theta-deg", "200", "[0, 150]"});
  expect_bad_input("knee --theta-deg -5", {"--theta-deg", "-5", "[0, 150]"});
  expect_bad_input("knee --theta-deg nan", {"--theta-deg", "nan"});
  expect_bad_input("knee --theta-deg inf", {"--theta-deg", "inf"});
  expect_bad_input("knee --theta-deg 0:120", {"--theta-deg", "0:120", "A:B:STEP"});
  expect_bad_input("knee --theta-deg 0:1:2:3", {"--theta-deg", "0:1:2:3"});
  expect_bad_input("knee --theta-deg 10:0:5", {"--theta-deg", "B = 0", "A = 10"});
  expect_bad_input("knee --theta-deg 0:10:0", {"--theta-deg", "STEP = 0"});
  expect_bad_input("knee --theta-deg abc", {"--theta-deg", "abc"});
  expect_bad_input("knee --model 4", {"--model", "4"});
  expect_bad_input("knee --model pin", {"--model", "pin"});
  expect_bad_input("knee --model 1 --theta-t-deg 160", {"--theta-t-deg", "160", "[0, 150]"});
  expect_bad_input("knee --model 1 --theta-t-deg nan", {"--theta-t-deg", "nan"});
  expect_bad_input("knee --model 3 --theta-t-deg 30", {"--theta-t-deg", "--model 1"});
  expect_bad_input("knee --omega-rad-s 1000", {"--omega-rad-s", "1000", "[-100, 100]"});
  expect_bad_input("knee --omega-rad-s nan", {"--omega-rad-s", "nan"});
  expect_bad_input("knee --omega-rad-s fast", {"--omega-rad-s", "fast"});
  expect_bad_input("knee --format xml", {"--format", "xml"});
  expect_bad_input("knee --bogus 1", {"--bogus"});
  expect_bad_input("knee --knee bio", {"--knee"});
}

// ---- dynamics ----------------------------------------------------------------

TEST(CliDynamics, PinIsStaticBalancePlusCentripetal) {
  const test::ProcessResult r = run_cli("dynamics --theta-deg 0:90:30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_of(r.out)[0], "theta_deg,r_m,rdot_m_s,rddot_m_s2,f_n_N,f_theta_N,tau_a_Nm");
  const json doc = run_json("dynamics --theta-deg 0:90:30 --knee pin");
  const double m = 3.62, g = 9.81, r0 = 0.2453, w = 1.57;
  ASSERT_EQ(doc["rows"].size(), 4u);
  for (const json& row : doc["rows"]) {
    const double t = row["theta_deg"].get<double>() * kPi / 180;
    EXPECT_EQ(row["r_m"], r0);
    EXPECT_EQ(row["rdot_m_s"], 0.0);
    EXPECT_NEAR(row["f_n_N"].get<double>(), -m * r0 * w * w - m * g * std::sin(t), 1e-8);
    EXPECT_NEAR(row["f_theta_N"].get<double>(), -m * g * std::cos(t), 1e-8);
    EXPECT_NEAR(row["tau_a_Nm"].get<double>(), -m * g * r0 * std::cos(t), 1e-8);
  }
  EXPECT_EQ(doc["summary"]["ring"], "off");
}

TEST(CliDynamics, BioJointCoriolisAtNinetyDegrees) {
  // At 90 deg gravity has no e_theta part, so f_theta = 2 m r' w = 2 m h'(pi/2) w^2 (6b).
  const json doc = run_json("dynamics --theta-deg 90 --knee bio");
  const double t = kPi / 2, a = 0.0253, w = 1.57;
  const double h1 = a * (-3 * 0.107 * t * t + 2 * 0.493 * t + 0.146);
  EXPECT_NEAR(doc["rows"][0]["f_theta_N"].get<double>(), 2 * 3.62 * h1 * w * w, 1e-8);
  EXPECT_GT(doc["rows"][0]["tau_a_Nm"].get<double>(), 0);
  // omega -> 0: the static balance.
  const json slow = run_json("dynamics --theta-deg 90 --knee bio --omega-rad-s 0");
  EXPECT_NEAR(slow["rows"][0]["f_n_N"].get<double>(), -3.62 * 9.81, 1e-8);
  EXPECT_NEAR(slow["rows"][0]["f_theta_N"].get<double>(), 0, 1e-8);
}

TEST(CliDynamics, RingLoadsShiftTheUnknownsByMinusThemselves) {
  const json doc = run_json("dynamics --theta-deg 0:30:15 --knee bio --ring on");
  const std::vector<std::string> cols = doc["columns"];
  ASSERT_EQ(cols.size(), 13u);
  EXPECT_EQ(cols[7], "f_rr_N");
  EXPECT_EQ(cols[12], "tau_a_noring_Nm");
  ASSERT_EQ(doc["rows"].size(), 3u);
  for (const json& row : doc["rows"]) {
    const auto v = [&](const char* c) { return row[c].get<double>(); };
    EXPECT_NEAR(v("f_n_N"), v("f_n_noring_N") - v("f_rr_N"), 1e-8 * (1 + std::abs(v("f_n_N"))));
    EXPECT_NEAR(v("f_theta_N"), v("f_theta_noring_N") - v("f_rtheta_N"), 1e-8 * (1 + std::abs(v("f_theta_N"))));
    EXPECT_NEAR(v("tau_a_Nm"), v("tau_a_noring_Nm") - v("tau_r_Nm"), 1e-8 * (1 + std::abs(v("tau_a_Nm"))));
  }
  // The no-ring columns are what --ring off prints.
  const json bare = run_json("dynamics --theta-deg 0:30:15 --knee bio");
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(doc["rows"][i]["f_n_noring_N"], bare["rows"][i]["f_n_N"]);
  EXPECT_EQ(doc["summary"]["ring"], "on");
}

TEST(CliDynamics, UnconvergedRingExitsThreeNamingThetaAndResidual) {
  const json probe = run_json("dynamics --theta-deg 90 --ring on");
  if (probe["summary"]["ring_solver"].get<std::string>().find("PLACEHOLDER") != std::string::npos)
    GTEST_SKIP() << "the ring is still the placeholder (always converged)";
  const test::ProcessResult r = run_cli("dynamics --theta-deg 90 --ring on --max-iterations 1 --tolerance 1e-14");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("theta = 90 deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual"), std::string::npos) << r.err;
}

TEST(CliDynamics, BadInput) {
  expect_bad_input("dynamics --theta-deg 0:151:1", {"--theta-deg", "151", "[0, 150]"});
  expect_bad_input("dynamics --theta-deg 1e400", {"--theta-deg", "1e400"});
  expect_bad_input("dynamics --knee ball", {"--knee", "ball"});
  expect_bad_input("dynamics --ring maybe", {"--ring", "maybe"});
  expect_bad_input("dynamics --omega-rad-s -inf", {"--omega-rad-s", "-inf"});
  expect_bad_input("dynamics --material delrin", {"--material", "--ring on"});
  expect_bad_input("dynamics --aspect 3", {"--aspect", "--ring on"});
  expect_bad_input("dynamics --ring on --aspect 500", {"--aspect", "500", "[1, 100]"});
  expect_bad_input("dynamics --ring on --radius-mm 0", {"--radius-mm", "0"});
  expect_bad_input("dynamics --ring on --material unobtainium", {"--material", "unobtainium"});
  expect_bad_input("dynamics --ring on --material custom --youngs-gpa 0 --poisson 0.3 --density-kg-m3 1000",
                   {"--youngs-gpa", "0"});
  expect_bad_input("dynamics --ring on --nodes 1", {"nodes", "1"});
  expect_bad_input("dynamics --format yaml", {"--format", "yaml"});
  expect_bad_input("dynamics --model 3", {"--model"});
}

// ---- the program ---------------------------------------------------------------

TEST(CliProgram, HelpAndVersion) {
  for (const char* args : {"--help", "knee --help", "dynamics --help"}) {
    const test::ProcessResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("--"), std::string::npos) << args;
  }
  EXPECT_NE(run_cli("knee --help").out.find("--theta-t-deg"), std::string::npos);
  EXPECT_NE(run_cli("dynamics --help").out.find("--ring"), std::string::npos);
  const test::ProcessResult v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("kneering ", 0), 0u) << v.out;
  expect_bad_input("", {"subcommand"});
  // CLI11 checks the required subcommand before the extras, so an unknown
  // subcommand is reported as a missing one (main.cpp's parse order).
  expect_bad_input("kneel", {"subcommand"});
}

}  // namespace
}  // namespace kneering
