#pragma once
// A PNG read back with VTK's vtkPNGReader (no GL needed), for render tests.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kneering::test {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> data;  // row-major from the bottom-left, as VTK stores it
  // Pixel (x, y), origin at the bottom-left.
  std::array<int, 3> rgb(int x, int y) const;
};

// Empty image (width 0) if the file cannot be read.
Image read_png(const std::string& path);

// Decodes PNG bytes (empty image if they are not a PNG).
Image decode_png(const std::vector<unsigned char>& png);
// Pixels whose RGB differ between two PNGs of the same size (all, if the sizes differ).
long differing_pixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b);

// The image's white background, within a tolerance.
bool is_background(const std::array<int, 3>& c);
// Saturated "ink" of a plotted series or a coloured field (not white, grey or black).
bool is_coloured(const std::array<int, 3>& c);
// The orange of the ring drawn with --color-by none (shaded: a hue test).
bool is_ring_orange(const std::array<int, 3>& c);

// Counts of pixels in [x0, x1) x [y0, y1) satisfying pred.
template <class Pred>
int count_pixels(const Image& im, int x0, int y0, int x1, int y1, Pred pred) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) n += pred(im.rgb(x, y)) ? 1 : 0;
  return n;
}

// Pixels of both ends of the blue-to-red colour scale (a field drawn over its range).
inline int red_pixels(const Image& im) {
  return count_pixels(im, 0, 0, im.width, im.height, [](auto c) { return c[0] > 150 && c[2] < 80; });
}
inline int blue_pixels(const Image& im) {
  return count_pixels(im, 0, 0, im.width, im.height, [](auto c) { return c[2] > 150 && c[0] < 80; });
}

// A directory under the build tree for images the tests keep (KNEERING_TEST_OUT).
std::string test_output_dir(const std::string& sub);

}  // namespace kneering::test
