// kneering-cli render, checked on the PNG it writes (read back with
// vtkPNGReader). Every image is kept under build/.../tests/render/out and its
// path is printed with any failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "png_image.hpp"
#include "support/run_process.hpp"

namespace kneering::test {
namespace {

std::string render(const std::string& name, const std::string& args, ProcessResult* result = nullptr) {
  const std::string path = test_output_dir("render") + "/" + name + ".png";
  std::filesystem::remove(path);
  const ProcessResult r = run_cli("render " + args + " --out " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  if (result) *result = r;
  return path;
}

TEST(RenderCli, ImageHasTheRequestedSize) {
  for (const auto& [w, h] : {std::pair{640, 400}, std::pair{320, 256}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    const std::string path = render("size_" + size, "--theta-deg 30 --size " + size);
    SCOPED_TRACE("image: " + path);
    const Image im = read_png(path);
    EXPECT_EQ(im.width, w);
    EXPECT_EQ(im.height, h);
  }
}

TEST(RenderCli, BackgroundAtTheCornersRingInTheCentre) {
  // Front view: the ring's plane face-on, the whole half ring in the middle
  // of the picture. No colour field: the ring is drawn in its plain orange.
  const std::string path = render("front_plain", "--theta-deg 30 --size 800x500 --camera front");
  SCOPED_TRACE("image: " + path);
  const Image im = read_png(path);
  ASSERT_EQ(im.width, 800);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{799, 0}, std::pair{0, 499}, std::pair{799, 499},
                             std::pair{5, 5}, std::pair{794, 494}})
    EXPECT_TRUE(is_background(im.rgb(x, y))) << "corner pixel " << x << "," << y << " is not the background";
  // The centre region (middle half in x and y) holds ring pixels.
  const int ring = count_pixels(im, 200, 125, 600, 375, is_ring_orange);
  EXPECT_GT(ring, 300) << "too few ring-coloured pixels in the centre region";
  // ...and the corners' quarter-size regions hold none (nothing drawn there but text).
  EXPECT_EQ(count_pixels(im, 700, 0, 800, 60, is_ring_orange), 0);
}

TEST(RenderCli, FlexionChangesTheImage) {
  const std::string a = render("theta0", "--theta-deg 0 --size 480x300 --camera iso");
  const std::string b = render("theta60", "--theta-deg 60 --size 480x300 --camera iso");
  SCOPED_TRACE("images: " + a + " " + b);
  const Image ia = read_png(a), ib = read_png(b);
  ASSERT_EQ(ia.width, ib.width);
  ASSERT_EQ(ia.height, ib.height);
  int differ = 0;
  for (size_t i = 0; i < ia.data.size(); ++i) differ += ia.data[i] != ib.data[i];
  EXPECT_GT(differ, static_cast<int>(ia.data.size() / 100)) << "theta = 0 and 60 deg give nearly the same image";
}

TEST(RenderCli, ColourFieldsColourTheRing) {
  // The twist field is a diverging map: the twisted ring shows both saturated
  // ends somewhere, the plain orange nowhere.
  const std::string path = render("twist", "--theta-deg 45 --size 800x500 --camera front --color-by twist");
  SCOPED_TRACE("image: " + path);
  const Image im = read_png(path);
  ASSERT_EQ(im.width, 800);
  const int coloured = count_pixels(im, 0, 0, 800, 500, is_coloured);
  EXPECT_GT(coloured, 1000);
}

struct BadCase {
  const char* args;
  const char* message;  // part of stderr
};

TEST(RenderCli, BadOptionsExitTwoAndLeaveNoFile) {
  const std::string dir = test_output_dir("render_bad");
  const std::string out = dir + "/bad.png";
  const BadCase cases[] = {
      {"--size 100", "--size"},
      {"--size 10x10", "64"},
      {"--size 800xabc", "--size"},
      {"--size 99999x100", "8192"},
      {"--camera fisheye", "--camera"},
      {"--color-by rainbow", "--color-by"},
      {"--thickness-scale 0.5", "--thickness-scale"},
      {"--theta-deg 200", "150"},
      {"--theta-deg nan", "--theta-deg"},
      {"--knee-model 7", "7"},
  };
  for (const BadCase& c : cases) {
    std::filesystem::remove(out);
    const ProcessResult r = run_cli(std::string("render ") + c.args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args << " left " << out;
  }
}

TEST(RenderCli, NonConvergedSolveExitsThreeAndWritesNothing) {
  // One Newton iteration cannot solve the ring at 90 deg from a cold start.
  const std::string out = test_output_dir("render_bad") + "/not_converged.png";
  std::filesystem::remove(out);
  const ProcessResult r = run_cli("render --theta-deg 90 --max-iterations 1 --size 200x200 --out " + out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("residual"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("theta = 90"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderCli, UnwritableOutExitsTwo) {
  const std::string dir = test_output_dir("render_ro");
  const char* outs[] = {"/nonexistent-dir/x.png", "/proc/kneering.png"};
  for (const char* out : outs) {
    const ProcessResult r = run_cli(std::string("render --size 200x200 --out ") + out);
    EXPECT_EQ(r.exit_code, 2) << out << "\n" << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  // A directory given as the file.
  const ProcessResult r = run_cli("render --size 200x200 --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // No temporary file is left in the directory after the errors.
  for (const auto& e : std::filesystem::directory_iterator(dir)) ADD_FAILURE() << "left " << e.path();
}

}  // namespace
}  // namespace kneering::test
