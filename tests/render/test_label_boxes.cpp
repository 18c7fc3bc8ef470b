// Label boxes (docs/RENDERING.md "Labels", "Label boxes"): every text that
// `kneering-cli render` and `animate` draw, written by --label-boxes, over a
// grid of sizes (640x400 .. 3840x2160), views (ring, knee, both), theta (0,
// 60, 120 deg) and knee models: no two boxes overlap, every box lies inside
// the image and is not clipped, and each box holds ink in the PNG (the text
// is drawn where the box says).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kneering/state/label_boxes.hpp"
#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;
using state::LabelBox;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Pixels in the box (image rows from the top) that are not background: the
// text's ink (dark on light, light on dark).
int ink(const Image& im, const LabelBox& b, bool dark) {
  const int x0 = static_cast<int>(std::floor(b.x)), x1 = static_cast<int>(std::ceil(b.x + b.w));
  const int top = static_cast<int>(std::floor(b.y)), bottom = static_cast<int>(std::ceil(b.y + b.h));
  // PNG rows are stored bottom-up (png_image.hpp): y from the top -> height - 1 - y.
  return count_pixels(im, x0, im.height - bottom, x1, im.height - top, [&](const std::array<int, 3>& c) {
    const int lo = std::min({c[0], c[1], c[2]}), hi = std::max({c[0], c[1], c[2]});
    return dark ? hi > 120 : lo < 180;
  });
}

// The checks on one image and its boxes; what: the case, for messages.
void expect_clean(const std::vector<LabelBox>& boxes, const Image& im, const std::string& what, bool dark = false) {
  ASSERT_GT(im.width, 0) << what << ": no image";
  EXPECT_GE(boxes.size(), 3u) << what << ": too few texts drawn";
  for (size_t i = 0; i < boxes.size(); ++i) {
    const LabelBox& a = boxes[i];
    const std::string name = what + ": '" + a.text + "' (" + state::to_string(a.layer) + ")";
    EXPECT_FALSE(a.clipped) << name << " is clipped";
    EXPECT_GT(a.w, 0) << name;
    EXPECT_GT(a.h, 0) << name;
    EXPECT_TRUE(a.x >= -0.5 && a.y >= -0.5 && a.x + a.w <= im.width + 0.5 && a.y + a.h <= im.height + 0.5)
        << name << " at (" << a.x << ", " << a.y << ") " << a.w << " x " << a.h << " leaves the " << im.width << " x "
        << im.height << " image";
    EXPECT_GE(ink(im, a, dark), std::max(3, static_cast<int>(0.01 * a.w * a.h))) << name << " has no ink in its box";
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const LabelBox& b = boxes[j];
      const double ox = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
      const double oy = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
      EXPECT_FALSE(ox > 0.5 && oy > 0.5) << name << " overlaps '" << b.text << "' by " << ox << " x " << oy << " px";
    }
  }
}

TEST(LabelBoxesJson, RoundTrip) {
  const std::vector<LabelBox> in = {{"θ = 45.0°", 12.5, 3, 140, 22, state::LabelLayer::Knee, false},
                                    {"a \"quoted\" text\nsecond line", 0, 0, 1, 1, state::LabelLayer::Overlay, true},
                                    {"tab", 1, 2, 3, 4, state::LabelLayer::Widget, false}};
  const std::vector<LabelBox> out = state::parse_label_boxes(state::label_boxes_json(in));
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].text, in[i].text);
    EXPECT_EQ(out[i].x, in[i].x);
    EXPECT_EQ(out[i].y, in[i].y);
    EXPECT_EQ(out[i].w, in[i].w);
    EXPECT_EQ(out[i].h, in[i].h);
    EXPECT_EQ(out[i].layer, in[i].layer);
    EXPECT_EQ(out[i].clipped, in[i].clipped);
  }
  for (auto l : {state::LabelLayer::Scene, state::LabelLayer::Knee, state::LabelLayer::Chart,
                 state::LabelLayer::Overlay, state::LabelLayer::Widget})
    EXPECT_EQ(state::parse_label_boxes(state::label_boxes_json({{"x", 0, 0, 1, 1, l, false}})).at(0).layer, l);
  EXPECT_ANY_THROW(state::parse_label_boxes("{\"labels\": [{\"text\": \"x\"}]}"));
  EXPECT_ANY_THROW(state::parse_label_boxes(
      "{\"labels\": [{\"text\":\"x\",\"x\":0,\"y\":0,\"w\":1,\"h\":1,\"layer\":\"nope\",\"clipped\":false}]}"));
}

