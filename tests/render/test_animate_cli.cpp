// kneering-cli animate (docs/CLI.md "animate"): frame counts and sizes of the
// PNG series, frames that change along a sweep and repeat where theta does, a
// video that ffprobe decodes with one frame per sample, and bad input or
// Ctrl-C leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "png_image.hpp"
#include "support/expect_cli.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

namespace fs = std::filesystem;

std::vector<unsigned char> bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A fresh, empty directory under the test output.
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(test_output_dir("animate")) / name;
  fs::remove_all(d);
  return d;
}

// Entries of dir (names), sorted.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(AnimateCli, PngSeriesHasOneFramePerSampleAtTheSize) {
  const fs::path out = fresh("sweep");
  const ProcessResult r = run_cli("animate --view knee --theta-deg 0:20:5 --size 320x240 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("frame 5/5"), std::string::npos) << r.err;  // progress on stderr
  const std::vector<std::string> want = {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png",
                                         "frame_0004.png"};
  ASSERT_EQ(listing(out), want);
  for (const auto& f : want) {
    const Image im = read_png((out / f).string());
    EXPECT_EQ(im.width, 320) << f;
    EXPECT_EQ(im.height, 240) << f;
  }
  // 5 degrees apart: every frame differs from the previous one.
  for (size_t i = 1; i < want.size(); ++i)
    EXPECT_GT(differing_pixels(bytes(out / want[i - 1]), bytes(out / want[i])), 100) << want[i];
}

