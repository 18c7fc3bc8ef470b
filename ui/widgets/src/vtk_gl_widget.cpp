// VTK in a QOpenGLWidget, following PLATFORM.md step by step: VTK renders into
// its own framebuffer inside the context Qt made current, then we blit it into
// the widget's default framebuffer object.
#include "kneering/widgets/vtk_gl_widget.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

namespace kneering::widgets {

struct VtkGlWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> render_request;
  bool interactive = true;
  QPoint press_pos;
  bool dragged = false;
  long frames = 0;
};

void VtkGlWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(f);
}

VtkGlWidget::VtkGlWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  impl_->window->SetMultiSamples(0);
  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->SetInteractorStyle(impl_->style);
  // The interactor asks for a render through RenderEvent; we schedule a repaint.
  impl_->interactor->EnableRenderOff();
  impl_->render_request->SetClientData(this);
  impl_->render_request->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkGlWidget*>(self)->update();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->render_request);
}

VtkGlWidget::~VtkGlWidget() {
  makeCurrent();
  impl_->window->Finalize();
  doneCurrent();
}

void VtkGlWidget::addRenderer(vtkRenderer* renderer) { impl_->window->AddRenderer(renderer); }
vtkGenericOpenGLRenderWindow* VtkGlWidget::renderWindow() const { return impl_->window; }
void VtkGlWidget::setInteractive(bool on) { impl_->interactive = on; }
long VtkGlWidget::framesRendered() const { return impl_->frames; }

void VtkGlWidget::initializeGL() {
  vtkGenericOpenGLRenderWindow* w = impl_->window;
  w->SetReadyForRendering(true);
  w->SetOwnContext(0);
  w->SetFrameBlitModeToNoBlit();
  w->SetIsCurrent(true);
  w->SetSupportsOpenGL(1);
  w->SetIsDirect(1);
  w->SetMapped(1);
  w->OpenGLInitContext();
  impl_->interactor->Initialize();
}

void VtkGlWidget::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr), ph = static_cast<int>(h * dpr);
  impl_->window->SetSize(pw, ph);
  impl_->interactor->SetSize(pw, ph);
  impl_->interactor->ConfigureEvent();
}

void VtkGlWidget::paintGL() {
  vtkGenericOpenGLRenderWindow* w = impl_->window;
  // QOpenGLWidget has made its context current and bound its framebuffer.
  w->SetIsCurrent(true);
  w->SetSupportsOpenGL(1);
  w->SetIsDirect(1);
  w->SetMapped(1);
  w->Render();
  // Copy VTK's display framebuffer into the widget's framebuffer object.
  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffer = GL_COLOR_ATTACHMENT0;
  gl->glDrawBuffers(1, &buffer);
  w->GetState()->ResetFramebufferBindings();
  int size[2] = {0, 0};
  w->GetRenderFramebuffer()->GetLastSize(size);
  w->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT, GL_LINEAR);
  ++impl_->frames;
  emit rendered();
}

void VtkGlWidget::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat) {
  const double dpr = devicePixelRatioF();
  impl_->interactor->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr), static_cast<int>(pos.y() * dpr),
                                              (mods & Qt::ControlModifier) ? 1 : 0,
                                              (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  impl_->interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

void VtkGlWidget::mousePressEvent(QMouseEvent* e) {
  impl_->press_pos = e->position().toPoint();
  impl_->dragged = false;
  if (!impl_->interactive) return;
  setEventPosition(e->position(), e->modifiers(), e->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  switch (e->button()) {
    case Qt::LeftButton: impl_->interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: impl_->interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: impl_->interactor->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkGlWidget::mouseMoveEvent(QMouseEvent* e) {
  if ((e->position().toPoint() - impl_->press_pos).manhattanLength() > 3) impl_->dragged = true;
  if (!impl_->interactive) return;
  setEventPosition(e->position(), e->modifiers());
  impl_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkGlWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (impl_->interactive) {
    setEventPosition(e->position(), e->modifiers());
    switch (e->button()) {
      case Qt::LeftButton: impl_->interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
      case Qt::MiddleButton: impl_->interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
      case Qt::RightButton: impl_->interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
      default: break;
    }
  }
  if (e->button() == Qt::LeftButton && !impl_->dragged) {
    const double dpr = devicePixelRatioF();
    emit clicked(static_cast<int>(e->position().x() * dpr),
                 static_cast<int>((height() - 1 - e->position().y()) * dpr));
  }
}

void VtkGlWidget::wheelEvent(QWheelEvent* e) {
  if (!impl_->interactive) return;
  setEventPosition(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy > 0) impl_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (dy < 0) impl_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
}

void VtkGlWidget::keyPressEvent(QKeyEvent* e) {
  if (!impl_->interactive || e->text().isEmpty()) return QOpenGLWidget::keyPressEvent(e);
  const char c = e->text().toLatin1().at(0);
  // Only the harmless keys of the trackball style: r reset, w wireframe, s
  // surface ('q'/'e' would exit, '3' would switch to stereo).
  if (c != 'r' && c != 'w' && c != 's') return QOpenGLWidget::keyPressEvent(e);
  impl_->interactor->SetKeyCode(c);
  impl_->interactor->SetKeySym(e->text().toStdString().c_str());
  impl_->interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  impl_->interactor->InvokeEvent(vtkCommand::CharEvent);
}

void VtkGlWidget::keyReleaseEvent(QKeyEvent* e) {
  if (!impl_->interactive || e->text().isEmpty()) return QOpenGLWidget::keyReleaseEvent(e);
  impl_->interactor->SetKeyCode(e->text().toLatin1().at(0));
  impl_->interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
}

void VtkGlWidget::enterEvent(QEnterEvent* e) {
  impl_->interactor->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(e);
}

void VtkGlWidget::leaveEvent(QEvent* e) {
  impl_->interactor->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace kneering::widgets
