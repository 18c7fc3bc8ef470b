// kneering-cli figures: every figure is written as PNG + CSV, and each chart
// has drawn series inside its plot area and a legend beside it (read back
// from the PNG with the plot/legend boxes of --layout).
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

const char* kFigures[] = {"fig3", "fig4a", "fig4b", "fig7", "fig8", "fig9", "fig10"};

// Splits a CSV line of write_csv (fields may be "quoted", with "" for ").
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      out.back() += '"', ++i;
    else if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

// The finite (x, y) points of each panel of a figure's CSV, panels in order.
std::vector<std::vector<std::array<double, 2>>> csv_points(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::string> titles;
  std::vector<std::vector<std::array<double, 2>>> panels;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = csv_fields(line);
    if (f.size() != 4) continue;
    if (titles.empty() || titles.back() != f[0]) titles.push_back(f[0]), panels.emplace_back();
    char *xe = nullptr, *ye = nullptr;
    const double x = std::strtod(f[2].c_str(), &xe);
    const double y = std::strtod(f[3].c_str(), &ye);
    const bool numbers = xe != f[2].c_str() && ye != f[3].c_str();  // empty cells: no value
    if (numbers && std::isfinite(x) && std::isfinite(y)) panels.back().push_back({x, y});
  }
  return panels;
}

class FiguresCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per test process: ctest runs the tests of this suite in
    // parallel processes (gtest_discover_tests), each with its own filter.
    std::string name = "figures_" + ::testing::GTEST_FLAG(filter);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    dir_ = test_output_dir(name);
    for (const auto& e : std::filesystem::directory_iterator(dir_)) std::filesystem::remove(e.path());
    result_ = run_cli("figures --size 1200x750 --layout --out " + dir_);
  }
  static std::string dir_;
  static ProcessResult result_;
};
std::string FiguresCli::dir_;
ProcessResult FiguresCli::result_;