TEST(AnimateCli, DefaultCycleReturnsToTheStart) {
  // 0 -> 120 -> 0 by 2 deg: 61 + 60 frames; the last is theta = 0 again, the
  // middle one (120 deg) differs from the first.
  const fs::path out = fresh("cycle");
  const fs::path boxes = fresh("cycle_boxes.json");
  const ProcessResult r = run_cli("animate --view knee --size 640x360 --name 'knee_{frame:03}.png' --label-boxes " +
                                  boxes.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = listing(out);
  ASSERT_EQ(files.size(), 121u);
  EXPECT_EQ(files.front(), "knee_000.png");
  EXPECT_EQ(files.back(), "knee_120.png");
  EXPECT_GT(differing_pixels(bytes(out / "knee_000.png"), bytes(out / "knee_060.png")), 500);
  // The knee flexes, turns and extends: omega is +LegBody's on the way up, 0 at
  // the turn and negative on the way back (the velocities reverse), so the
  // way down is not the way up's images again.
  std::ifstream in(boxes);
  const auto doc = nlohmann::json::parse(in);
  auto omega_text = [&](int frame) {
    for (const auto& l : doc["frames"][frame]["labels"]) {
      const std::string t = l["text"];
      if (t.find("ω =") != std::string::npos) return t.substr(t.find("ω ="));
    }
    return std::string("(no omega)");
  };
  EXPECT_EQ(omega_text(30), "ω = 1.57 rad/s");    // 60 deg, flexing
  EXPECT_EQ(omega_text(60), "ω = 0.00 rad/s");    // 120 deg, the turn
  EXPECT_EQ(omega_text(90), "ω = -1.57 rad/s");   // 60 deg, extending
  EXPECT_EQ(omega_text(120), "ω = -1.57 rad/s");  // back at 0
  EXPECT_GT(differing_pixels(bytes(out / "knee_030.png"), bytes(out / "knee_090.png")), 0);
}

// The way back of the default cycle reuses the way up's ring half (--view both:
// only the knee view, whose omega reverses, is drawn again) or whole frame
// (--view ring). Against --draw-every-frame, which renders every frame in full:
// - the ring half is equal pixel for pixel outside the solver line, which
//   reports each solve's own iterations and time;
// - the knee half, drawn alone, is equal pixel for pixel (its strokes are
//   ordered by depth, not by the GL state the ring's renderer leaves).
TEST(AnimateCli, TheWayBackShowsWhatAFullDrawShows) {
  for (const std::string view : {"both", "ring"}) {
    SCOPED_TRACE(view);
    std::array<fs::path, 2> out{fresh("reuse_" + view), fresh("full_" + view)};
    std::array<fs::path, 2> json{fresh("reuse_" + view + ".json"), fresh("full_" + view + ".json")};
    for (int k = 0; k < 2; ++k) {
      const ProcessResult r = run_cli("animate --view " + view + " --size 640x360 --label-boxes " + json[k].string() +
                                      (k == 1 ? " --draw-every-frame" : "") + " --out " + out[k].string());
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    std::array<nlohmann::json, 2> boxes;
    for (int k = 0; k < 2; ++k) boxes[k] = nlohmann::json::parse(std::ifstream(json[k]));
    const int ring_w = view == "both" ? 320 : 640;
    long knee_worst = 0;
    for (int i = 0; i < 121; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", i);
      const Image a = read_png((out[0] / name).string()), b = read_png((out[1] / name).string());
      ASSERT_EQ(a.width, 640) << name;
      ASSERT_EQ(b.width, 640) << name;
      // The solver lines' boxes (top-left origin) in either run, 2 px around.
      std::vector<std::array<int, 4>> solver;
      for (const auto& doc : boxes)
        for (const auto& l : doc["frames"][i]["labels"])
          if (l["text"].get<std::string>().rfind("solver:", 0) == 0)
            solver.push_back(
                {int(l["x"]) - 2, int(l["y"]) - 2, int(l["x"]) + int(l["w"]) + 2, int(l["y"]) + int(l["h"]) + 2});
      ASSERT_EQ(solver.size(), 2u) << name;
      long ring_diff = 0, knee_diff = 0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
          if (a.rgb(x, y) == b.rgb(x, y)) continue;
          const int top = a.height - 1 - y;
          const bool in_solver = std::any_of(solver.begin(), solver.end(), [&](const auto& s) {
            return x >= s[0] && x < s[2] && top >= s[1] && top < s[3];
          });
          if (x >= ring_w)
            ++knee_diff;
          else if (!in_solver)
            ++ring_diff;
        }
      EXPECT_EQ(ring_diff, 0) << name;
      knee_worst = std::max(knee_worst, knee_diff);
    }
    EXPECT_EQ(knee_worst, 0);
  }
}

TEST(AnimateCli, MotionGivesOneFramePerSample) {
  const fs::path dir = fresh("motion");
  fs::create_directories(dir);
  const fs::path csv = dir / "walk.csv";
  {
    std::ofstream f(csv);
    f << "t_s,theta_deg\n";
    for (int i = 0; i < 7; ++i) f << 0.1 * i << "," << 10.0 * i << "\n";
  }
  const fs::path out = dir / "frames";
  const ProcessResult r =
      run_cli("animate --view both --motion " + csv.string() + " --size 400x240 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(out).size(), 7u);
}

TEST(AnimateCli, VideoHasOneFramePerSample) {
  if (run_process("command -v ffprobe").exit_code != 0) GTEST_SKIP() << "ffprobe (Debian's ffmpeg) not installed";
  const fs::path dir = fresh("video");
  fs::create_directories(dir);
  const fs::path ogv = dir / "sweep.ogv";
  const ProcessResult r =
      run_cli("animate --view both --theta-deg 0:30:3 --size 320x240 --fps 10 --out " + ogv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"sweep.ogv"});  // no temporary left
  const ProcessResult p = run_process(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
      ogv.string());
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.out, "theora,320,240,11\n");  // 0, 3, ..., 30 deg
}

// Mean absolute difference per channel of two images of the same size.
double mean_abs_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto p = a.rgb(x, y), q = b.rgb(x, y);
      for (int c = 0; c < 3; ++c) sum += std::abs(p[c] - q[c]);
    }
  return sum / (3.0 * a.width * a.height);
}

