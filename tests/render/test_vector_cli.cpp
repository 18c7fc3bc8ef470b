// kneering-cli figures --format pdf|svg, --background, --scale (issue 11,
// docs/RENDERING.md "Vector output", "Backgrounds and scale"). The PDF and
// SVG are rasterized with Debian's pdftoppm (poppler-utils) and rsvg-convert
// (librsvg2-bin) at 1 px per pt and compared with the PNG of the same figure:
// two independent rasterizers against VTK's OpenGL one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;
const char* kIds[] = {"fig3", "fig10"};  // one panel with three series; three panels, dashed lines, notes

int lum(const std::array<int, 3>& c) { return (2126 * c[0] + 7152 * c[1] + 722 * c[2]) / 10000; }
// Ink: anything clearly darker than the white background (text, axes, lines).
bool ink(const std::array<int, 3>& c) { return lum(c) < 200; }
// Dark text and axes (not the light grid, not the coloured series).
bool dark(const std::array<int, 3>& c) { return lum(c) < 110 && !is_coloured(c); }
int alpha(const Image& im, int x, int y) {
  return im.channels == 4 ? im.data[(static_cast<size_t>(y) * im.width + x) * 4 + 3] : 255;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class VectorCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string name = "vector_" + ::testing::GTEST_FLAG(filter);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    dir_ = test_output_dir(name);
    for (const auto& e : fs::directory_iterator(dir_)) fs::remove_all(e.path());
    for (const char* f : {"png", "pdf", "svg"}) {
      const std::string out = dir_ + "/" + f;
      results_.push_back(
          run_cli(std::string("figures --only fig3,fig10 --size 1200x750 --layout --format ") + f + " --out " + out));
    }
    for (const char* id : kIds) {
      const std::string base = dir_ + "/" + id;
      raster_.push_back(
          run_process("pdftoppm -r 72 -png -singlefile " + dir_ + "/pdf/" + id + ".pdf " + base + "_pdf"));
      raster_.push_back(run_process("rsvg-convert -o " + base + "_svg.png " + dir_ + "/svg/" + id + ".svg"));
    }
  }
  static std::string dir_;
  static std::vector<ProcessResult> results_, raster_;
};
std::string VectorCli::dir_;
std::vector<ProcessResult> VectorCli::results_, VectorCli::raster_;

TEST_F(VectorCli, WritesPdfAndSvgThatTheRasterizersRead) {
  for (const auto& r : results_) ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& r : raster_)
    ASSERT_EQ(r.exit_code, 0) << r.err
                              << " (pdftoppm: poppler-utils, rsvg-convert: librsvg2-bin; "
                                 "scripts/install-deps.sh)";
  for (const char* id : kIds) {
    EXPECT_EQ(slurp(dir_ + "/pdf/" + id + ".pdf").rfind("%PDF-", 0), 0u) << id;
    EXPECT_NE(slurp(dir_ + "/svg/" + id + ".svg").find("<svg"), std::string::npos) << id;
    // Same layout: the vector files are painted by the render that laid out the PNG.
    EXPECT_EQ(slurp(dir_ + "/pdf/" + id + ".layout.json"), slurp(dir_ + "/png/" + id + ".layout.json")) << id;
    EXPECT_EQ(slurp(dir_ + "/svg/" + id + ".layout.json"), slurp(dir_ + "/png/" + id + ".layout.json")) << id;
  }
}

