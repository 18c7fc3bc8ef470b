#pragma once
// An OSMesa context with a VTK render window on it, for headless PNG output
// (docs/RENDERING.md). Only in kneering-cli (see osmesa_routing.cpp).
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "output_files.hpp"  // write_file_atomically, for the drawing commands

struct osmesa_context;

namespace kneering::cli {

class OffscreenWindow {
 public:
  // Creates an RGBA / depth 24 / stencil 8 core-profile 3.2 context of the
  // given size and makes it current. Throws std::runtime_error on failure.
  OffscreenWindow(int width, int height);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkGenericOpenGLRenderWindow* window() { return window_; }
  // Renders the window `passes` times (0: as last rendered) and returns the image as PNG bytes
  // (RGBA with alpha: the renderers' background alpha, for --background transparent; else RGB).
  std::vector<unsigned char> render_png(int passes = 1, bool alpha = false);
  // The context's own RGBA buffer, bottom row first (as VTK stores images):
  // after finish(), the last frame as VTK blitted it to the window.
  const unsigned char* pixels() const { return buffer_.data(); }
  // Waits until the GL has drawn everything into pixels().
  void finish();

 private:
  osmesa_context* ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
};

}  // namespace kneering::cli
