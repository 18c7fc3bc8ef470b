// PixelRegion (pixel_region.hpp).
#include "pixel_region.hpp"

#include <cstring>

namespace kneering::cli {

PixelRegion::PixelRegion(const unsigned char* rgba, int width_px, int x0, int y0, int w, int h)
    : x0_(x0), y0_(y0), w_(w), h_(h) {
  runs_.reserve(static_cast<size_t>(h) * 8);
  for (int y = y0; y < y0 + h; ++y) {
    const unsigned char* row = rgba + (static_cast<size_t>(y) * width_px + x0) * 4;
    Run run{0, 0};
    for (int x = 0; x < w; ++x) {
      uint32_t p;
      std::memcpy(&p, row + static_cast<size_t>(x) * 4, 4);
      if (run.count > 0 && p == run.pixel) {
        ++run.count;
        continue;
      }
      if (run.count > 0) runs_.push_back(run);
      run = {1, p};
    }
    if (run.count > 0) runs_.push_back(run);
  }
}

void PixelRegion::unpack_into(unsigned char* rgba, int width_px) const {
  auto r = runs_.begin();
  for (int y = y0_; y < y0_ + h_; ++y) {
    unsigned char* out = rgba + (static_cast<size_t>(y) * width_px + x0_) * 4;
    for (int x = 0; x < w_; ++r) {
      for (uint32_t k = 0; k < r->count; ++k, ++x, out += 4) std::memcpy(out, &r->pixel, 4);
    }
  }
}

}  // namespace kneering::cli