// animate: 0, 60, 120 deg in one run per size and view; the knee models
// change from case to case.
TEST(LabelBoxes, AnimateGridOfSizesViewsAnglesAndKnees) {
  struct Case {
    const char* size;
    const char* view;
    const char* knee;  // --knee-model (ring), --knee-models (knee view)
  };
  const Case cases[] = {{"640x400", "ring", "3"},    {"640x400", "knee", "pin,3"}, {"640x400", "both", "1"},
                        {"1280x720", "ring", "pin"}, {"1280x720", "knee", "1,2"},  {"1280x720", "both", "3"},
                        {"1920x1080", "ring", "2"},  {"1920x1080", "knee", "2"},   {"1920x1080", "both", "pin"},
                        {"3840x2160", "ring", "1"},  {"3840x2160", "knee", "3,1"}, {"3840x2160", "both", "2"}};
  for (const Case& c : cases) {
    const std::string name = std::string("grid_") + c.size + "_" + c.view;
    const fs::path dir = fs::path(test_output_dir("label_boxes")) / name, json = dir.string() + ".json";
    fs::remove_all(dir);
    const std::string knee = std::string(c.view) == "knee" ? " --knee-models " : " --knee-model ";
    const std::string knees = std::string(c.view) == "both" && std::string(c.knee) == "pin" ? "pin" : c.knee;
    const ProcessResult r = run_cli(std::string("animate --theta-deg 0:120:60 --view ") + c.view + " --size " + c.size +
                                    knee + knees + " --out " + dir.string() + " --label-boxes " + json.string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const nlohmann::json doc = nlohmann::json::parse(slurp(json));
    ASSERT_EQ(doc.at("frames").size(), 3u) << name;
    for (int f = 0; f < 3; ++f) {
      const auto& frame = doc["frames"][f];
      EXPECT_EQ(frame.at("frame").get<int>(), f);
      const auto boxes = state::parse_label_boxes(nlohmann::json{{"labels", frame.at("labels")}}.dump());
      char png[32];
      std::snprintf(png, sizeof png, "frame_%04d.png", f);
      expect_clean(boxes, read_png((dir / png).string()), name + " theta " + std::to_string(60 * f));
    }
  }
}

// render: the ring with a colour field (its bar), the side and top cameras,
// a dark background; the knee view alone at 600 px.
TEST(LabelBoxes, RenderCamerasColourFieldAndDarkBackground) {
  struct Case {
    std::string args;
    bool dark;
  };
  const Case cases[] = {{"--view ring --size 640x400 --color-by twist --camera side --theta-deg 90", false},
                        {"--view ring --size 1280x720 --color-by von-mises --camera top --theta-deg 30", false},
                        {"--view both --size 1280x720 --camera front --theta-deg 120 --background dark", true},
                        {"--view knee --size 600x600 --theta-deg 75", false},
                        {"--view knee --size 640x400 --knee-models 1,3 --theta-deg 150", false}};
  int k = 0;
  for (const Case& c : cases) {
    const std::string base = test_output_dir("label_boxes") + "/render_" + std::to_string(k++);
    const ProcessResult r = run_cli("render " + c.args + " --out " + base + ".png --label-boxes " + base + ".json");
    ASSERT_EQ(r.exit_code, 0) << c.args << ": " << r.err;
    expect_clean(state::parse_label_boxes(slurp(base + ".json")), read_png(base + ".png"), c.args, c.dark);
  }
}

TEST(LabelBoxes, BadPathExitsTwoAndWritesNothing) {
  const std::string png = test_output_dir("label_boxes") + "/bad.png";
  fs::remove(png);
  const ProcessResult r =
      run_cli("render --view knee --size 320x200 --out " + png + " --label-boxes /nonexistent-dir/boxes.json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--label-boxes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace kneering::test
