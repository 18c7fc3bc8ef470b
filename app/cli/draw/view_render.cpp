// FrameRenderer (view_render.hpp): Scene and KneeView in one OSMesa window.
#include "view_render.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "kneering/common/errors.hpp"
#include "kneering/scene/image_style.hpp"
#include "osmesa_context.hpp"

namespace kneering::cli {

ViewKind view_from_string(const std::string& s, const std::string& flag) {
  if (s == "knee") return ViewKind::Knee;
  if (s == "ring") return ViewKind::Ring;
  if (s == "both") return ViewKind::Both;
  throw InvalidInput(flag + " '" + s + "' is not a view (allowed: knee, ring, both)");
}

struct FrameRenderer::Impl {
  ViewKind view;
  ImageStyle style;
  scene::SceneOptions ring_options;
  scene::CameraPreset camera;
  double font_scale = 1;
  OffscreenWindow win;
  std::optional<scene::Scene> ring;
  std::optional<scene::KneeView> knee;
  bool camera_placed = false;
  int width, height;
  std::vector<vtkSmartPointer<vtkImageData>> pool;  // frames handed out; reused once released
  Impl(ViewKind v, ImageSize s, const ImageStyle& st)
      : view(v),
        style(st),
        win(s.width * st.scale, s.height * st.scale),
        width(s.width * st.scale),
        height(s.height * st.scale) {}
  // An RGBA image of the window's size that nobody else holds (no fresh
  // allocation, hence no page faults, per frame).
  vtkImageData* free_image() {
    for (const auto& im : pool)
      if (im->GetReferenceCount() == 1) return im;
    auto im = vtkSmartPointer<vtkImageData>::New();
    im->SetDimensions(width, height, 1);
    im->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    pool.push_back(im);
    return im;
  }
};

FrameRenderer::FrameRenderer(ViewKind view, ImageSize size, scene::SceneOptions ring_options,
                             scene::CameraPreset camera, const ImageStyle& style) {
  impl_ = std::make_unique<Impl>(view, size, style);
  Impl& im = *impl_;
  im.camera = camera;
  im.font_scale = font_scale_for(size) * style.scale;
  im.ring_options = ring_options;
  im.ring_options.font_scale *= im.font_scale;
  // Side by side: the ring on the left, the knee on the right.
  const double split = view == ViewKind::Both ? 0.5 : 1.0;
  if (shows_ring(view)) {
    im.ring.emplace();
    im.ring->renderer()->SetViewport(0, 0, split, 1);
    im.win.window()->AddRenderer(im.ring->renderer());
  }
  if (shows_knee(view)) {
    im.knee.emplace();
    im.knee->renderer()->SetViewport(1 - split, 0, 1, 1);
    im.win.window()->AddRenderer(im.knee->renderer());
  }
  const bool clear = style.background == Background::Transparent;
  for (vtkRenderer* r : {im.ring ? im.ring->renderer() : nullptr, im.knee ? im.knee->renderer() : nullptr})
    if (r && clear) r->SetBackgroundAlpha(0.0);
}

FrameRenderer::~FrameRenderer() {
  if (!impl_) return;
  if (impl_->ring) impl_->win.window()->RemoveRenderer(impl_->ring->renderer());
  if (impl_->knee) impl_->win.window()->RemoveRenderer(impl_->knee->renderer());
}

void FrameRenderer::render(const FrameState& state) {
  prepare(state);
  draw();
}

void FrameRenderer::draw(bool ring) {
  Impl& im = *impl_;
  if (im.ring && !ring) im.ring->renderer()->DrawOff();  // its viewport keeps stale pixels, replaced in image()
  im.win.window()->Render();
  if (im.ring) im.ring->renderer()->DrawOn();
}

void FrameRenderer::prepare(const FrameState& state, bool ring) {
  Impl& im = *impl_;
  if (im.ring && ring) {
    im.ring->update(state.ring, im.ring_options);
    if (im.style.background == Background::Dark) im.ring->set_dark_background(true);
    if (!im.camera_placed) {
      // Once (at the first frame of an animation too): the frame stays put
      // along an animation.
      if (im.style.scale != 1) scene::scale_line_widths(im.ring->renderer(), im.style.scale);
      im.ring->set_camera(im.camera);
    }
    im.camera_placed = true;
  }
  if (im.knee) {
    scene::KneeViewOptions o;
    o.font_scale = im.font_scale;
    o.dark_background = im.style.background == Background::Dark;
    im.knee->update(state.knee, o);
  }
}

std::vector<unsigned char> FrameRenderer::png() {
  return impl_->win.render_png(0, impl_->style.background == Background::Transparent);
}

std::vector<state::LabelBox> FrameRenderer::label_boxes(bool with_ring) const {
  std::vector<state::LabelBox> out;
  if (impl_->ring && with_ring) out = impl_->ring->label_boxes();
  if (impl_->knee)
    for (const state::LabelBox& b : impl_->knee->label_boxes()) out.push_back(b);
  return out;
}

vtkSmartPointer<vtkImageData> FrameRenderer::image(const PixelRegion* ring_from) {
  Impl& im = *impl_;
  vtkSmartPointer<vtkImageData> out;
  if (im.style.background != Background::Transparent) {
    // The context's own buffer, which VTK's frame blit filled: one copy into
    // a pooled image, instead of glReadPixels' conversion to RGB and a fresh
    // image (a third of the main thread's time, docs/RENDERING.md).
    im.win.finish();
    out = im.free_image();
    std::memcpy(out->GetScalarPointer(), im.win.pixels(), static_cast<size_t>(im.width) * im.height * 4);
  } else {
    // Transparent: the renderers' alpha through VTK's read-back.
    auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
    grab->SetInput(im.win.window());
    grab->SetInputBufferTypeToRGBA();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    out = grab->GetOutput();
  }
  if (ring_from) ring_from->unpack_into(static_cast<unsigned char*>(out->GetScalarPointer()), im.width);
  out->Modified();
  return out;
}

PixelRegion FrameRenderer::pack(vtkImageData* frame, bool ring_only) {
  Impl& im = *impl_;
  int dims[3];
  frame->GetDimensions(dims);
  if ((ring_only && !im.ring) || dims[0] != im.width || dims[1] != im.height ||
      frame->GetNumberOfScalarComponents() != 4)
    throw std::logic_error("FrameRenderer::pack: not a frame of this renderer");
  int w = im.width, h = im.height, x0 = 0, y0 = 0;
  if (ring_only) im.ring->renderer()->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);  // as VTK rounds the viewport
  return {static_cast<const unsigned char*>(frame->GetScalarPointer()), im.width, x0, y0, w, h};
}

vtkSmartPointer<vtkImageData> FrameRenderer::unpack(const PixelRegion& frame) {
  vtkSmartPointer<vtkImageData> out = impl_->free_image();
  frame.unpack_into(static_cast<unsigned char*>(out->GetScalarPointer()), impl_->width);
  out->Modified();
  return out;
}

bool FrameRenderer::has_alpha() const { return impl_->style.background == Background::Transparent; }

vtkRenderWindow* FrameRenderer::window() { return impl_->win.window(); }

}  // namespace kneering::cli
