// kneering-cli report (docs/CLI.md "report"): the PDF read back by Debian's
// poppler-utils (pdfinfo, pdftotext, pdftoppm), independent of cairo: its
// page count and section titles, its numbers against `assess --format json`
// to the printed precision, and its figures rasterized against the PNGs of
// the same renders (--keep-figures).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;
const char* kDesign = "--theta-deg 0:120:10 --knee bio --h-mm 0.6";
const char* kSections[] = {"1. Design and verdict",
                           "2. Strength",
                           "3. Fatigue",
                           "4. Sensor",
                           "5. Wearer",
                           "6. 3D scene and knee view",
                           "7. Validity, 3D check, population and tolerances",
                           "8. Reproducibility"};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> t;
  for (std::string w; s >> w;) t.push_back(w);
  return t;
}

// |printed - value| within half a unit of the printed number's last digit.
::testing::AssertionResult equal_to_printed(const std::string& printed, double value) {
  char* end = nullptr;
  const double p = std::strtod(printed.c_str(), &end);
  if (end == printed.c_str() || *end) return ::testing::AssertionFailure() << "'" << printed << "' is not a number";
  const std::string mantissa = printed.substr(0, printed.find_first_of("eE"));
  const size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = printed.find_first_of("eE") == std::string::npos
                           ? 0
                           : std::atoi(printed.c_str() + printed.find_first_of("eE") + 1);
  const double half_unit = 0.5 * std::pow(10.0, exponent - decimals) * (1 + 1e-9);
  if (std::abs(p - value) <= half_unit) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "printed " << printed << ", assess " << value;
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per test process (ctest runs each test alone, in parallel).
    std::string name = "report_" + ::testing::GTEST_FLAG(filter);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    dir_ = test_output_dir(name);
    for (const auto& e : fs::directory_iterator(dir_)) fs::remove_all(e.path());
    pdf_ = dir_ + "/report.pdf";
    report_ = run_cli(std::string("report ") + kDesign + " --out " + pdf_ + " --keep-figures " + dir_ + "/fig");
    assess_ = run_cli(std::string("assess ") + kDesign + " --format json");
    text_ = run_process("pdftotext -layout " + pdf_ + " -");
    info_ = run_process("pdfinfo " + pdf_);
  }
  static std::string page_text(int page) {
    return run_process("pdftotext -layout -f " + std::to_string(page) + " -l " + std::to_string(page) + " " + pdf_ +
                       " -")
        .out;
  }
  static std::string dir_, pdf_;
  static ProcessResult report_, assess_, text_, info_;
};
std::string ReportCli::dir_, ReportCli::pdf_;
ProcessResult ReportCli::report_, ReportCli::assess_, ReportCli::text_, ReportCli::info_;

TEST_F(ReportCli, HasEightPagesOneSectionEach) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  ASSERT_EQ(info_.exit_code, 0) << info_.err << " (pdfinfo: poppler-utils)";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(info_.out, m, std::regex(R"(Pages:\s+(\d+))"))) << info_.out;
  EXPECT_EQ(std::stoi(m[1]), 8);
  for (int p = 1; p <= 8; ++p) {
    const std::string t = page_text(p);
    for (int s = 0; s < 8; ++s)
      EXPECT_EQ(t.find(kSections[s]) != std::string::npos, s == p - 1) << "page " << p << ": " << kSections[s];
  }
}

TEST_F(ReportCli, NumbersEqualAssessJson) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  ASSERT_EQ(assess_.exit_code, 0) << assess_.err;
  const auto j = nlohmann::ordered_json::parse(assess_.out);
  const auto& summary = j["summary"];
  std::istringstream lines(text_.out);
  std::set<std::string> checked;
  int pairs = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto t = tokens(line);
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      if (!summary.contains(t[i])) continue;
      const auto& v = summary[t[i]];
      if (v.is_number()) {
        EXPECT_TRUE(equal_to_printed(t[i + 1], v.get<double>())) << t[i];
      } else if (v.is_string() && i == 0) {  // a key that starts a line (not a word of the prose)
        EXPECT_EQ(t[i + 1], v.get<std::string>().substr(0, v.get<std::string>().find(' '))) << t[i];
      } else if (v.is_boolean()) {
        EXPECT_EQ(t[i + 1], v.get<bool>() ? "true" : "false") << t[i];
      }
      checked.insert(t[i]);
      ++pairs;
    }
  }
  int numeric = 0;
  for (const auto& [k, v] : summary.items()) {
    if (v.is_number()) ++numeric;
    if (v.is_number() || v.is_boolean()) {
      EXPECT_TRUE(checked.count(k)) << k << " is not in the report";
    }
  }
  EXPECT_GT(numeric, 25);
  EXPECT_GT(pairs, numeric);  // the sections repeat some of them
  // Every row of the assess table, every column, as printed in section 7.
  const auto& columns = j["columns"];
  int rows = 0;
  std::istringstream again(text_.out);
  for (std::string line; std::getline(again, line);) {
    const auto t = tokens(line);
    if (t.size() != columns.size()) continue;
    for (const auto& row : j["rows"]) {
      if (!equal_to_printed(t[0], row["theta_deg"].get<double>()) || !row["Xe_mm"].is_number() ||
          !equal_to_printed(t[1], row["Xe_mm"].get<double>()))
        continue;
      ++rows;
      for (size_t c = 0; c < columns.size(); ++c) {
        const auto& v = row[columns[c].get<std::string>()];
        if (v.is_number()) {
          EXPECT_TRUE(equal_to_printed(t[c], v.get<double>())) << columns[c] << " row " << t[0];
        } else {
          EXPECT_EQ(t[c], "null") << columns[c];
        }
      }
    }
  }
  EXPECT_EQ(rows, static_cast<int>(j["rows"].size()));
}

