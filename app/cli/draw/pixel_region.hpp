#pragma once
// A rectangle of an RGBA frame, run-length packed: an animation keeps the ring
// half of a frame for its repeats on the way back (cmd_animate.cpp) in tens of
// kilobytes, mostly background, instead of a fresh 3.7 MB image whose page
// faults cost more than the copy (docs/RENDERING.md "Animations").
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kneering::cli {

class PixelRegion {
 public:
  // The w x h rectangle at (x0, y0) of an image of width_px RGBA pixels, rows bottom first.
  PixelRegion(const unsigned char* rgba, int width_px, int x0, int y0, int w, int h);
  // Writes the rectangle back at the same place into an image of the same width.
  void unpack_into(unsigned char* rgba, int width_px) const;
  size_t packed_bytes() const { return runs_.size() * sizeof(Run); }

 private:
  struct Run {
    uint32_t count, pixel;
  };
  int x0_, y0_, w_, h_;
  std::vector<Run> runs_;  // row by row; a run never crosses a row
};

}  // namespace kneering::cli