// Per figure and vector format: the rasterized file against the PNG.
TEST_F(VectorCli, RasterizedVectorFilesLookLikeThePng) {
  for (const auto& r : raster_) ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* id : kIds)
    for (const char* f : {"pdf", "svg"}) {
      const std::string vec_path = dir_ + "/" + id + "_" + f + ".png", png_path = dir_ + "/png/" + id + ".png";
      SCOPED_TRACE(vec_path + " vs " + png_path);
      const Image v = read_png(vec_path), p = read_png(png_path);
      ASSERT_EQ(v.width, p.width);
      ASSERT_EQ(v.height, p.height);
      const int W = p.width, H = p.height;

      // 1. Total ink. VTK 9.1's own exporters gave 10x (PDF) and 6.8x (SVG)
      // the PNG's ink (lines ~20 px thick). cairo antialiases a 2.5 px line
      // over 3-4 px rows where OpenGL fills 2-3 aliased ones, and text edges
      // are grey rather than hard: a few tens of percent more or less ink, so
      // 0.7-1.5 passes a correct file and fails the exporters' by far.
      const double ink_v = count_pixels(v, 0, 0, W, H, ink), ink_p = count_pixels(p, 0, 0, W, H, ink);
      ASSERT_GT(ink_p, 0.01 * W * H);
      std::printf("%s %s: ink ratio %.3f\n", id, f, ink_v / ink_p);
      EXPECT_GT(ink_v / ink_p, 0.7);
      EXPECT_LT(ink_v / ink_p, 1.5);

      // 2. The series in each plot box (coloured pixels): the same 0.7-1.5
      // band, per panel, so one thick or missing panel fails.
      std::ifstream in(dir_ + "/png/" + id + ".layout.json");
      const nlohmann::json layout = nlohmann::json::parse(in);
      for (const auto& panel : layout["panels"]) {
        const auto b = panel["plot"];
        const int x0 = b[0].get<int>(), y0 = b[1].get<int>(), x1 = b[2].get<int>(), y1 = b[3].get<int>();
        const double cv = count_pixels(v, x0, y0, x1, y1, is_coloured),
                     cp = count_pixels(p, x0, y0, x1, y1, is_coloured);
        ASSERT_GT(cp, 200) << "panel at x " << x0;
        EXPECT_GT(cv / cp, 0.7) << "panel at x " << x0;
        EXPECT_LT(cv / cp, 1.5) << "panel at x " << x0;
      }

      // 3. Where the ink is: on a grid of 24 x 15 cells (50 px), every cell
      // with at least 2 % dark pixels (text, axes) in one image has at
      // least a third of that in the other. Text shifted by more than about
      // half a cell (the SVG exporter's tick labels off the axes) empties
      // cells; antialiasing alone changes a cell's count by well under 3x.
      const int cw = W / 24, ch = H / 15;
      int text_cells = 0;
      for (int cy = 0; cy < 15; ++cy)
        for (int cx = 0; cx < 24; ++cx) {
          const int a = count_pixels(p, cx * cw, cy * ch, (cx + 1) * cw, (cy + 1) * ch, dark);
          const int c = count_pixels(v, cx * cw, cy * ch, (cx + 1) * cw, (cy + 1) * ch, dark);
          const int min_ink = cw * ch / 50;
          if (a >= min_ink) {
            ++text_cells;
            EXPECT_GE(3 * c, a) << "cell " << cx << "," << cy << " lost its ink";
          }
          if (c >= min_ink) {
            EXPECT_GE(3 * a, c) << "cell " << cx << "," << cy << " has ink the PNG has not";
          }
        }

      // 4. Text is there: the title band (top 5 %) and the tick labels left
      // of the first plot have dark pixels in both, within a factor 2.
      const int top = H - H / 20;
      const double tv = count_pixels(v, 0, top, W, H, dark), tp = count_pixels(p, 0, top, W, H, dark);
      ASSERT_GT(tp, 100);
      EXPECT_GT(tv / tp, 0.5);
      EXPECT_LT(tv / tp, 2.0);
      const int plot_x0 = layout["panels"][0]["plot"][0].get<int>();
      const double lv = count_pixels(v, 0, 0, plot_x0 - 2, H, dark), lp = count_pixels(p, 0, 0, plot_x0 - 2, H, dark);
      ASSERT_GT(lp, 100);
      EXPECT_GT(lv / lp, 0.5);
      EXPECT_LT(lv / lp, 2.0);
      EXPECT_GT(text_cells, 20);
    }
}