// The PNG frames are read from the context's own buffer, `render` through
// VTK's read-back (glReadPixels): the same state draws the same pixels, and
// a frame that follows others (actors updated in place) too.
TEST(AnimateCli, FramesEqualARenderOfTheSameState) {
  const fs::path dir = fresh("same_state");
  fs::create_directories(dir);
  const fs::path frames = dir / "frames", single = dir / "knee60.png";
  ASSERT_EQ(run_cli("animate --view knee --theta-deg 0:60:30 --size 480x320 --out " + frames.string()).exit_code, 0);
  ASSERT_EQ(run_cli("render --view knee --theta-deg 60 --size 480x320 --out " + single.string()).exit_code, 0);
  EXPECT_EQ(differing_pixels(bytes(frames / "frame_0002.png"), bytes(single)), 0);
  EXPECT_GT(differing_pixels(bytes(frames / "frame_0000.png"), bytes(single)), 500);
}

// The video shows the PNG frames: frame 2 decoded by ffmpeg (an independent
// decoder) is the PNG frame within the losses of 4:2:0 Theora, upright (the
// frame flipped upside down is far off) and in its colours.
TEST(AnimateCli, VideoFramesShowThePngFrames) {
  if (run_process("command -v ffmpeg").exit_code != 0) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path dir = fresh("video_vs_png");
  fs::create_directories(dir);
  const std::string args = "animate --view both --theta-deg 0:60:30 --size 480x320 --out ";
  ASSERT_EQ(run_cli(args + (dir / "frames").string()).exit_code, 0);
  ASSERT_EQ(run_cli(args + (dir / "v.ogv").string()).exit_code, 0);
  const fs::path decoded = dir / "decoded2.png";
  const ProcessResult d = run_process("ffmpeg -v error -y -i " + (dir / "v.ogv").string() +
                                      " -vf 'select=eq(n\\,2)' -vframes 1 " + decoded.string());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const Image video = read_png(decoded.string()), png = read_png((dir / "frames" / "frame_0002.png").string());
  ASSERT_EQ(video.width, 480);
  ASSERT_EQ(video.height, 320);
  ASSERT_EQ(png.width, 480);
  EXPECT_LT(mean_abs_difference(video, png), 3.0);
  Image flipped = png;
  const size_t row = static_cast<size_t>(png.width) * png.channels;
  for (int y = 0; y < png.height; ++y)
    std::copy_n(png.data.begin() + static_cast<long>(row * (png.height - 1 - y)), row,
                flipped.data.begin() + static_cast<long>(row * y));
  EXPECT_GT(mean_abs_difference(video, flipped), 10.0);
  // The ring's orange and the contact's red come through the colour conversion.
  EXPECT_GT(count_pixels(video, 0, 0, 240, 320, is_ring_orange), 50);
}