TEST_F(FiguresCli, WritesEveryFigureAndTheScene) {
  ASSERT_EQ(result_.exit_code, 0) << result_.err;
  EXPECT_TRUE(result_.out.empty());
  EXPECT_NE(result_.err.find("fig10"), std::string::npos) << "progress goes to stderr";
  for (const char* id : kFigures) {
    for (const char* ext : {".png", ".csv"}) EXPECT_TRUE(std::filesystem::exists(dir_ + "/" + id + ext)) << id << ext;
    std::ifstream csv(dir_ + "/" + id + ".csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "panel,series,x,y") << id;
  }
  for (const char* name : {"scene_iso.png", "scene_side.png"}) {
    const Image im = read_png(dir_ + "/" + name);
    EXPECT_EQ(im.width, 1200) << name;
    EXPECT_EQ(im.height, 750) << name;
  }
  // Only the final files: no temporaries left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_NE(e.path().filename().string().front(), '.') << "left " << e.path();
}

TEST_F(FiguresCli, EachChartHasSeriesInItsPlotAreaAndALegend) {
  ASSERT_EQ(result_.exit_code, 0) << result_.err;
  for (const char* id : kFigures) {
    const std::string png = dir_ + "/" + id + ".png";
    SCOPED_TRACE(std::string("image: ") + png);
    const Image im = read_png(png);
    ASSERT_EQ(im.width, 1200);
    ASSERT_EQ(im.height, 750);
    std::ifstream in(dir_ + "/" + id + ".layout.json");
    const nlohmann::json layout = nlohmann::json::parse(in);
    ASSERT_GE(layout["panels"].size(), 1u);
    const auto points = csv_points(dir_ + "/" + id + ".csv");
    ASSERT_EQ(points.size(), layout["panels"].size()) << id << ": CSV panels";
    int legends = 0;
    for (size_t k = 0; k < layout["panels"].size(); ++k) {
      const auto& p = layout["panels"][k];
      const auto b = p["plot"].get<std::vector<double>>();
      // The axes show every data point of the CSV (the round ticks enclose the data).
      const auto ax = p["axes"].get<std::vector<double>>();
      const double tx = 1e-9 * (ax[1] - ax[0]), ty = 1e-9 * (ax[3] - ax[2]);
      for (const auto& q : points[k]) {
        ASSERT_TRUE(q[0] >= ax[0] - tx && q[0] <= ax[1] + tx && q[1] >= ax[2] - ty && q[1] <= ax[3] + ty)
            << id << " panel " << k << ": (" << q[0] << ", " << q[1] << ") outside the axes [" << ax[0] << ", " << ax[1]
            << "] x [" << ax[2] << ", " << ax[3] << "]";
      }
      const int x0 = static_cast<int>(b[0]) + 3, y0 = static_cast<int>(b[1]) + 3;
      const int x1 = static_cast<int>(b[2]) - 3, y1 = static_cast<int>(b[3]) - 3;
      ASSERT_GT(x1 - x0, 100) << "plot area too narrow";
      ASSERT_GT(y1 - y0, 100) << "plot area too low";
      // Series are drawn in saturated palette colours; grid, axes and text are grey.
      EXPECT_GT(count_pixels(im, x0, y0, x1, y1, is_coloured), 200) << id << ": no series drawn";
      // theta axes span the data exactly: the curves reach the plot's right
      // edge (no "nice" overshoot to 150 deg). Fig. 7 plots positions.
      if (std::string(id) != "fig7") {
        EXPECT_GT(count_pixels(im, x1 - 5, y0, x1 + 3, y1, is_coloured), 0)
            << id << ": the curves stop short of the x axis end";
      }
      const auto l = p["legend"].get<std::vector<double>>();
      if (l[2] - l[0] <= 0) continue;  // panels sharing a legend
      ++legends;
      EXPECT_GE(l[0], 0);
      EXPECT_GE(l[1], 0);
      EXPECT_LE(l[2], im.width + 1);
      EXPECT_LE(l[3], im.height + 1);
      // A legend never hides a curve: on the right of the plot, or (narrow
      // panels) inside it over no data point, or above it.
      if (p["legend_inside"].get<bool>()) {
        for (const auto& q : points[k]) {
          const double x = b[0] + (q[0] - ax[0]) / (ax[1] - ax[0]) * (b[2] - b[0]);
          const double y = b[1] + (q[1] - ax[2]) / (ax[3] - ax[2]) * (b[3] - b[1]);
          EXPECT_FALSE(x >= l[0] && x <= l[2] && y >= l[1] && y <= l[3]) << id << ": the legend hides a data point";
        }
      } else {
        EXPECT_TRUE(l[0] >= b[2] - 1 || l[1] >= b[3] - 1)
            << id << ": legend [" << l[0] << ", " << l[1] << ", " << l[2] << ", " << l[3]
            << "] overlaps the plot area [" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "]";
      }
      // It holds text (dark) and line samples (coloured).
      const int lx0 = static_cast<int>(l[0]), ly0 = static_cast<int>(l[1]);
      const int lx1 = static_cast<int>(l[2]), ly1 = static_cast<int>(l[3]);
      EXPECT_GT(count_pixels(im, lx0, ly0, lx1, ly1, [](auto c) { return c[0] + c[1] + c[2] < 300; }), 20)
          << id << ": legend has no text";
      EXPECT_GT(count_pixels(im, lx0, ly0, lx1, ly1, is_coloured), 10) << id << ": legend has no line sample";
    }
    EXPECT_GE(legends, 1) << id;
  }
}

TEST(FiguresCliErrors, BadOptionsExitTwo) {
  const std::string dir = test_output_dir("figures_bad");
  for (const std::string& args : std::vector<std::string>{"--only fig99 --out " + dir, "--size 12 --out " + dir,
                                                          "--out /proc/kneering-figs", "--threads -1 --out " + dir}) {
    const ProcessResult r = run_cli("figures " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "a failed figures run wrote files";
}

}  // namespace
}  // namespace kneering::test
