#pragma once
// An Ogg/Theora video written with libtheoraenc and libogg directly
// (docs/RENDERING.md "Animations"): 4:2:0 chroma and the encoder's fastest
// speed level, which VTK's vtkOggTheoraWriter (4:4:4 by default, no speed
// control, RGB converted in doubles) does not offer; it was the bottleneck
// of `animate --out FILE.ogv`.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace kneering::cli {

class TheoraWriter {
 public:
  // Opens path for a width x height video at fps (even sizes). Throws
  // std::runtime_error if the file or the encoder cannot be set up.
  TheoraWriter(const std::string& path, int width, int height, int fps);
  ~TheoraWriter();
  TheoraWriter(const TheoraWriter&) = delete;
  TheoraWriter& operator=(const TheoraWriter&) = delete;

  // One frame: RGB or RGBA (components 3 or 4), bottom row first as VTK
  // stores images.
  void add(const unsigned char* pixels, int components);
  // Encodes the last frame, flushes and closes the file.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering::cli