TEST_F(ReportCli, TextIsSearchableAndReproducible) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  for (const char* s : {"Verdict table", "strength (n_y)", "fatigue (n_f)", "Rainflow cycles", "kneering-cli assess",
                        "\"format\": \"kneering-session\"", "kneering-cli report --theta-deg 0:120:10 --knee bio"})
    EXPECT_NE(text_.out.find(s), std::string::npos) << s;
}

// Ink: clearly darker than the white page (text, axes, series).
bool ink(const std::array<int, 3>& c) { return c[0] + c[1] + c[2] < 600; }

// A coarse map of cells holding ink, of an image scaled to cols x rows cells.
std::vector<bool> ink_cells(const Image& im, int cols, int rows) {
  std::vector<bool> cells;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int x0 = c * im.width / cols, x1 = (c + 1) * im.width / cols;
      const int y0 = r * im.height / rows, y1 = (r + 1) * im.height / rows;
      cells.push_back(count_pixels(im, x0, y0, x1, y1, ink) > 3);
    }
  return cells;
}

TEST_F(ReportCli, FiguresRasterizeWithInkWhereThePngsHaveIt) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  const auto layout = nlohmann::json::parse(slurp(dir_ + "/fig/layout.json"));
  ASSERT_EQ(layout["figures"].size(), 4u);
  for (const auto& f : layout["figures"]) {
    const std::string id = f["id"];
    const Image png = read_png(dir_ + "/fig/" + id + ".png");
    ASSERT_GT(png.width, 0) << id;
    const auto box = f["box_pt"];
    const double dpi = 72.0 * png.width / box[2].get<double>();  // the box at the PNG's pixel size
    auto px = [&](int k) { return std::to_string(static_cast<long>(std::lround(box[k].get<double>() * dpi / 72))); };
    const std::string base = dir_ + "/" + id + "_page";
    const ProcessResult r = run_process("pdftoppm -png -singlefile -r " + std::to_string(dpi) + " -f " +
                                        f["page"].dump() + " -l " + f["page"].dump() + " -x " + px(0) + " -y " + px(1) +
                                        " -W " + px(2) + " -H " + px(3) + " " + pdf_ + " " + base);
    ASSERT_EQ(r.exit_code, 0) << r.err << " (pdftoppm: poppler-utils)";
    const Image page = read_png(base + ".png");
    ASSERT_GT(page.width, 0) << id;
    const int cols = 25, rows = 16;
    const auto a = ink_cells(png, cols, rows), b = ink_cells(page, cols, rows);
    int inked = 0, agree = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      inked += a[i];
      agree += a[i] == b[i];
    }
    EXPECT_GT(inked, cols * rows / 10) << id << ": the PNG is nearly empty";
    EXPECT_GE(agree, static_cast<int>(0.92 * static_cast<double>(a.size()))) << id << ": " << base << ".png vs the PNG";
    // The coloured series: where the PNG has them, so has the page.
    const int png_colour = count_pixels(png, 0, 0, png.width, png.height, is_coloured);
    const int page_colour = count_pixels(page, 0, 0, page.width, page.height, is_coloured);
    EXPECT_GT(png_colour, 500) << id;
    EXPECT_NEAR(static_cast<double>(page_colour) / png_colour, 1.0, 0.35) << id;
  }
}

// --motion: section 5 also over the recording (gait's force and stress figures).
TEST(ReportCliInput, MotionAddsTheWearerOverTime) {
  const std::string dir = test_output_dir("report_motion");
  const std::string pdf = dir + "/motion.pdf";
  const std::string csv = dir + "/motion.csv";
  {
    std::ofstream m(csv);  // 1 s of flexion at 100 Hz (gait's default low-pass needs > 12 Hz sampling)
    m << "t_s,theta_deg\n";
    for (int i = 0; i <= 100; ++i) m << 0.01 * i << "," << 30 + 25 * std::sin(2 * 3.14159265358979 * 0.01 * i) << "\n";
  }
  const ProcessResult r =
      run_cli("report --theta-deg 0:60:20 --motion " + csv + " --out " + pdf + " --keep-figures " + dir + "/fig");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = run_process("pdftotext -layout " + pdf + " -").out;
  EXPECT_NE(text.find("Over the motion"), std::string::npos);
  EXPECT_NE(text.find("report --theta-deg 0:60:20 --motion"), std::string::npos);  // the reproducing command
  EXPECT_NE(text.find(csv), std::string::npos);
  const auto layout = nlohmann::json::parse(slurp(dir + "/fig/layout.json"));
  std::set<std::string> ids;
  for (const auto& f : layout["figures"]) ids.insert(f["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"report_strength", "report_fatigue", "report_sensor", "report_wearer",
                                        "gait_forces", "gait_stress"}));
  EXPECT_EQ(run_cli("report --motion " + dir + "/missing.csv --out " + dir + "/x.pdf").exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/x.pdf"));
}

TEST(ReportCliInput, BadInputExits2AndWritesNothing) {
  const std::string out = test_output_dir("report_bad_input") + "/bad.pdf";
  fs::remove(out);
  for (const char* args : {"--h-mm -1", "--theta-deg 0:200:10", "--no-such-option 3", "--safety-target 0"}) {
    const ProcessResult r = run_cli(std::string("report ") + args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  EXPECT_EQ(run_cli("report --theta-deg 0:120:10").exit_code, 2);  // no --out
}

}  // namespace
}  // namespace kneering::test