TEST(AnimateCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = fresh("bad");
  fs::create_directories(dir);
  const std::string out = (dir / "out").string();
  expect_bad_input("animate --fps 0 --out " + out + ".ogv", {"--fps", "0", "[1, 120]"});
  expect_bad_input("animate --view side --out " + out, {"--view", "side", "knee, ring, both"});
  expect_bad_input("animate --size 10x10 --out " + out, {"--size", "10", "[64, 8192]"});
  expect_bad_input("animate --theta-deg 0:200:5 --out " + out, {"--theta-deg", "200", "150"});
  expect_bad_input("animate --name frame.png --out " + out, {"--name", "{frame}"});
  expect_bad_input("animate --out " + out + ".mp4", {"--out", ".mp4", ".ogv"});
  expect_bad_input("animate --size 321x240 --out " + out + ".ogv", {"--size", "even"});
  expect_bad_input("animate --motion " + (dir / "missing.csv").string() + " --out " + out, {"missing.csv"});
  expect_bad_input("animate --knee-models pin,3,2 --out " + out, {"--knee-models", "pin,3,2"});
  expect_bad_input("animate --background blue --out " + out, {"--background", "blue", "light, dark, transparent"});
  expect_bad_input("animate --scale 9 --out " + out, {"--scale", "9", "[1, 8]"});
  expect_bad_input("animate --background transparent --out " + out + ".ogv", {"--background transparent", "alpha"});
  EXPECT_TRUE(listing(dir).empty()) << "something was written in " << dir;
  // An existing directory with files is never mixed into.
  fs::create_directories(out);
  std::ofstream(fs::path(out) / "keep.txt") << "x";
  expect_bad_input("animate --view knee --theta-deg 0:10:5 --out " + out, {"--out", "not an empty directory"});
  EXPECT_EQ(listing(out), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out"});
}

TEST(AnimateCli, InterruptLeavesNothing) {
  // SIGINT a second into a long animation: exit 130, no output, no temporary.
  const fs::path dir = fresh("interrupt");
  fs::create_directories(dir);
  const fs::path out = dir / "long.ogv";
  const ProcessResult r =
      run_process("sh -c '" KNEERING_CLI " animate --view both --size 640x480 --theta-deg 0:150:0.5 --out " +
                  out.string() + " & pid=$!; sleep 2; kill -INT $pid; wait $pid; echo rc=$?'");
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_TRUE(listing(dir).empty()) << "left behind in " << dir;
}

TEST(RenderViewCli, KneeRingAndBoth) {
  // render --view: the same size for each view, three different pictures;
  // the knee view at two angles differs.
  const fs::path dir = fresh("views");
  fs::create_directories(dir);
  std::vector<std::vector<unsigned char>> png;
  for (const char* v : {"ring", "knee", "both"}) {
    const fs::path f = dir / (std::string(v) + ".png");
    const ProcessResult r =
        run_cli("render --theta-deg 40 --knee bio --size 640x400 --view " + std::string(v) + " --out " + f.string());
    ASSERT_EQ(r.exit_code, 0) << v << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
    const Image im = read_png(f.string());
    EXPECT_EQ(im.width, 640) << v;
    EXPECT_EQ(im.height, 400) << v;
    png.push_back(bytes(f));
  }
  EXPECT_GT(differing_pixels(png[0], png[1]), 5000);
  EXPECT_GT(differing_pixels(png[1], png[2]), 5000);
  EXPECT_GT(differing_pixels(png[0], png[2]), 5000);
  const fs::path f2 = dir / "knee80.png";
  ASSERT_EQ(
      run_cli("render --theta-deg 80 --size 640x400 --view knee --knee-models 1,2 --out " + f2.string()).exit_code, 0);
  EXPECT_GT(differing_pixels(png[1], bytes(f2)), 2000);
  expect_bad_input("render --view side --out " + (dir / "x.png").string(), {"--view", "side", "knee, ring, both"});
  expect_bad_input("render --view knee --knee-models 5 --out " + (dir / "x.png").string(), {"--knee-models", "5"});
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// Slides: a dark background for the knee view (render and animate), and
// animate's --scale. The corners are the dark background, the drawing keeps
// light ink (lightened labels and lines), and --scale 2 doubles the frame.
TEST(RenderViewCli, DarkBackgroundAndScale) {
  const fs::path dir = fresh("dark");
  fs::create_directories(dir);
  auto dark = [](const std::array<int, 3>& c) { return c[0] < 60 && c[1] < 60 && c[2] < 60; };
  auto light = [](const std::array<int, 3>& c) { return c[0] > 170 && c[1] > 170 && c[2] > 170; };
  const fs::path f = dir / "knee_dark.png";
  const ProcessResult r =
      run_cli("render --view knee --theta-deg 60 --size 640x400 --background dark --out " + f.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image im = read_png(f.string());
  ASSERT_EQ(im.width, 640);
  for (const auto& [x, y] : {std::pair{2, 2}, {637, 2}, {2, 397}, {637, 397}})
    EXPECT_TRUE(dark(im.rgb(x, y))) << "corner " << x << "," << y;
  EXPECT_GT(count_pixels(im, 0, 0, 640, 400, light), 500) << "no light ink on the dark background";
  const fs::path frames = fresh("dark_frames");
  const ProcessResult a = run_cli(
      "animate --view both --theta-deg 0:10:10 --size 320x200 --scale 2 --background dark "
      "--out " +
      frames.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(listing(frames).size(), 2u);
  const Image fr = read_png((frames / "frame_0001.png").string());
  EXPECT_EQ(fr.width, 640);
  EXPECT_EQ(fr.height, 400);
  EXPECT_TRUE(dark(fr.rgb(2, 2)));
  EXPECT_TRUE(dark(fr.rgb(637, 397)));
}

}  // namespace
}  // namespace kneering::test
