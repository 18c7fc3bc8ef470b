#pragma once
// Headless frames of the knee close-up, the ring scene or both side by side
// (docs/RENDERING.md "Knee view", "Animations"): one window kept across
// frames, so an animation reuses its actors and GPU resources.
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

#include "headless_render.hpp"  // ImageSize, ImageStyle
#include "kneering/scene/knee_view.hpp"
#include "kneering/scene/scene.hpp"
#include "pixel_region.hpp"

class vtkImageData;
class vtkRenderWindow;

namespace kneering::cli {

enum class ViewKind { Knee, Ring, Both };
// "knee" | "ring" | "both"; throws InvalidInput naming flag and the allowed names.
ViewKind view_from_string(const std::string& s, const std::string& flag);
inline bool shows_ring(ViewKind v) { return v != ViewKind::Knee; }
inline bool shows_knee(ViewKind v) { return v != ViewKind::Ring; }

struct FrameState {
  scene::SceneInput ring;     // for ring and both
  scene::KneeViewInput knee;  // for knee and both
};

class FrameRenderer {
 public:
  // The window is size x style.scale; text and lines scale with it (set once,
  // at the first frame). A dark background lightens the drawing's dark ink,
  // the ring's and the knee view's alike.
  FrameRenderer(ViewKind view, ImageSize size, scene::SceneOptions ring_options, scene::CameraPreset camera,
                const ImageStyle& style = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Updates the views to state and renders the window (prepare, draw).
  void render(const FrameState& state);
  // The two halves: prepare() changes only VTK's objects on the CPU (no GL
  // call), so an animation prepares frame i + 1 while llvmpipe's threads
  // still rasterize frame i, before image() waits for them.
  // With ring = false (--view both) the ring scene is neither updated nor
  // drawn: its half of the image comes from an earlier frame (image()).
  void prepare(const FrameState& state, bool ring = true);
  void draw(bool ring = true);
  // Every text drawn in the last frame (the ring's, unless with_ring is false,
  // and the knee view's), in pixels of the image, top-left origin (--label-boxes).
  std::vector<state::LabelBox> label_boxes(bool with_ring = true) const;
  // The last rendered frame as an RGBA image of its own, for encoding on
  // another thread; its alpha is meaningful only for a transparent
  // background (has_alpha()). Images are reused once the caller releases them.
  // ring_from: an earlier frame's ring half (ring_pixels) that replaces this
  // one's, after draw(false).
  vtkSmartPointer<vtkImageData> image(const PixelRegion* ring_from = nullptr);
  // A frame image() returned, packed to be shown again: the ring viewport's
  // pixels (--view both; image(&ring) puts them back) or the whole frame.
  PixelRegion pack(vtkImageData* frame, bool ring_only);
  // A whole packed frame as an image of its own (pooled, as image()).
  vtkSmartPointer<vtkImageData> unpack(const PixelRegion& frame);
  bool has_alpha() const;
  // The last rendered frame as PNG bytes.
  std::vector<unsigned char> png();
  vtkRenderWindow* window();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering::cli
