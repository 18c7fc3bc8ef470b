#include "osmesa_context.hpp"

#include <GL/osmesa.h>
#include <unistd.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "kneering/common/errors.hpp"

namespace kneering::cli {

OffscreenWindow::OffscreenWindow(int width, int height)
    : buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesa: could not create a core-profile 3.2 context");
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx_);
    throw std::runtime_error("OSMesa: could not make the context current");
  }
  // The context is current already: VTK must neither create nor switch one.
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetIsCurrent(true);
  window_->SetSupportsOpenGL(1);
  window_->SetIsDirect(1);
  window_->SetMapped(1);
  window_->SetSize(width, height);
  window_->SetOffScreenRendering(0);
  window_->SetMultiSamples(0);
  window_->SetAlphaBitPlanes(1);  // the RGBA buffer keeps the background alpha (--background transparent)
}

OffscreenWindow::~OffscreenWindow() {
  window_->Finalize();  // releases GL resources while the context is still current
  window_ = nullptr;
  OSMesaDestroyContext(ctx_);
}

void OffscreenWindow::finish() { window_->WaitForCompletion(); }

std::vector<unsigned char> OffscreenWindow::render_png(int passes, bool alpha) {
  for (int i = 0; i < passes; ++i) window_->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window_);
  if (alpha)
    grab->SetInputBufferTypeToRGBA();
  else
    grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputConnection(grab->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* r = writer->GetResult();
  if (!r || r->GetNumberOfValues() == 0) throw std::runtime_error("PNG encoding produced no data");
  const unsigned char* p = r->GetPointer(0);
  return {p, p + r->GetNumberOfValues()};
}

}  // namespace kneering::cli
