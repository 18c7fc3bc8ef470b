#pragma once
// A Qt 6 QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow (PLATFORM.md:
// Debian's VTK Qt module is Qt 5, so the host is ours). Mouse, wheel and key
// events go to a vtkGenericRenderWindowInteractor with a trackball-camera style.
// Only the GUI thread may use it. No VTK header here.
#include <QOpenGLWidget>
#include <QPoint>
#include <memory>

class vtkRenderer;
class vtkGenericOpenGLRenderWindow;

namespace kneering::widgets {

class VtkGlWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkGlWidget(QWidget* parent = nullptr);
  ~VtkGlWidget() override;

  void addRenderer(vtkRenderer* renderer);
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // Camera interaction (orbit: left drag, pan: middle or shift+left, zoom:
  // wheel or right drag). Off for the plots.
  void setInteractive(bool on);
  // Frames rendered since construction (benchmarks, tests).
  long framesRendered() const;

  // The default surface format VTK needs (OpenGL 3.2 core, depth 24);
  // call before the QApplication is created.
  static void setDefaultSurfaceFormat();

 signals:
  // A left click without drag, in VTK display coordinates (device pixels,
  // origin bottom-left).
  void clicked(int x, int y);
  void rendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat = 0);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneering::widgets