// The panel titles of fig10 ("f_n" in ASCII outlines, "f_θ" and "τ_a" as
// cairo text) lie on the rows of the PNG's within a pixel: the outlines are
// raised by the pixel FreeType's bitmaps sit above them, and text outside
// ASCII sits on the baseline of "x" in its box (RENDERING.md "Vector
// output"). Placing the ink top at the box top, as before, lifted "τ_a",
// which has no tall letter, 3 px above the PNG's.
TEST_F(VectorCli, PanelTitlesLieOnThePngsRows) {
  for (const auto& r : raster_) ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir_ + "/png/fig10.layout.json");
  const nlohmann::json layout = nlohmann::json::parse(in);
  const Image p = read_png(dir_ + "/png/fig10.png");
  for (const char* f : {"pdf", "svg"}) {
    const Image v = read_png(dir_ + "/fig10_" + f + ".png");
    ASSERT_EQ(v.height, p.height) << f;
    int panel = 0;
    for (const auto& pl : layout["panels"]) {
      SCOPED_TRACE(std::string(f) + " panel " + std::to_string(panel++));
      const int x0 = pl["plot"][0].get<int>(), x1 = pl["plot"][2].get<int>(), y1 = pl["plot"][3].get<int>();
      // The dark rows in the band above the plot box (bottom-left origin).
      auto rows = [&](const Image& im) {
        int lo = 1 << 30, hi = -1;
        for (int y = y1 + 2; y < y1 + 35; ++y)
          for (int x = x0; x < x1; ++x)
            if (dark(im.rgb(x, y))) lo = std::min(lo, y), hi = std::max(hi, y);
        return std::pair{lo, hi};
      };
      const auto [plo, phi] = rows(p);
      const auto [vlo, vhi] = rows(v);
      ASSERT_GE(phi, plo) << "the PNG has a title above the plot";
      EXPECT_LE(std::abs(vlo - plo), 1) << "bottom row " << vlo << " against the PNG's " << plo;
      EXPECT_LE(std::abs(vhi - phi), 1) << "top row " << vhi << " against the PNG's " << phi;
    }
  }
}

// --scale 2 draws the same figure at twice the size: downsampled 2 x 2 it
// matches the scale-1 image. Tolerances: the two are rasterized separately
// (line and glyph edges fall on other pixel boundaries, FreeType hints at
// each size), so single pixels differ; the mean absolute difference stays a
// small fraction of the 255 range, and the ink agrees within 25 %.
TEST(ImageOptions, ScaleTwoDownsampledMatchesScaleOne) {
  const std::string dir = test_output_dir("image_scale");
  for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  for (const char* k : {"1", "2"}) {
    const auto r = run_cli(std::string("figures --only fig3 --size 800x500 --scale ") + k + " --out " + dir + "/s" + k);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // 640 x 400: the smallest size the scene is laid out for (docs/RENDERING.md);
  // below it the labels have so little room that a glyph's hinting at one
  // scale can send a label to another side.
  const auto r = run_cli("render --size 640x400 --scale 2 --color-by twist --out " + dir + "/scene2.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto r1 = run_cli("render --size 640x400 --color-by twist --out " + dir + "/scene1.png");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  for (const auto& [one, two, max_mad] :
       {std::tuple{"/s1/fig3.png", "/s2/fig3.png", 12.0}, std::tuple{"/scene1.png", "/scene2.png", 16.0}}) {
    SCOPED_TRACE(dir + two);
    const Image a = read_png(dir + one), b = read_png(dir + two);
    ASSERT_EQ(b.width, 2 * a.width);
    ASSERT_EQ(b.height, 2 * a.height);
    double mad = 0;
    long ink_a = 0, ink_b = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        std::array<int, 3> m{0, 0, 0};
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const auto c = b.rgb(2 * x + dx, 2 * y + dy);
            for (int i = 0; i < 3; ++i) m[i] += c[i];
          }
        for (int& v : m) v /= 4;
        const auto c = a.rgb(x, y);
        for (int i = 0; i < 3; ++i) mad += std::abs(m[i] - c[i]);
        ink_a += ink(c), ink_b += ink(m);
      }
    mad /= 3.0 * a.width * a.height;
    std::printf("%s: mean abs difference %.2f, ink ratio %.3f\n", two, mad,
                static_cast<double>(ink_b) / static_cast<double>(ink_a));
    EXPECT_LT(mad, max_mad) << "mean absolute difference per channel";
    ASSERT_GT(ink_a, 1000);
    EXPECT_NEAR(static_cast<double>(ink_b) / static_cast<double>(ink_a), 1.0, 0.25);
  }
}

