// Subjects, populations and tolerances on the command line (MODEL.md §9,
// docs/CLI.md): the options on every command that involves the body or the
// knee, the default subject reproducing today's output byte for byte, the
// population's worst case, tolerance corners, and bad input (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

using kneering::test::expect_bad_input;
using kneering::test::run_cli;
namespace fs = std::filesystem;

namespace {

const std::string kSource = KNEERING_SOURCE_DIR;
const std::string kMotion = kSource + "/resources/motions/walking_gait2354.mot";
const std::string kExample = kSource + "/resources/populations/example.csv";

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_sign_off";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

nlohmann::json run_json(const std::string& args) {
  const auto r = run_cli(args + " --format json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(CliSignOff, EveryBodyOrKneeCommandHasTheSubjectOptions) {
  for (const char* cmd : {"knee", "ring", "dynamics", "assess", "explore", "gait", "sensor"}) {
    const auto r = run_cli(std::string(cmd) + " --help");
    ASSERT_EQ(r.exit_code, 0) << cmd;
    for (const char* flag : {"--height-m", "--knee-scale"})
      EXPECT_NE(r.out.find(flag), std::string::npos) << cmd << " lacks " << flag;
    const bool body = std::string(cmd) != "knee" && std::string(cmd) != "ring";  // kinematics only
    for (const char* flag : {"--body-mass-kg", "--shank-mass-kg", "--r0-mm"})
      EXPECT_EQ(r.out.find(flag) != std::string::npos, body) << cmd << " " << flag;
  }
  const auto assess = run_cli("assess --help");
  for (const char* flag :
       {"--population", "--tol-h-mm", "--tol-b-mm", "--tol-radius-mm", "--tol-youngs-pct", "--tol-yield-pct"})
    EXPECT_NE(assess.out.find(flag), std::string::npos) << "assess lacks " << flag;
  EXPECT_NE(run_cli("explore --help").out.find("--population"), std::string::npos);
}

// The output without the lines that carry wall-clock times.
std::string without_timings(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string l; std::getline(in, l);)
    if (l.find("time_ms=") == std::string::npos && l.find("# ring_solver=") == std::string::npos) out += l + "\n";
  return out;
}

TEST(CliSignOff, TheDefaultSubjectReproducesTodaysOutputByteForByte) {
  const std::string knee = " --height-m 1.645 --knee-scale 1", body = knee + " --body-mass-kg 59.3";
  const std::vector<std::pair<std::string, std::string>> runs{
      {"assess --knee bio --theta-deg 0:120:20", body},
      {"dynamics --knee bio --ring on --theta-deg 0:90:15", body},
      {"knee --theta-deg 0:120:10", knee},
      {"ring --knee bio --theta-deg 0:120:30", knee},
      {"gait --flexion-sign -1 --motion " + kMotion, body},
      {"sensor --xe-mm -2", body}};
  for (const auto& [args, ref] : runs) {
    const auto plain = run_cli(args), with = run_cli(args + ref);
    ASSERT_EQ(plain.exit_code, 0) << args << plain.err;
    EXPECT_EQ(with.exit_code, 0) << args << with.err;
    EXPECT_FALSE(plain.out.empty());
    EXPECT_EQ(without_timings(plain.out), without_timings(with.out)) << args;
  }
}

// Pin knee, no ring: (6a-c) are linear in m, and m = 3.62 kg M / 59.3 kg.
TEST(CliSignOff, KneeLoadsScaleWithBodyMass) {
  const auto a = run_json("dynamics --theta-deg 0:90:30");
  const auto b = run_json("dynamics --theta-deg 0:90:30 --body-mass-kg 118.6");
  ASSERT_EQ(a["rows"].size(), b["rows"].size());
  for (size_t i = 0; i < a["rows"].size(); ++i)
    for (const char* k : {"f_n_N", "f_theta_N", "tau_a_Nm"}) {
      const double x = a["rows"][i][k], y = b["rows"][i][k];
      EXPECT_NEAR(y, 2 * x, 1e-9 * std::abs(x) + 1e-12) << k;
    }
  // --shank-mass-kg wins over --body-mass-kg.
  const auto c = run_json("dynamics --theta-deg 0:90:30 --body-mass-kg 118.6 --shank-mass-kg 3.62");
  EXPECT_EQ(a["rows"], c["rows"]);
}

TEST(CliSignOff, KneeLengthsScaleWithTheKneeScale) {
  const auto a = run_json("knee --theta-deg 30:120:30");
  const auto b = run_json("knee --theta-deg 30:120:30 --knee-scale 1.25");
  for (size_t i = 0; i < a["rows"].size(); ++i)
    for (const char* k : {"contact_mm", "h_mm", "s_slide_mm", "rho_mm"}) {
      const double x = a["rows"][i][k], y = b["rows"][i][k];
      EXPECT_NEAR(y, 1.25 * x, 1e-8 * std::abs(x) + 1e-12) << k;
    }
}

TEST(CliSignOff, PopulationSummaryIsTheWorstSubject) {
  const auto j = run_json("assess --knee bio --theta-deg 0:120:10 --population " + kExample);
  const auto& rows = j["rows"];
  ASSERT_EQ(rows.size(), 6u);
  double min_ny = 1e300, max_vm = 0;
  std::string who_ny, who_vm;
  int worst = 0;
  const std::map<std::string, int> rank{{"pass", 0}, {"marginal", 1}, {"fail", 2}};
  for (const auto& r : rows) {
    if (r["yield_safety_factor"].get<double>() < min_ny) min_ny = r["yield_safety_factor"], who_ny = r["subject"];
    if (r["peak_von_mises_MPa"].get<double>() > max_vm) max_vm = r["peak_von_mises_MPa"], who_vm = r["subject"];
    worst = std::max(worst, rank.at(r["verdict"]));
  }
  const auto& s = j["summary"];
  EXPECT_EQ(s["yield_safety_factor"].get<double>(), min_ny);
  EXPECT_EQ(s["yield_safety_factor_subject"], who_ny);
  EXPECT_EQ(s["peak_von_mises_MPa"].get<double>(), max_vm);
  EXPECT_EQ(s["peak_von_mises_MPa_subject"], who_vm);
  EXPECT_EQ(rank.at(s["verdict"]), worst);
  EXPECT_EQ(rows[5]["over"], "motion");  // the walker: over its recording
  // A subject row equals assess run for that subject alone.
  const auto one = run_json("assess --knee bio --theta-deg 0:120:10 --height-m 1.90 --body-mass-kg 105");
  EXPECT_EQ(rows[3]["subject"], "tall_heavy");
  for (const char* k :
       {"yield_safety_factor", "fatigue_safety_factor", "max_delta_tau_a_Nm", "min_sensitivity_mm_per_deg"})
    EXPECT_EQ(rows[3][k], one["summary"][k]) << k;
}

TEST(CliSignOff, ToleranceCornerEqualsItsDesignRunAlone) {
  const auto j = run_json("assess --theta-deg 0:120:20 --tol-h-mm 0.02 --tol-b-mm 0.05");
  ASSERT_EQ(j["rows"].size(), 4u);
  const auto& s = j["summary"];
  EXPECT_EQ(s["yield_safety_factor_corner"], "h +0.02 mm, b -0.05 mm");  // as the monotonicity test predicts
  EXPECT_FALSE(s.contains("yield_safety_factor_subject"));
  const auto one = run_json("assess --theta-deg 0:120:20 --h-mm 0.655 --b-mm 6.3");
  for (const char* k : {"yield_safety_factor", "peak_von_mises_MPa"}) {  // both worst at that corner
    const double x = s[k], y = one["summary"][k];
    EXPECT_NEAR(x, y, 1e-8 * std::abs(y)) << k;
  }
  // CSV: the corner labels (with commas) are quoted cells.
  const auto csv = run_cli("assess --theta-deg 0:120:20 --tol-h-mm 0.02 --tol-b-mm 0.05");
  EXPECT_NE(csv.out.find(",\"h -0.02 mm, b -0.05 mm\","), std::string::npos) << csv.out;
}

TEST(CliSignOff, BadSubjectValuesExit2) {
  expect_bad_input("knee --height-m 3", {"--height-m", "3", "[0.5, 2.5]"});
  expect_bad_input("ring --knee bio --knee-scale 0.2", {"--knee-scale", "0.2", "[0.5, 2]"});
  expect_bad_input("dynamics --body-mass-kg 5", {"--body-mass-kg", "5", "[10, 300]"});
  expect_bad_input("assess --shank-mass-kg 0", {"--shank-mass-kg", "0", "[0.001, 100]"});
  expect_bad_input("sensor --xe-mm -2 --r0-mm 5000", {"--r0-mm", "5000", "[1, 2000]"});
  expect_bad_input("gait --flexion-sign -1 --motion " + kMotion + " --height-m nan", {"--height-m"});
  expect_bad_input("assess --tol-h-mm 0.5", {"--tol-h-mm", "0.5", "[0, 0.3175]"});
  expect_bad_input("assess --tol-youngs-pct 80", {"--tol-youngs-pct", "80", "[0, 50]"});
  expect_bad_input("assess --population " + kExample + " --height-m 1.8", {"--height-m", "--population"});
}

TEST(CliSignOff, MalformedPopulationFilesExit2WithLineAndColumn) {
  const auto bad = [](const std::string& name, const std::string& text, std::initializer_list<std::string> f) {
    const fs::path p = scratch(name, text);
    std::vector<std::string> frags(f);
    frags.push_back(p.string());
    const auto r = run_cli("assess --population " + p.string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(r.out.empty());
    for (const auto& x : frags) EXPECT_NE(r.err.find(x), std::string::npos) << x << " not in " << r.err;
  };
  bad("nan.csv", "subject,height_m,body_mass_kg\na,1.7,60\nb,1.7,x\n", {"line 3 column 3 (body_mass_kg)", "'x'"});
  bad("short.csv", "subject,height_m,body_mass_kg\na,1.7\n", {"line 2 column 3", "2 cells"});
  bad("header.csv", "name,height_m,body_mass_kg\n", {"line 1 column 1", "unknown column 'name'"});
  bad("range.csv", "subject,height_m,body_mass_kg\na,1.7,400\n", {"line 2 column 3", "[10, 300]"});
  bad("motion.csv", "subject,height_m,body_mass_kg,motion\na,1.7,60,missing.mot\n", {"line 2", "missing.mot"});
  const auto r = run_cli("assess --population " + (fs::path(KNEERING_TEST_OUT) / "no_such.csv").string());
  EXPECT_EQ(r.exit_code, 2);
}

// explore --population: each design's numbers are its worst subject's, the
// same as assess --population gives for that design.
TEST(CliSignOff, ExplorePopulationMapsEachDesignsWorstCase) {
  const fs::path pop = scratch("three.csv",
                               "subject,height_m,body_mass_kg,knee_scale\nsmall,1.5,48,\n"
                               "big,1.9,100,\nknee,1.7,70,1.3\n");
  const fs::path dir = fs::path(KNEERING_TEST_OUT) / "cli_sign_off" / "explore";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string grid = " --knee bio --theta-deg 0:120:20 --material steel --aspect 5,10 --h-mm 0.635 ";
  const auto r = run_cli("explore" + grid + "--no-maps --out " + dir.string() + " --population " + pop.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "designs.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::istringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  ASSERT_EQ(cols.back(), "governing_subject");
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> v;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(c);
    ASSERT_EQ(v.size(), cols.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < cols.size(); ++i) row[cols[i]] = v[i];
    const auto one =
        run_json("assess --knee bio --theta-deg 0:120:20 --aspect " + row["aspect"] + " --population " + pop.string());
    for (const char* k : {"yield_safety_factor", "fatigue_safety_factor", "max_delta_tau_a_Nm", "peak_von_mises_MPa"}) {
      const double x = std::stod(row[k]), y = one["summary"][k];
      EXPECT_NEAR(x, y, 1e-6 * std::abs(y)) << k << " aspect " << row["aspect"];
    }
    EXPECT_EQ(row["verdict"], one["summary"]["verdict"].get<std::string>());
    EXPECT_EQ(row["governing_subject"], one["summary"]["governing_subject"].get<std::string>());
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

}  // namespace