TEST(ImageOptions, TransparentAndDarkBackgrounds) {
  const std::string dir = test_output_dir("image_background");
  for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  for (const char* bg : {"transparent", "dark"}) {
    const auto r = run_cli(std::string("figures --only fig3,scene --size 800x500 --background ") + bg + " --out " +
                           dir + "/" + bg);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* name : {"/fig3.png", "/scene_iso.png"}) {
    SCOPED_TRACE(name);
    const Image t = read_png(dir + "/transparent" + name);
    ASSERT_EQ(t.channels, 4) << "an RGBA PNG";
    for (const auto& [x, y] : {std::pair{0, 0}, {t.width - 1, 0}, {0, t.height - 1}, {t.width - 1, t.height - 1}})
      EXPECT_EQ(alpha(t, x, y), 0) << "corner " << x << "," << y;
    int opaque = 0;
    for (int y = 0; y < t.height; ++y)
      for (int x = 0; x < t.width; ++x) opaque += alpha(t, x, y) > 200;
    EXPECT_GT(opaque, t.width * t.height / 200) << "the drawing itself is opaque";

    const Image d = read_png(dir + "/dark" + name);
    for (const auto& [x, y] : {std::pair{0, 0}, {d.width - 1, 0}, {0, d.height - 1}, {d.width - 1, d.height - 1}})
      EXPECT_LT(lum(d.rgb(x, y)), 50) << "dark corner " << x << "," << y;
    // Light text: the top 8 % (the figure title, the overlay's first lines) has light, grey pixels.
    const int light = count_pixels(d, 0, d.height - d.height / 12, d.width, d.height,
                                   [](const std::array<int, 3>& c) { return lum(c) > 170 && !is_coloured(c); });
    EXPECT_GT(light, 60);  // at 800 x 500 the text is ~9 px high: a short line has ~100 such pixels
  }
}

TEST(ImageOptions, BadValuesExitTwoAndWriteNothing) {
  const std::string dir = test_output_dir("image_bad");
  for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  const std::pair<std::string, std::string> cases[] = {
      {"figures --only fig3 --scale 0 --out " + dir + "/a", "--scale"},
      {"figures --only fig3 --scale 9 --out " + dir + "/a", "--scale"},
      {"figures --only fig3 --size 5000x100 --scale 2 --out " + dir + "/a", "8192"},
      {"figures --only fig3 --background pink --out " + dir + "/a", "--background"},
      {"figures --only fig3 --format jpg --out " + dir + "/a", "--format"},
      {"render --format pdf --out " + dir + "/r.pdf", "--format"},
      {"render --background grey --out " + dir + "/r.png", "--background"},
  };
  for (const auto& [args, name] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_NE(r.err.find(name), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/r.pdf"));
  EXPECT_FALSE(fs::exists(dir + "/r.png"));
  EXPECT_TRUE(!fs::exists(dir + "/a") || fs::is_empty(dir + "/a"));
}

}  // namespace
}  // namespace kneering::test
